// aloft-plot: pictures of aloft's worlds, of one replan's belief and problem, of an episode's
// flight and of aloft-bench's sweeps, in PNG, SVG or PDF from one drawing code (Cairo). Parses
// the command line and hands over to one picture.
#include "canvas.hpp"
#include "command_line.hpp"
#include "csv_table.hpp"
#include "episode_picture.hpp"
#include "problem_picture.hpp"
#include "summary.hpp"
#include "sweep_picture.hpp"
#include "world_picture.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

std::optional<aloft::Scenario> load(const std::string& source) {
  const aloft::ScenarioLoadResult loaded = aloft::load_scenario_source(source);
  for (const aloft::ScenarioError& error : loaded.errors) std::cerr << error.to_string() << '\n';
  return loaded.scenario;
}

// What reading a log left out, a line each on stderr.
void print_notes(const std::string& log_file, const std::vector<std::string>& notes) {
  for (const std::string& note : notes)
    std::cerr << "aloft-plot: " << log_file << ": " << note << '\n';
}

// Draws one picture into `out` and reports it: exit 0; 2 for bad input (std::invalid_argument,
// prefixed with `what`), 1 when the file cannot be written.
template <typename Draw>
int draw_and_report(const std::string& out, int width, int height, const std::string& what,
                    Draw draw) {
  try {
    aloft::plot::Canvas canvas(out, width, height);
    draw(canvas);
  } catch (const std::invalid_argument& error) {
    std::cerr << "aloft-plot: " << what << error.what() << '\n';
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "aloft-plot: " << error.what() << '\n';
    return 1;
  }
  std::cerr << "aloft-plot: wrote " << out << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-plot: pictures of aloft's worlds, replans, episodes and aloft-bench's "
      "sweeps. The format follows the output file's extension: .png, .svg or .pdf."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloft-plot");
  app.require_subcommand(1);
  std::string out;  // default: the subcommand's name, .png
  int width = 900, height = 640;
  const auto common = [&](CLI::App* command) {
    command
        ->add_option("-o,--out", out,
                     "Output file (.png, .svg or .pdf; default " + command->get_name() + ".png)")
        ->type_name("FILE");
    command->add_option("--width", width, "Width in pixels (PNG) or points (default 900)")
        ->check(CLI::Range(300, 20000));
    command->add_option("--height", height, "Height in pixels (PNG) or points (default 640)")
        ->check(CLI::Range(200, 20000));
  };
  std::string scenario;
  CLI::App* world = app.add_subcommand(
      "world",
      "The world (Fig. 1): bounds, obstacles, finish areas, roads, agents' priors and "
      "radii, the start");
  world->add_option("SCENARIO", scenario, "Scenario file, or random:SEED")->required();
  common(world);
  std::uint64_t seed = 0;
  double at_s = 0.0;
  CLI::App* problem = app.add_subcommand(
      "problem",
      "One replan (Fig. 2): the belief's particles, the point-utility field, the "
      "selected points, the pruned problem graph and the chosen action");
  auto* problem_scenario =
      problem->add_option("SCENARIO", scenario, "Scenario file, or random:SEED");
  problem->add_option("--seed", seed, "The estimator's and planner's seed (default 0)");
  std::string problem_log;
  problem
      ->add_option("--log", problem_log,
                   "Draw one of a daemon run's replans instead, from an lcm-logger file of its "
                   "bus: the last ALOFT_PLAN at or before --at (default: the first), with the "
                   "ALOFT_BELIEF sample it was made from")
      ->type_name("FILE")
      ->excludes(problem_scenario);
  problem->add_option(
      "--at", at_s,
      "Sim time of the replan (s, default 0: the prior alone): the belief after hovering at the "
      "start until then; before the mission's end)");
  common(problem);
  CLI::App* episode =
      app.add_subcommand("episode",
                         "One lock-step episode (Table 1, SD counted): the flown track with camera "
                         "footprints, true and believed agent tracks, the score's terms over time");
  std::string log_file;
  auto* episode_scenario = episode->add_option(
      "SCENARIO", scenario, "Scenario file, or random:SEED (flown in lock-step)");
  episode->add_option("--seed", seed, "The episode's seed (default 0)");
  episode
      ->add_option("--log", log_file,
                   "Draw a daemon run instead, from an lcm-logger file of its bus "
                   "(tools/aloft demo --record)")
      ->type_name("FILE")
      ->excludes(episode_scenario);
  common(episode);
  std::string csv;
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "aloft-bench results (its --csv) over one swept key as a line with 95 % CIs, or "
      "over two as a heat map (Fig. 3) or lines over one of them (Table 2)");
  sweep->add_option("CSV", csv, "An aloft-bench --csv file")->required();
  std::string lines_over;
  sweep
      ->add_option("--lines-over", lines_over,
                   "Draw a two-key sweep as lines over this key, one line per value of the other "
                   "(default: a heat map)")
      ->type_name("KEY");
  common(sweep);
  app.footer(
      "Exit status: 0 success, 2 bad input (usage, scenario, log, CSV, size, format), 1 the "
      "file could not be written.\n"
      "Examples: aloft-plot world config/scenarios/harbour.yaml -o harbour.svg"
      "\n          aloft-plot problem config/scenarios/default.yaml --seed 3 --at 2"
      "\n          aloft-plot episode --log build/demo/last.lcmlog -o last.pdf"
      "\n          aloft-plot problem --log build/demo/last.lcmlog --at 20 -o plan20.png"
      "\n          aloft-plot world random:7 --width 1200 --height 800 -o w7.png"
      "\n          aloft-plot sweep results/fig3.csv -o fig3.png"
      "\n          aloft-plot sweep results/table2.csv --lines-over n_obs -o table2.svg");
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;
  if (out.empty()) out = app.get_subcommands().front()->get_name() + ".png";

  if (sweep->parsed()) {
    std::string error;
    std::optional<aloft::bench::CsvTable> table = aloft::bench::read_csv(csv, error);
    if (!table) {
      std::cerr << "aloft-plot: " << error << '\n';
      return 2;
    }
    const auto summaries = aloft::bench::summarise(*table, error);
    if (!summaries) {
      std::cerr << "aloft-plot: " << csv << ": " << error << '\n';
      return 2;
    }
    const std::string name = csv.substr(csv.find_last_of('/') + 1);  // npos + 1 is 0
    return draw_and_report(out, width, height, csv + ": ", [&](aloft::plot::Canvas& canvas) {
      aloft::plot::sweep_picture(canvas, aloft::plot::sweep_of(*summaries),
                                 name + ": mean episode value", lines_over);
    });
  }

  if (problem->parsed() && !problem_log.empty()) {
    return draw_and_report(out, width, height, "", [&](aloft::plot::Canvas& canvas) {
      const aloft::plot::ProblemScene scene =
          aloft::plot::problem_scene_from_log(problem_log, at_s);
      print_notes(problem_log, scene.notes);
      aloft::plot::problem_picture(canvas, scene);
    });
  }
  if (episode->parsed() && !log_file.empty()) {
    return draw_and_report(out, width, height, "", [&](aloft::plot::Canvas& canvas) {
      const aloft::plot::EpisodeScene scene = aloft::plot::episode_scene_from_log(log_file);
      print_notes(log_file, scene.notes);
      aloft::plot::episode_picture(canvas, scene);
    });
  }
  if (scenario.empty()) {
    std::cerr << "aloft-plot: give a SCENARIO (see --help)\n";
    return 2;
  }
  const std::optional<aloft::Scenario> loaded = load(scenario);
  if (!loaded) return 2;
  return draw_and_report(out, width, height, "", [&](aloft::plot::Canvas& canvas) {
    if (episode->parsed()) {
      aloft::plot::episode_picture(canvas, aloft::plot::episode_scene(*loaded, seed));
    } else if (problem->parsed()) {
      aloft::plot::problem_picture(canvas, aloft::plot::problem_scene(*loaded, seed, at_s));
    } else {
      aloft::plot::world_picture(canvas, loaded->mission);
    }
  });
}
