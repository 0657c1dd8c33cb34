// aloft-bench: lock-step episodes (run_episode) over random worlds or scenario files, for a grid
// of configurations, in parallel; one CSV row per episode and a Markdown summary per
// configuration (docs/architecture.md, "aloft-bench"). This file parses the command line and builds
// the run; runner.cpp runs it, summary.cpp summarises, csv_table.cpp reads and writes the CSV.
#include "csv_table.hpp"
#include "fit_costs.hpp"
#include "paired.hpp"
#include "runner.hpp"
#include "summary.hpp"

#include "aloft/config/config.hpp"
#include "aloft/planning/planner_registry.hpp"
#include "aloft/world/scenario_loader.hpp"

#include "command_line.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace aloft;
using namespace aloft::bench;

using aloft::cli::kExitBadInput;

int fail(const std::string& message) {
  std::cerr << "aloft-bench: " << message << '\n';
  return kExitBadInput;
}

struct Sweep {
  std::string key;  // as given
  std::vector<std::string> values;
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  for (const char c : text) {
    if (c == separator) {
      parts.push_back(part);
      part.clear();
    } else {
      part += c;
    }
  }
  parts.push_back(part);
  return parts;
}

bool parse_shard(const std::string& text, int& shard, int& shards) {
  const std::vector<std::string> parts = split(text, '/');
  if (parts.size() != 2) return false;
  const auto k = parse_integer(parts[0]);
  const auto m = parse_integer(parts[1]);
  if (!k || !m || *m < 1 || *m > 1000000 || *k < 0 || *k >= *m) return false;
  shard = static_cast<int>(*k);
  shards = static_cast<int>(*m);
  return true;
}

void print_errors(const std::vector<ConfigError>& errors) {
  for (const ConfigError& error : errors) std::cerr << error.to_string() << '\n';
}

int report(CsvTable& table, const std::string& csv_path, bool json) {
  std::string error;
  const auto summaries = summarise(table, error);
  if (!summaries) return fail(error);
  if (!csv_path.empty() && !write_csv(csv_path, table, error)) return fail(error);
  print_markdown(*summaries, std::cout);
  if (json) std::cout << json_line(*summaries) << '\n';
  std::cout << std::flush;
  return 0;
}

// The rows of several CSVs of one run (shards), which must share one header.
std::optional<CsvTable> read_csv_files(const std::vector<std::string>& files, std::string& error) {
  CsvTable all;
  for (std::size_t f = 0; f < files.size(); ++f) {
    auto table = read_csv(files[f], error);
    if (!table) return std::nullopt;
    if (f == 0) {
      all.header = table->header;
    } else if (table->header != all.header) {
      error = files[f] + ": its header differs from " + files[0] + "'s (shards of different runs?)";
      return std::nullopt;
    }
    for (auto& row : table->rows) all.rows.push_back(std::move(row));
  }
  return all;
}

int run_merge(const std::vector<std::string>& files, const std::string& csv_path, bool json) {
  std::string error;
  auto merged = read_csv_files(files, error);
  if (!merged) return fail(error);
  CsvTable check = *merged;
  if (!summarise(check, error)) return fail("--merge: " + error);
  return report(*merged, csv_path, json);
}

int run_fit_costs(const std::vector<std::string>& files, double slowdown) {
  std::string error;
  const auto all = read_csv_files(files, error);
  if (!all) return fail(error);
  const auto fit = fit_costs(*all, error);
  if (!fit) return fail("--fit-costs: " + error);
  std::cout << cost_fit_report(*fit, slowdown) << std::flush;
  return 0;
}

