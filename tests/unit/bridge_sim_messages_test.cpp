// What aloft-sim publishes (daemon/bridge/sim_messages.*): real simulator output survives the
// wire both ways, and each kind of corrupted message is refused with the field named.
#include "bridge/sim_messages.hpp"

#include "aloft/world/scenario_loader.hpp"

#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;
using test::over_the_wire;

Scenario default_scenario() { return test::shipped_scenario("default"); }

const double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(BridgeSimMessages, TheSimulatorsFramesAndClassificationsSurviveTheWire) {
  const Scenario scenario = default_scenario();
  const Mission& mission = scenario.mission;
  Simulator sim(scenario);
  // Hover with the camera turning, so frames both see agents and miss them.
  Command command;
  int frames = 0, detections = 0;
  for (int k = 0; k < 200 && !sim.ended(); ++k) {
    command.sequence = static_cast<std::uint64_t>(k + 1);
    command.camera_heading_rad = 0.1 * k;
    const StepResult step = sim.step(0.1, command);
    for (const SensorFrame& frame : step.frames) {
      const Decoded<SensorFrame> back =
          from_message(over_the_wire(to_message(frame, mission, 7)), mission);
      ASSERT_TRUE(back.value) << back.error;
      EXPECT_EQ(back.value->time_s, frame.time_s);
      EXPECT_EQ(back.value->camera.position(), frame.camera.position());
      EXPECT_EQ(back.value->camera.heading_rad(), frame.camera.heading_rad());
      EXPECT_EQ(back.value->camera.fov_rad(), frame.camera.fov_rad());
      EXPECT_EQ(back.value->camera.range_m(), frame.camera.range_m());
      ASSERT_EQ(back.value->detections.size(), frame.detections.size());
      for (std::size_t i = 0; i < frame.detections.size(); ++i) {
        EXPECT_EQ(back.value->detections[i], frame.detections[i]) << "agent " << i;
        detections += frame.detections[i] ? 1 : 0;
      }
      ++frames;
    }
  }
  EXPECT_GT(frames, 100);
  EXPECT_GT(detections, 0);  // something was seen, so ids were mapped both ways

  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    if (mission.agents[i].kind != AgentKind::target) continue;
    const ClassificationEvent event{12.5, static_cast<int>(i)};
    const Decoded<ClassificationEvent> back =
        from_message(over_the_wire(to_message(event, mission, 1)), mission);
    ASSERT_TRUE(back.value) << back.error;
    EXPECT_EQ(back.value->target, event.target);
    EXPECT_EQ(back.value->time_s, 12.5);
  }
}

TEST(BridgeSimMessages, VehicleStateAndScoreSurviveTheWire) {
  const Mission mission = default_scenario().mission;
  VehicleState state;
  state.time_s = 3.25;
  state.position = {12.0, 34.0};
  state.velocity = {-1.5, 2.0};
  state.camera_heading_rad = -0.75;
  state.mode = VehicleMode::classifying;
  state.episode_over = true;
  const Decoded<VehicleState> back = from_message(over_the_wire(to_message(state, 9)), mission);
  ASSERT_TRUE(back.value) << back.error;
  EXPECT_EQ(back.value->time_s, state.time_s);
  EXPECT_EQ(back.value->position, state.position);
  EXPECT_EQ(back.value->velocity, state.velocity);
  EXPECT_EQ(back.value->camera_heading_rad, state.camera_heading_rad);
  EXPECT_EQ(back.value->mode, state.mode);
  EXPECT_TRUE(back.value->episode_over);

  ScoreReport report;
  report.time_s = 100.0;
  report.score = {20.0, 3.5, 50.0, 30.0};
  report.classified_targets = 1;
  report.finished = true;
  report.refused_commands = 2;
  const score_t message = over_the_wire(to_message(report, 4));
  EXPECT_EQ(message.value, 56.5);
  const Decoded<ScoreReport> score = from_message(message);
  ASSERT_TRUE(score.value) << score.error;
  EXPECT_EQ(score.value->score.value(), 56.5);
  EXPECT_EQ(score.value->classified_targets, 1);
  EXPECT_TRUE(score.value->finished);
  EXPECT_EQ(score.value->refused_commands, 2);
}

TEST(BridgeSimMessages, AValueInitialisedMessageDecodesItsDoubles) {
  // lcm_coretypes.h writes doubles through int64_t pointers; with strict aliasing GCC kept the
  // zeros of `{}` (lcmtypes/CMakeLists.txt compiles the types' users without it).
  VehicleState state;
  state.time_s = 3.25;
  state.position = {12.0, 34.0};
  const std::vector<std::uint8_t> bytes = bytes_of(to_message(state, 9));
  const bus::DecodeResult<vehicle_state_t> wire = bus::decode<vehicle_state_t>(bytes);
  ASSERT_TRUE(wire) << wire.reason();
  const vehicle_state_t& decoded = *wire.message;
  EXPECT_EQ(decoded.sim_time_s, 3.25);
  EXPECT_EQ(decoded.x_m, 12.0);
}

