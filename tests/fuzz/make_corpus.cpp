// fuzz_make_corpus OUT: writes the LCM seeds of the fuzz targets into OUT/<target>/ (the checked-in
// ones are tests/fuzz/corpus/, made by `fuzz_make_corpus tests/fuzz/corpus` from this tree) and
// copies the shipped scenarios and configs as the text targets' seeds. Every seed is a valid
// message made by the bridge's own encoders from the shipped scenarios: crossroads (the mission the
// targets check against) flown for a while with a fixed seed, its estimator's belief and a
// planner's plan; so the same tree gives the same files. The MAVLink seeds are frames of
// tests/unit/support/mavlink_samples.hpp's messages, made by aloft's own FrameWriter.
#include "fuzz_support.hpp"
#include "mavlink_fuzz_input.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/sim/simulator.hpp"
#include "bridge/command_message.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/monitor_messages.hpp"
#include "bridge/sim_messages.hpp"
#include "checksum.hpp"
#include "core/status_report.hpp"
#include "frame.hpp"
#include "support/mavlink_samples.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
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

// mavlink_frame: a control byte (mavlink_fuzz_input.hpp), then a stream as a link would carry it.
void append_bytes(std::vector<std::uint8_t>& to, const std::vector<std::uint8_t>& bytes) {
  to.insert(to.end(), bytes.begin(), bytes.end());
}

void write_mavlink_seed(const std::string& name, bool keyed, std::size_t message_index,
                        std::size_t piece_selector, const std::vector<std::uint8_t>& stream) {
  std::vector<std::uint8_t> bytes = {
      fuzz::mavlink_control_byte(keyed, message_index, piece_selector)};
  append_bytes(bytes, stream);
  write("mavlink_frame", name, bytes);
}

// A frame built by hand (MAVLink 1 when v1), its checksum with `crc_extra`.
std::vector<std::uint8_t> raw_frame(bool v1, std::uint32_t id, std::vector<std::uint8_t> payload,
                                    std::uint8_t crc_extra, std::uint8_t incompat_flags = 0) {
  std::vector<std::uint8_t> frame;
  frame.push_back(v1 ? mavlink::kMagicV1 : mavlink::kMagicV2);
  frame.push_back(static_cast<std::uint8_t>(payload.size()));
  if (!v1) frame.insert(frame.end(), {incompat_flags, 0});
  frame.insert(frame.end(), {7, 1, 1, static_cast<std::uint8_t>(id)});
  if (!v1)
    frame.insert(frame.end(),
                 {static_cast<std::uint8_t>(id >> 8), static_cast<std::uint8_t>(id >> 16)});
  append_bytes(frame, payload);
  const std::uint16_t checksum =
      mavlink::checksum_add(mavlink::checksum_of(std::span(frame).subspan(1)), crc_extra);
  frame.push_back(static_cast<std::uint8_t>(checksum));
  frame.push_back(static_cast<std::uint8_t>(checksum >> 8));
  return frame;
}

void write_mavlink_seeds() {
  using namespace mavlink;
  const std::vector<Message> samples = mavlink::test::sample_messages();
  FrameWriter plain(1, 1);
  FrameWriter signing(1, 1, SigningIdentity{fuzz::mavlink_fuzz_key(), 1});
  FrameWriter stranger(2, 1, SigningIdentity{bus::BusKey(std::array<std::uint8_t, 32>{9}), 1});
  std::vector<std::uint8_t> unsigned_stream, signed_stream, defaults_stream;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    append_bytes(unsigned_stream, plain.write(samples[i]));
    append_bytes(signed_stream, signing.write(samples[i], fuzz::kMavlinkNow + i));
    const Message defaults = std::visit(
        [](const auto& m) -> Message { return std::decay_t<decltype(m)>{}; }, samples[i]);
    append_bytes(defaults_stream, plain.write(defaults));
    write_mavlink_seed(std::string("payload_") + info_of(samples[i]).name, false, i, 0,
                       encode_payload(samples[i]));
  }
  write_mavlink_seed("unsigned_every_message", false, 0, 2, unsigned_stream);
  write_mavlink_seed("signed_every_message", true, 5, 3, signed_stream);
  write_mavlink_seed("defaults_cut_payloads", false, 9, 1, defaults_stream);

  // Every refusal once, between frames that are taken.
  std::vector<std::uint8_t> refusals = {'n', 'o', 'i', 's', 'e'};
  append_bytes(refusals, raw_frame(true, 0, {0, 0, 4, 3, 2, 12, 0x81, 4, 3}, 50));  // MAVLink 1
  append_bytes(refusals, raw_frame(false, 1, {1, 2, 3, 4}, 124));    // unhandled (SYS_STATUS)
  append_bytes(refusals, raw_frame(false, 0x012345, {1, 2, 3}, 0));  // unknown id
  // Longer than aloft's HEARTBEAT: taken, the extra bytes ignored.
  append_bytes(refusals, raw_frame(false, 0, std::vector<std::uint8_t>(12, 5), 50));
  append_bytes(refusals, raw_frame(false, 245, {1, 2}, 130, 0x04));  // unsupported flags
  std::vector<std::uint8_t> corrupted = plain.write(samples[5]);
  corrupted[14] ^= 0x20;
  append_bytes(refusals, corrupted);
  append_bytes(refusals, plain.write(samples[0]));
  write_mavlink_seed("every_refusal", false, 7, 4, refusals);

  // With the key: unsigned, wrongly signed, replayed and too old, then a good one.
  std::vector<std::uint8_t> keyed = plain.write(samples[0]);
  append_bytes(keyed, stranger.write(samples[1], fuzz::kMavlinkNow));
  const std::vector<std::uint8_t> once = signing.write(samples[2], fuzz::kMavlinkNow + 100);
  append_bytes(keyed, once);
  append_bytes(keyed, once);
  FrameWriter old(3, 1, SigningIdentity{fuzz::mavlink_fuzz_key(), 2});
  append_bytes(keyed, old.write(samples[3], fuzz::kMavlinkNow - bus::kNewStreamWindow - 1));
  append_bytes(keyed, signing.write(samples[4], fuzz::kMavlinkNow + 200));
  write_mavlink_seed("keyed_refusals", true, 3, 6, keyed);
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

  write_mavlink_seeds();
  std::printf("%d seeds written under %s\n", written, out_dir.c_str());
  return 0;
}