int run_paired(const std::vector<std::string>& files) {
  std::string error;
  const auto a = read_csv(files[0], error);
  if (!a) return fail(error);
  const auto b = read_csv(files[1], error);
  if (!b) return fail(error);
  auto comparison = compare_paired(*a, files[0], *b, files[1], error);
  if (!comparison) return fail("--paired: " + error);
  if (comparison->label_a == comparison->label_b) {  // e.g. both "base": name them by file
    comparison->label_a = std::filesystem::path(files[0]).stem().string();
    comparison->label_b = std::filesystem::path(files[1]).stem().string();
  }
  std::cout << paired_report(*comparison) << std::flush;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-bench: runs lock-step episodes (simulator, estimator, planner, executor faster than\n"
      "real time) over random worlds or scenario files for a grid of configurations, and prints\n"
      "one Markdown row per configuration: worlds (its episodes), mean value, 95 % CI (1.96 sd / "
      "sqrt n), mean\n"
      "plan ms (deliberation as charged, plan-weighted) and mean depth reached."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloft-bench");

  int world_count = 0;
  std::uint64_t seed0 = 0;
  std::vector<std::string> scenario_files;
  int repeats = 1;
  double duration_s = 0.0;
  std::string config_file;
  std::vector<std::string> sets;
  std::vector<std::string> sweep_texts;
  std::string sd;
  std::string planner_text;  // empty: planner.kind as the config says
  int jobs = 1;
  std::string shard_text;
  std::vector<std::string> merge_files;
  std::vector<std::string> paired_files;
  std::string csv_path;
  bool json = false;
  bool quiet = false;
  double budget_s = 0.0;

  auto* worlds_opt =
      app.add_option("--worlds", world_count,
                     "Random worlds: world k (0..N-1) is make_random_world(S + k), flown once "
                     "with episode seed S + k")
          ->type_name("N")
          ->check(CLI::Range(1, 1000000));
  app.add_option("--seed0", seed0, "First random world's seed S (default 0)")
      ->type_name("S")
      ->needs(worlds_opt);
  auto* scenario_opt =
      app.add_option("--scenario", scenario_files,
                     "Scenario files (YAML); each is flown --repeats times, episode seeds 0..R-1")
          ->type_name("FILE")
          ->expected(1, -1)
          ->excludes(worlds_opt);
  app.add_option("--repeats", repeats, "Episodes per scenario file, seeds 0..R-1 (default 1)")
      ->type_name("R")
      ->check(CLI::Range(1, 100000000))
      ->needs(scenario_opt);
  app.add_option("--duration", duration_s,
                 "Replace every world's mission duration (s, > 0): short runs for tests")
      ->type_name("S")
      ->check(aloft::cli::finite_positive());
  app.add_option("--config", config_file,
                 "Configuration file (default: AloftConfig's defaults = config/default.yaml)")
      ->type_name("FILE");
  app.add_option("--set", sets,
                 "Override one config key (repeatable; full key or its tail: n_obs, depth, ...)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_option("--sweep", sweep_texts,
                 "Vary a key (repeatable): the run is the grid of all combinations, the first "
                 "--sweep varying slowest; each combination is one configuration. KEY 'planner' "
                 "is planner.kind")
      ->type_name("KEY=V1,V2,...")
      ->allow_extra_args(false);
  app.add_option("--sd", sd, "Simulated dynamics (shorthand for --set sd=..., applied after --set)")
      ->type_name("off|counted|measured")
      ->check(CLI::IsMember({"off", "counted", "measured"}));
  std::string planner_help =
      "Planner (shorthand for --set planner.kind=..., applied after --set and --sd; default: the "
      "config's, aloft):";
  std::string planner_names_text;
  for (const PlannerEntry& entry : planner_registry()) {
    planner_help += "\n  " + std::string(entry.name) + ": " + std::string(entry.summary);
    planner_names_text += (planner_names_text.empty() ? "" : "|") + std::string(entry.name);
  }
  app.add_option("--planner", planner_text, planner_help)
      ->type_name(planner_names_text)
      ->check(CLI::IsMember(planner_names()));
  app.add_option("--budget", budget_s,
                 "sd measured only: the planner's budget per plan (s of CPU x cost_scale); default "
                 "none (the paper's planner: the requested depth)")
      ->type_name("S")
      ->check(aloft::cli::finite_positive());
  app.add_option("--jobs", jobs,
                 "Worker threads (default 1); the CSV is identical for any N under off/counted")
      ->type_name("N")
      ->check(CLI::Range(1, 1024));
  app.add_option("--shard", shard_text,
                 "Run only the episodes whose global index i has i % M == K, where "
                 "i = (config_id * worlds + world) * repeats + repeat")
      ->type_name("K/M");
  app.add_option("--merge", merge_files,
                 "Combine shard CSVs (from --csv) into the same summaries; runs nothing")
      ->type_name("CSV")
      ->expected(1, -1)
      ->excludes(worlds_opt)
      ->excludes(scenario_opt);
  app.add_option("--paired", paired_files,
                 "Compare two CSVs (from --csv) of one configuration each, flown on the same "
                 "worlds and seeds: the mean per-episode difference A - B and its standard error; "
                 "runs nothing")
      ->type_name("A.csv B.csv")
      ->expected(2)
      ->excludes(worlds_opt)
      ->excludes(scenario_opt);
  std::vector<std::string> fit_files;
  double slowdown = 1.0;
  auto* fit_opt =
      app.add_option("--fit-costs", fit_files,
                     "Fit the counted model's unit costs to episodes flown with --sd measured "
                     "(their --csv files): planner CPU time regressed on the counted operations; "
                     "runs nothing")
          ->type_name("CSV")
          ->expected(1, -1)
          ->excludes(worlds_opt)
          ->excludes(scenario_opt);
  app.add_option("--slowdown", slowdown,
                 "With --fit-costs: multiply the fitted unit costs by K (how much slower the "
                 "modelled computer is than this one) in the printed config lines (default 1)")
      ->type_name("K")
      ->check(aloft::cli::finite_positive())
      ->needs(fit_opt);
  app.add_option("--csv", csv_path, "Write one row per episode (with --merge: the merged rows)")
      ->type_name("FILE");
  app.add_flag("--json", json,
               "End stdout with one JSON line for the last configuration: {\"worlds\", "
               "\"mean_value\", \"ci95\", \"mean_plan_ms\", \"mean_depth\", \"config\"}");
  app.add_flag("-q,--quiet", quiet, "No progress line on stderr");
  app.footer(
      "Exit status: 0 success, 2 bad input (usage, config, scenario, CSV) or a failed episode.\n"
      "CSV columns: episode (global index), config_id, config (label), planner (planner.kind),\n"
      "every other config key (list_config order), world, world_seed, seed, value and its terms,\n"
      "end, finished, classified, sim_time_s, plans, plans_applied, mean/max_plan_ms (as\n"
      "charged), deliberation_s\n"
      "(the model's total before rounding to steps: CPU seconds under measured), mean_depth,\n"
      "utility_evaluations, simulation_steps, utility_particle_terms, simulation_particle_steps\n"
      "(the counted operations, and the same weighed by the particles each touched), "
      "refused_commands.\n"
      "Examples:\n"
      "  aloft-bench --worlds 500 --jobs 2                       # Table 1\n"
      "  aloft-bench --worlds 500 --sweep depth=1,2,3 --set n_obs=1   # Table 2's shape\n"
      "  aloft-bench --worlds 500 --sd off --sweep n_pfs=5,10,20 --csv t3.csv --json\n"
      "  aloft-bench --scenario config/scenarios/harbour.yaml --repeats 20 --planner greedy\n"
      "  aloft-bench --worlds 500 --shard 0/2 --csv a.csv   (and --shard 1/2 --csv b.csv)\n"
      "  aloft-bench --merge a.csv b.csv\n"
      "  aloft-bench --paired new.csv old.csv   # paired per world: mean difference and its se\n"
      "  aloft-bench --worlds 20 --sd measured --sweep n_pfs=1,5,20 --sweep depth=1,2 --csv m.csv\n"
      "  aloft-bench --fit-costs m.csv --slowdown 100   # unit costs for the counted model");

  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;

  if (!paired_files.empty()) {
    if (!merge_files.empty() || !fit_files.empty()) {
      return fail("--paired excludes --merge and --fit-costs");
    }
    return run_paired(paired_files);
  }
  if (!fit_files.empty()) {
    if (!merge_files.empty()) return fail("--fit-costs and --merge exclude each other");
    return run_fit_costs(fit_files, slowdown);
  }
  if (!merge_files.empty()) {
    for (const CLI::Option* option : app.get_options()) {
      const std::string name = option->get_name();
      if (option->count() > 0 && name != "--merge" && name != "--csv" && name != "--json" &&
          name != "-q,--quiet" && name != "--quiet") {
        return fail(name + " does not apply to --merge");
      }
    }
    return run_merge(merge_files, csv_path, json);
  }
  if (world_count == 0 && scenario_files.empty()) {
    return fail(
        "nothing to run: give --worlds N, --scenario FILE... or --merge CSV... (see --help)");
  }

  RunPlan plan;
  plan.jobs = jobs;
  plan.repeats = scenario_files.empty() ? 1 : repeats;
  plan.planning_budget_s = budget_s;
  plan.progress = !quiet;
  if (!shard_text.empty() && !parse_shard(shard_text, plan.shard, plan.shards)) {
    return fail("--shard " + shard_text + ": expected K/M with 0 <= K < M");
  }

  // The base configuration: the file (or the defaults), then --set in order, then --sd.
  AloftConfig base;
  if (!config_file.empty()) {
    const ConfigResult loaded = load_config_file(config_file);
    if (!loaded.config) {
      print_errors(loaded.errors);
      return kExitBadInput;
    }
    base = *loaded.config;
  }
  std::vector<std::string> overrides = sets;
  if (!sd.empty()) overrides.push_back("simulated_dynamics.sd=" + sd);
  if (!planner_text.empty()) overrides.push_back("planner.kind=" + planner_text);
  {
    const ConfigResult applied = apply_overrides(base, overrides);
    if (!applied.config) {
      print_errors(applied.errors);
      return kExitBadInput;
    }
    base = *applied.config;
  }
  // Sweeps: each KEY resolved once (so a key swept twice is caught), values split on ','.
  std::vector<std::string> candidates;
  for (const ConfigKeyInfo& info : config_keys()) candidates.push_back(info.key);
  std::vector<Sweep> sweeps;
  std::vector<std::string> swept_keys;
  for (const std::string& text : sweep_texts) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size()) {
      return fail("--sweep " + text + ": expected KEY=V1,V2,...");
    }
    Sweep sweep{text.substr(0, eq), split(text.substr(eq + 1), ',')};
    for (const std::string& value : sweep.values) {
      if (value.empty()) return fail("--sweep " + text + ": an empty value");
    }
    // 'planner' is planner.kind (the label keeps the word given).
    const std::string key_text = sweep.key == "planner" ? "planner.kind" : sweep.key;
    std::string reason;
    const auto key = resolve_config_key(key_text, candidates, reason);
    if (!key) return fail("--sweep " + text + ": " + reason);
    const std::string resolved = *key;
    if (resolved == "planner.kind") {
      for (const std::string& value : sweep.values) {
        if (!is_planner_name(value)) {
          return fail("--sweep " + text + ": " + unknown_planner_reason(value));
        }
      }
    }
    for (const std::string& other : swept_keys) {
      if (other == resolved) return fail("--sweep " + text + ": " + resolved + " is swept twice");
    }
    swept_keys.push_back(resolved);
    sweeps.push_back(std::move(sweep));
  }

  // The grid, the first sweep varying slowest.
  std::size_t combinations = 1;
  for (const Sweep& sweep : sweeps) combinations *= sweep.values.size();
  if (combinations > 100000) return fail("--sweep: more than 100000 configurations");
  for (std::size_t c = 0; c < combinations; ++c) {
    Configuration configuration;
    std::vector<std::string> assignments;
    std::string label;
    std::size_t rest = c;
    std::vector<std::size_t> choice(sweeps.size());
    for (std::size_t s = sweeps.size(); s-- > 0;) {
      choice[s] = rest % sweeps[s].values.size();
      rest /= sweeps[s].values.size();
    }
    for (std::size_t s = 0; s < sweeps.size(); ++s) {
      const std::string& value = sweeps[s].values[choice[s]];
      if (!label.empty()) label += ' ';
      label += sweeps[s].key + "=" + value;
      assignments.push_back((sweeps[s].key == "planner" ? "planner.kind" : sweeps[s].key) + "=" +
                            value);
    }
    const ConfigResult applied = apply_overrides(base, assignments);
    if (!applied.config) {
      for (const ConfigError& error : applied.errors) {
        std::cerr << "--sweep: " << error.to_string() << '\n';
      }
      return kExitBadInput;
    }
    configuration.config = *applied.config;
    configuration.label = label.empty() ? "base" : label;
    plan.configurations.push_back(std::move(configuration));
  }

  // The worlds: files loaded (and checked) here; random worlds drawn by the workers.
  if (!scenario_files.empty()) {
    bool ok = true;
    for (const std::string& file : scenario_files) {
      ScenarioLoadResult loaded = load_scenario_file(file);
      if (!loaded.scenario) {
        for (const ScenarioError& error : loaded.errors) std::cerr << error.to_string() << '\n';
        ok = false;
        continue;
      }
      plan.worlds.push_back({file, std::move(*loaded.scenario), 0});
    }
    if (!ok) return kExitBadInput;
  } else {
    plan.random_worlds = world_count;
    plan.random_seed0 = seed0;
  }
  plan.duration_s = duration_s;

  // An unwritable --csv is found before the episodes are run, not after.
  if (!csv_path.empty() && !std::ofstream(csv_path, std::ios::app)) {
    return fail(csv_path + ": cannot open for writing");
  }

  std::string error;
  auto table = run_bench(plan, std::cerr, error);
  if (!table) return fail(error);
  return report(*table, csv_path, json);
}