vehicle_state_t good_state() {
  VehicleState state;
  state.position = {50.0, 50.0};
  return to_message(state, 1);
}

TEST(BridgeSimMessages, RefusesCorruptedVehicleStatesNamingTheField) {
  const Mission mission = default_scenario().mission;
  const auto error_of = [&](const vehicle_state_t& m) { return from_message(m, mission).error; };
  vehicle_state_t m = good_state();
  EXPECT_EQ(error_of(m), "");
  m.x_m = kNan;
  EXPECT_EQ(error_of(m), "position: not finite");
  m = good_state();
  m.y_m = mission.bounds.max.y() + 1.0;
  EXPECT_EQ(error_of(m), "position: outside the world");
  m = good_state();
  m.sim_time_s = -1.0;
  EXPECT_EQ(error_of(m), "sim_time_s: must be finite and >= 0");
  m = good_state();
  m.vx_mps = 1e6;
  EXPECT_EQ(error_of(m).rfind("velocity: faster than", 0), 0u);
  m = good_state();
  m.camera_heading_rad = HUGE_VAL;
  EXPECT_EQ(error_of(m), "camera_heading_rad: not finite");
  m = good_state();
  m.mode = 9;
  EXPECT_EQ(error_of(m), "mode: unknown mode 9");
}

detections_t good_frame(const Mission& mission) {
  SensorFrame frame;
  frame.time_s = 1.0;
  frame.camera = Camera({50.0, 50.0}, 0.0, 1.5, 60.0);
  frame.detections.assign(mission.agents.size(), std::nullopt);
  frame.detections[0] = Vec2(70.0, 50.0);
  return to_message(frame, mission, 1);
}

TEST(BridgeSimMessages, RefusesCorruptedDetectionsNamingTheField) {
  const Mission mission = default_scenario().mission;
  const auto error_of = [&](const detections_t& m) { return from_message(m, mission).error; };
  detections_t m = good_frame(mission);
  ASSERT_EQ(error_of(m), "");
  m.detections[0].agent_id = "ghost";
  EXPECT_EQ(error_of(m), "detections[0].agent_id: unknown agent 'ghost'");
  m = good_frame(mission);
  m.detections.push_back(m.detections[0]);
  m.num_detections = 2;
  EXPECT_EQ(error_of(m), "detections[1]: a second detection of '" + mission.agents[0].id + "'");
  m = good_frame(mission);
  m.num_detections = 1000;
  EXPECT_EQ(error_of(m).rfind("detections: count 1000", 0), 0u);
  m = good_frame(mission);
  m.detections[0].x_m = kNan;
  EXPECT_EQ(error_of(m), "detections[0]: not finite");
  m = good_frame(mission);
  // Range 60 m plus the noise's reach P_max / α (10 m by default): 75 m away cannot be drawn.
  m.detections[0].x_m = 125.0;
  EXPECT_EQ(error_of(m), "detections[0]: farther from the camera than its range and noise allow");
  m = good_frame(mission);
  m.camera_fov_rad = 7.0;
  EXPECT_EQ(error_of(m), "camera_fov_rad: must be in (0, 2 pi]");
  m = good_frame(mission);
  m.camera_range_m = 0.0;
  EXPECT_EQ(error_of(m), "camera_range_m: must be finite and > 0");
  m = good_frame(mission);
  m.camera_x_m = -5.0;
  EXPECT_EQ(error_of(m), "camera: outside the world");
}

TEST(BridgeSimMessages, RefusesAClassificationOfWhatIsNoTargetAndBadScores) {
  const Mission mission = default_scenario().mission;
  classification_t c;
  c.sim_time_s = 1.0;
  c.target_id = "nobody";
  EXPECT_EQ(from_message(c, mission).error, "target_id: 'nobody' is no observation target");
  for (const AgentSpec& agent : mission.agents) {
    if (agent.kind != AgentKind::danger) continue;
    c.target_id = agent.id;  // a danger is not classified
    EXPECT_FALSE(from_message(c, mission).value);
  }
  score_t s = to_message(ScoreReport{}, 1);
  s.danger_cost = kNan;
  EXPECT_EQ(from_message(s).error, "score: a term is not finite");
  s = to_message(ScoreReport{}, 1);
  s.refused_commands = -3;
  EXPECT_EQ(from_message(s).error, "refused_commands: negative");
}

}  // namespace
}  // namespace aloft::bridge
