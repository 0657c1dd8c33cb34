// fuzz_make_corpus OUT: writes the LCM seeds of the fuzz targets into OUT/<target>/ (the checked-in
// ones are tests/fuzz/corpus/, made by `fuzz_make_corpus tests/fuzz/corpus` from this tree) and
// copies the shipped scenarios and configs as the text targets' seeds. Every seed is a valid
// message made by the bridge's own encoders from the shipped scenarios: crossroads (the mission the
// targets check against) flown for a while with a fixed seed, its estimator's belief and a
// planner's plan; so the same tree gives the same files.
#include "fuzz_support.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/sim/simulator.hpp"
#include "bridge/command_message.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/monitor_messages.hpp"
#include "bridge/sim_messages.hpp"
#include "core/status_report.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace aloft;
namespace fs = std::filesystem;

fs::path out_dir;
int written = 0;

void write(const std::string& target, const std::string& name,
           const std::vector<std::uint8_t>& bytes) {
  const fs::path dir = out_dir / target;
  fs::create_directories(dir);
  std::ofstream out(dir / name, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  ++written;
}

template <typename Message>
void write_message(const std::string& target, const std::string& name, const Message& message) {
  write(target, name, fuzz::encoded(message));
}

void copy_seed(const std::string& target, const fs::path& file) {
  fs::create_directories(out_dir / target);
  fs::copy_file(file, out_dir / target / file.filename(), fs::copy_options::overwrite_existing);
  ++written;
}

// One frame of the stateful targets' framing (fuzz_support.hpp, split_frames).
template <typename Message>
void frame(std::vector<std::uint8_t>& out, std::size_t channel, const Message& message) {
  const std::vector<std::uint8_t> bytes = fuzz::encoded(message);
  fuzz::require(bytes.size() < 65536, "a framed message fits its two length bytes");
  out.push_back(static_cast<std::uint8_t>(channel));
  out.push_back(static_cast<std::uint8_t>(bytes.size() & 0xff));
  out.push_back(static_cast<std::uint8_t>(bytes.size() >> 8));
  out.insert(out.end(), bytes.begin(), bytes.end());
}

int target_index(const Mission& mission) {
  for (std::size_t i = 0; i < mission.agents.size(); ++i)
    if (mission.agents[i].kind == AgentKind::target) return static_cast<int>(i);
  fuzz::broken("crossroads has an observation target");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_corpus OUT\n");
    return 2;
  }
  out_dir = argv[1];
  const fs::path source = ALOFT_SOURCE_DIR;

  // The text targets: every shipped scenario and config, and the test data's (bad ones included).
  for (const fs::path& dir : {source / "config/scenarios", source / "tests/data/scenarios"})
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".yaml") copy_seed("scenario", entry.path());
  for (const fs::path& file : {source / "config/default.yaml", source / "config/paper.yaml",
                               source / "tests/data/config/two_mistakes.yaml"})
    copy_seed("config", file);

  // ALOFT_MISSION: every shipped scenario.
  for (const auto& entry : fs::directory_iterator(source / "config/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const ScenarioLoadResult loaded = load_scenario_file(entry.path().string());
    fuzz::require(loaded.scenario.has_value(), entry.path().string() + " loads");
    write_message("mission", entry.path().stem().string(),
                  bridge::to_message(loaded.scenario->mission, 1));
  }

  // crossroads flown for 20 s towards its target, then classifying it.
  const Scenario& scenario = fuzz::crossroads();
  const Mission& mission = scenario.mission;
  const int target = target_index(mission);
  Simulator sim(scenario);
  Command fly;
  fly.sequence = 1;
  fly.action = Action::fly;
  fly.waypoints = {{100.0, 100.0}, {150.0, 100.0}};
  fly.camera_heading_rad = 1.0;
  Command classify;
  classify.sequence = 2;
  classify.action = Action::classify;
  classify.target = target;
  Command hover;
  hover.sequence = 3;
  Command finish;
  finish.sequence = 4;
  finish.action = Action::finish;
  finish.waypoints = {{190.0, 190.0}};
  int n = 0;
  for (const Command* c : {&fly, &classify, &hover, &finish})
    write_message("command", "command_" + std::to_string(n++), bridge::to_message(*c, mission, 7));

  Rng rng(11);
  Estimator estimator(mission, rng);
  std::vector<std::uint8_t> daemon_flight, view_flight;
  frame(daemon_flight, 0, bridge::to_message(mission, 1));
  frame(view_flight, 0, bridge::to_message(mission, 1));
  int states = 0, frames = 0;
  for (int k = 0; k < 200; ++k) {
    const Command& command = k < 150 ? fly : classify;
    const StepResult step = sim.step(0.1, command);
    bridge::VehicleState state;
    state.time_s = sim.time_s();
    state.position = sim.vehicle_position();
    state.velocity = sim.vehicle_velocity();
    state.camera_heading_rad = sim.camera().heading_rad();
    state.mode = k < 150 ? bridge::VehicleMode::flying : bridge::VehicleMode::classifying;
    const vehicle_state_t vehicle = bridge::to_message(state, 1000 + k);
    if (k % 40 == 0) write_message("vehicle_state", "state_" + std::to_string(states++), vehicle);
    if (k % 20 == 0) {
      frame(daemon_flight, 1, vehicle);
      frame(view_flight, 1, vehicle);
    }
    for (const SensorFrame& f : step.frames) {
      estimator.tick(0.1, f.camera, f.detections, rng);
      bool seen = false;
      for (const auto& d : f.detections) seen = seen || d.has_value();
      const detections_t detections = bridge::to_message(f, mission, 1000 + k);
      if (seen && frames < 4) {
        write_message("detections", "frame_" + std::to_string(frames++), detections);
        frame(daemon_flight, 2, detections);
        frame(view_flight, 2, detections);
      }
    }
  }
  fuzz::require(frames > 0, "the flight sees an agent");
  bridge::VehicleState finished;
  finished.time_s = sim.time_s();
  finished.position = sim.vehicle_position();
  finished.mode = bridge::VehicleMode::finished;
  finished.episode_over = true;
  write_message("vehicle_state", "finished", bridge::to_message(finished, 5000));

  const ClassificationEvent event{sim.time_s(), target};
  const classification_t classification = bridge::to_message(event, mission, 5000);
  write_message("classification", "target", classification);
  frame(daemon_flight, 3, classification);
  frame(view_flight, 3, classification);

  bridge::ScoreReport report;
  report.time_s = sim.time_s();
  report.score = sim.score();
  report.classified_targets = 1;
  report.refused_commands = 2;
  const score_t score = bridge::to_message(report, 5000);
  write_message("score", "running", score);
  report.finished = true;
  write_message("score", "finished", bridge::to_message(report, 6000));

  const auto belief = estimator.snapshot();
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  progress.classified[static_cast<std::size_t>(target)] = true;
  const belief_t belief_message = bridge::to_message(*belief, progress, 5000);
  write_message("belief", "after_20s", belief_message);

  const PlannerParameters parameters;
  const PlanningContext context(mission, parameters);
  Rng plan_rng(3);
  const Plan plan = replan(context, parameters, *belief, sim.vehicle_position(), belief->time_s,
                           progress, Deadline::never(), plan_rng);
  bridge::PlanMessageContext plan_context;
  plan_context.sequence = 9;
  plan_context.time_s = belief->time_s;
  plan_context.plan_time_ms = 12.5;
  plan_context.deadline_ms = 200.0;
  const plan_t plan_message = bridge::to_message(plan, mission, plan_context, 5000);
  write_message("plan", "after_20s", plan_message);

  daemon::StatusReport status;
  status.threads.resize(2);
  status.threads[0].name = "planner";
  status.threads[1].name = "estimator";
  status.failsafe = FailsafeState::nominal;
  status.uptime_s = 20.0;
  const status_t status_message = daemon::to_message(status, 5000);

  // The stateful targets: the flight in the order the bus carried it, then for the view
  // everything a daemon publishes; for the daemon a restarted vehicle (its clock back to 0).
  frame(view_flight, 4, bridge::to_message(fly, mission, 5000));
  frame(view_flight, 5, belief_message);
  frame(view_flight, 6, plan_message);
  frame(view_flight, 7, status_message);
  frame(view_flight, 8, score);
  write("view_state", "flight", view_flight);
  write("daemon_inputs", "flight", daemon_flight);
  std::vector<std::uint8_t> restart = daemon_flight;
  bridge::VehicleState early;
  early.position = mission.vehicle.start;
  frame(restart, 1, bridge::to_message(early, 9000));
  write("daemon_inputs", "restart", restart);

  std::printf("%d seeds written under %s\n", written, out_dir.c_str());
  return 0;
}
