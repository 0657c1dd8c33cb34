// aloft-sim's PX4 emulation (tools/sim/px4_emulation.hpp) flying a real Simulator on the shipped
// default scenario: offboard entry and loss, arming, the NED <-> aloft mapping, landing and the
// finish, the payload's classify intent, refused setpoints and the telemetry's rates. Time is
// the Simulator's: steps of 0.05 s.
#include "px4_emulation.hpp"

#include "support/offboard_messages.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <variant>
#include <vector>

namespace aloft::sim_tool {
namespace {

namespace mav = aloft::mavlink;

constexpr double kStep_s = 0.05;
constexpr double kPi = std::numbers::pi;

using mav::test::command_long;
using mav::test::position_setpoint;
using mav::test::px4_set_mode;

const mav::CommandLong kOffboard = mav::test::px4_offboard();
const mav::CommandLong kHold = mav::test::px4_hold();
const mav::CommandLong kArm = mav::test::arm();
const mav::CommandLong kDisarm = command_long(mav::kCommandComponentArmDisarm, 0);
const mav::CommandLong kLand = command_long(mav::kCommandNavLand);

template <typename Wanted>
std::vector<Wanted> all_of(const std::vector<mav::Message>& messages) {
  std::vector<Wanted> found;
  for (const mav::Message& message : messages)
    if (const Wanted* wanted = std::get_if<Wanted>(&message)) found.push_back(*wanted);
  return found;
}

long refused_for(const Px4EmulationCounts& counts, SetpointRefusal refusal) {
  return counts.setpoints_refused[static_cast<std::size_t>(refusal)];
}

// A Simulator on a shipped scenario and the emulation in front of it, fed as the live loop does:
// frames stamped with the time of the step about to be flown, then the step, then the report.
class Rig {
 public:
  explicit Rig(Scenario scenario = test::shipped_scenario("default"),
               Px4EmulationOptions options = {})
      : sim(std::move(scenario)), px4(sim.mission(), options) {}

  void send(const mav::Message& message) {
    px4.receive(header_, message, sim.time_s());
    collect();
  }
  // The result in the ack of `command`.
  std::uint8_t ask(const mav::CommandLong& command) {
    const std::size_t before = sent.size();
    send(command);
    const std::vector<mav::Message> answer(sent.begin() + static_cast<long>(before), sent.end());
    const std::vector<mav::CommandAck> acks = all_of<mav::CommandAck>(answer);
    EXPECT_EQ(acks.size(), 1u);
    if (acks.empty()) return 255;
    EXPECT_EQ(acks[0].command, command.command);
    return acks[0].result;
  }
  // One step; returns the command the Simulator flew.
  Command step() {
    Command flown = px4.command_for_step(sim);
    sim.step(kStep_s, flown);
    px4.report(sim);
    collect();
    return flown;
  }
  // Steps for `duration_s`, sending `setpoint` before each step (a 20 Hz stream) when given.
  void fly_for(double duration_s, std::optional<mav::SetPositionTargetLocalNed> setpoint) {
    const double until_s = sim.time_s() + duration_s - 1e-9;
    while (sim.time_s() < until_s) {
      if (setpoint) send(*setpoint);
      step();
    }
  }
  // Streams `setpoint` for 1 s, then asks for OFFBOARD and arms: in the air from the next step.
  void take_off_towards(const mav::SetPositionTargetLocalNed& setpoint) {
    fly_for(1.0, setpoint);
    send(setpoint);
    ASSERT_EQ(ask(kOffboard), mav::kResultAccepted);
    ASSERT_EQ(ask(kArm), mav::kResultAccepted);
  }
  // Streams `setpoint` until the vehicle is there (at most max_s).
  void fly_to(const mav::SetPositionTargetLocalNed& setpoint, double max_s) {
    const Vec2 there = aloft_of_ned(setpoint.x, setpoint.y);
    const double until_s = sim.time_s() + max_s;
    while ((sim.vehicle_position() - there).norm() > 1e-9 && sim.time_s() < until_s) {
      send(setpoint);
      step();
    }
    ASSERT_LE((sim.vehicle_position() - there).norm(), 1e-9) << "at " << sim.time_s() << " s";
  }
  std::vector<mav::Message> take_sent() { return std::exchange(sent, {}); }

  Simulator sim;
  Px4Emulation px4;
  std::vector<mav::Message> sent;  // everything the emulation asked to send, in order

 private:
  void collect() {
    for (mav::Message& message : px4.take_outgoing()) sent.push_back(std::move(message));
  }
  // An offboard computer: system 1, component 191.
  mav::FrameHeader header_{0, 0, 0, 1, mav::kComponentOnboardComputer, 0};
};

TEST(Px4Emulation, StartsOnTheGroundDisarmedInHoldAndSaysSo) {
  Rig rig;
  rig.step();
  const auto beats = all_of<mav::Heartbeat>(rig.sent);
  ASSERT_EQ(beats.size(), 1u);
  EXPECT_EQ(beats[0].type, mav::kTypeQuadrotor);
  EXPECT_EQ(beats[0].autopilot, mav::kAutopilotPx4);
  EXPECT_EQ(beats[0].base_mode, mav::kModeFlagCustomModeEnabled);
  EXPECT_EQ(beats[0].custom_mode, mav::px4_custom_mode(4, 3));
  EXPECT_EQ(beats[0].system_status, mav::kStateStandby);
  const auto states = all_of<mav::ExtendedSysState>(rig.sent);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].landed_state, mav::kLandedOnGround);
  EXPECT_FALSE(rig.px4.in_air());
}

TEST(Px4Emulation, OffboardIsRefusedWithoutAStreamAndTakenAfterTwoHertzForASecond) {
  Rig rig;
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  EXPECT_EQ(rig.px4.mode(), Px4Mode::hold);
  ASSERT_FALSE(all_of<mav::StatusText>(rig.sent).empty());

  // 2 Hz: setpoints at 0, 0.5 and 1.0 s. At 0.5 s the stream is too short; at 1.0 s it has
  // lasted a second.
  const auto setpoint = position_setpoint(10, 10);
  rig.send(setpoint);
  rig.fly_for(0.5, std::nullopt);
  rig.send(setpoint);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  rig.fly_for(0.5, std::nullopt);
  rig.send(setpoint);
  EXPECT_NEAR(rig.sim.time_s(), 1.0, 1e-9);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultAccepted);
  EXPECT_EQ(rig.px4.mode(), Px4Mode::offboard);
  EXPECT_EQ(rig.px4.counts().setpoints_taken, 3);
}

TEST(Px4Emulation, OffboardIsRefusedAfterLessThanASecondOfStreamOrAGapOverHalfASecond) {
  Rig rig;
  const auto setpoint = position_setpoint(10, 10);
  rig.fly_for(0.95, setpoint);  // 20 Hz from 0 to 0.9 s
  rig.send(setpoint);           // 0.95 s
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  // A gap of 0.55 s starts the stream again: a second more is needed.
  rig.fly_for(0.55, std::nullopt);
  rig.send(setpoint);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  rig.fly_for(0.95, setpoint);
  rig.send(setpoint);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  rig.step();
  rig.send(setpoint);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultAccepted);
  // The stream's latest more than 0.5 s ago: refused, even after a long stream (from HOLD).
  ASSERT_EQ(rig.ask(kHold), mav::kResultAccepted);
  rig.fly_for(0.55, std::nullopt);
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
}

TEST(Px4Emulation, ArmsOnTheGroundDisarmsOnlyThereAndSaysSoInItsHeartbeat) {
  Rig rig;
  EXPECT_EQ(rig.ask(kArm), mav::kResultAccepted);
  EXPECT_TRUE(rig.px4.armed());
  rig.take_sent();
  rig.step();
  auto beats = all_of<mav::Heartbeat>(rig.take_sent());
  ASSERT_EQ(beats.size(), 1u);  // at once, as the state changed
  EXPECT_EQ(beats[0].base_mode, mav::kModeFlagCustomModeEnabled | mav::kModeFlagSafetyArmed);
  EXPECT_EQ(beats[0].system_status, mav::kStateActive);
  // Armed in HOLD on the ground: it stays there.
  rig.fly_for(1.0, std::nullopt);
  EXPECT_FALSE(rig.px4.in_air());
  EXPECT_EQ(rig.sim.vehicle_position(), rig.sim.mission().vehicle.start);
  EXPECT_EQ(rig.ask(kDisarm), mav::kResultAccepted);
  EXPECT_FALSE(rig.px4.armed());
  EXPECT_EQ(rig.ask(command_long(mav::kCommandComponentArmDisarm, 0.5f)), mav::kResultDenied);

  rig.take_off_towards(position_setpoint(10, 10));
  rig.step();
  EXPECT_TRUE(rig.px4.in_air());
  EXPECT_EQ(rig.ask(kDisarm), mav::kResultTemporarilyRejected);
  EXPECT_TRUE(rig.px4.armed());
  EXPECT_EQ(rig.px4.counts().commands_acked[mav::kResultAccepted], 4);
  EXPECT_EQ(rig.px4.counts().commands_acked[mav::kResultTemporarilyRejected], 1);
  EXPECT_EQ(rig.px4.counts().commands_acked[mav::kResultDenied], 1);
}

TEST(Px4Emulation, ASetpointIsFlownToItsAloftPointWithTheCameraPointedByItsYaw) {
  Rig rig;
  const auto setpoint = position_setpoint(10, 30, 0.0f);  // north 10, east 30, facing north
  rig.take_off_towards(setpoint);
  rig.send(setpoint);
  const Command flown = rig.step();
  EXPECT_EQ(flown.action, Action::fly);
  ASSERT_EQ(flown.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(flown.waypoints[0].x(), 30.0);  // aloft x = east
  EXPECT_DOUBLE_EQ(flown.waypoints[0].y(), 10.0);  // aloft y = north
  EXPECT_NEAR(flown.camera_heading_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(rig.sim.camera().heading_rad(), kPi / 2, 1e-12);
  // The same setpoint again is the same command; the vehicle flies east at the mission's speed.
  rig.take_sent();
  rig.send(setpoint);
  EXPECT_EQ(rig.step().sequence, flown.sequence);
  const auto local = all_of<mav::LocalPositionNed>(rig.take_sent());
  ASSERT_EQ(local.size(), 1u);
  EXPECT_FLOAT_EQ(local[0].vx, 0.0f);
  EXPECT_FLOAT_EQ(local[0].vy, static_cast<float>(rig.sim.mission().vehicle.speed_mps));
  EXPECT_FLOAT_EQ(local[0].z, mav::test::kSetpointDown_m);
  EXPECT_EQ(local[0].time_boot_ms, static_cast<std::uint32_t>(std::lround(rig.sim.time_s() * 1e3)));

  rig.fly_to(setpoint, 5.0);
  rig.take_sent();
  rig.step();
  const auto at = all_of<mav::LocalPositionNed>(rig.sent);
  const auto attitude = all_of<mav::Attitude>(rig.sent);
  const auto target = all_of<mav::PositionTargetLocalNed>(rig.sent);
  ASSERT_EQ(at.size(), 1u);
  ASSERT_EQ(attitude.size(), 1u);
  ASSERT_EQ(target.size(), 1u);
  EXPECT_FLOAT_EQ(at[0].x, 10.0f);
  EXPECT_FLOAT_EQ(at[0].y, 30.0f);
  EXPECT_FLOAT_EQ(at[0].vy, 0.0f);
  EXPECT_NEAR(attitude[0].yaw, 0.0f, 1e-6);
  EXPECT_FLOAT_EQ(target[0].x, 10.0f);
  EXPECT_FLOAT_EQ(target[0].y, 30.0f);
  EXPECT_EQ(target[0].type_mask, mav::kPositionAndYaw);

  // A new yaw is a new command: east (pi/2) points the camera along aloft +x.
  rig.send(position_setpoint(10, 30, static_cast<float>(kPi / 2)));
  const Command turned = rig.step();
  EXPECT_NE(turned.sequence, flown.sequence);
  EXPECT_NEAR(turned.camera_heading_rad, 0.0, 1e-6);
}

TEST(Px4Emulation, YawAndHeadingMapBothWaysWrapped) {
  EXPECT_NEAR(heading_of_yaw(0.0), kPi / 2, 1e-12);                // north
  EXPECT_NEAR(heading_of_yaw(kPi / 2), 0.0, 1e-12);                // east
  EXPECT_NEAR(heading_of_yaw(kPi), -kPi / 2, 1e-12);               // south
  EXPECT_NEAR(heading_of_yaw(-kPi / 2), kPi, 1e-12);               // west: pi, not -pi
  EXPECT_NEAR(yaw_of_heading(kPi / 2), 0.0, 1e-12);                // +y is north
  EXPECT_NEAR(yaw_of_heading(-3 * kPi / 4), -3 * kPi / 4, 1e-12);  // south-west
  EXPECT_NEAR(yaw_of_heading(3 * kPi / 4), -kPi / 4, 1e-12);       // north-west
  EXPECT_EQ(aloft_of_ned(10, 30), Vec2(30, 10));
}

TEST(Px4Emulation, LosingTheSetpointsHoldsExactlyAfterTheTimeoutAndStaysInHold) {
  Rig rig;
  const auto setpoint = position_setpoint(10, 60);
  rig.take_off_towards(setpoint);
  rig.fly_for(2.0, setpoint);
  rig.send(setpoint);
  const double last_setpoint_s = rig.sim.time_s();
  rig.step();
  // No more setpoints: the step starting one step before the timeout is still flown in OFFBOARD,
  // the one at the timeout in HOLD.
  const double timeout_s = 1.0;
  while (rig.sim.time_s() < last_setpoint_s + timeout_s - kStep_s - 1e-9) rig.step();
  rig.take_sent();
  const Command before = rig.step();
  EXPECT_EQ(rig.px4.mode(), Px4Mode::offboard) << "at " << rig.sim.time_s() << " s";
  EXPECT_EQ(before.action, Action::fly);
  EXPECT_TRUE(all_of<mav::StatusText>(rig.sent).empty());
  EXPECT_NEAR(rig.sim.time_s(), last_setpoint_s + timeout_s, 1e-9);
  const Command held = rig.step();
  EXPECT_EQ(rig.px4.mode(), Px4Mode::hold);
  EXPECT_EQ(held.action, Action::hover);
  EXPECT_EQ(rig.px4.counts().offboard_losses, 1);
  const auto texts = all_of<mav::StatusText>(rig.sent);
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_EQ(texts[0].text, "Offboard control lost: HOLD");
  EXPECT_EQ(texts[0].severity, mav::kSeverityWarning);
  const auto beats = all_of<mav::Heartbeat>(rig.sent);
  ASSERT_FALSE(beats.empty());
  EXPECT_EQ(beats.back().custom_mode, mav::px4_custom_mode(4, 3));  // told in that step
  const std::vector<Px4Event> events = rig.px4.take_events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().text, "offboard lost: HOLD");
  EXPECT_NEAR(events.back().time_s, last_setpoint_s + timeout_s, 1e-9);

  // It hovers where it is, short of the setpoint, and setpoints alone do not bring OFFBOARD back.
  const Vec2 where = rig.sim.vehicle_position();
  EXPECT_GT((where - aloft_of_ned(setpoint.x, setpoint.y)).norm(), 1.0);
  rig.fly_for(3.0, setpoint);
  EXPECT_EQ(rig.px4.mode(), Px4Mode::hold);
  EXPECT_EQ(rig.sim.vehicle_position(), where);
  EXPECT_TRUE(rig.px4.in_air());
  // A new DO_SET_MODE does.
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultAccepted);
  rig.step();
  EXPECT_NE(rig.sim.vehicle_position(), where);
}

TEST(Px4Emulation, TheOffboardLossTimeoutIsAnOption) {
  Px4EmulationOptions options;
  options.offboard_loss_timeout_s = 0.3;
  Rig rig(test::shipped_scenario("default"), options);
  const auto setpoint = position_setpoint(10, 60);
  rig.take_off_towards(setpoint);
  rig.step();
  for (int step = 0; step < 5; ++step) rig.step();  // 0.3 s after the last setpoint
  EXPECT_EQ(rig.px4.mode(), Px4Mode::offboard);
  rig.step();
  EXPECT_EQ(rig.px4.mode(), Px4Mode::hold);
}

TEST(Px4Emulation, LandingInsideAFinishAreaFinishesTheEpisode) {
  Rig rig;
  // default.yaml: start (10, 10), a finish area [175, 195] x [5, 25] worth 20, nothing between.
  const auto setpoint = position_setpoint(15, 185);
  rig.take_off_towards(setpoint);
  rig.fly_to(setpoint, 30.0);
  EXPECT_FALSE(rig.sim.ended());
  EXPECT_EQ(rig.ask(kLand), mav::kResultAccepted);
  EXPECT_EQ(rig.px4.mode(), Px4Mode::land);
  EXPECT_FALSE(rig.px4.armed());
  EXPECT_FALSE(rig.px4.in_air());
  rig.take_sent();
  const Command flown = rig.step();
  EXPECT_EQ(flown.action, Action::finish);
  EXPECT_TRUE(flown.waypoints.empty());
  EXPECT_EQ(rig.sim.episode_end(), EpisodeEnd::finished);
  EXPECT_DOUBLE_EQ(rig.sim.score().finish_reward, 20.0);
  const auto beats = all_of<mav::Heartbeat>(rig.sent);
  ASSERT_EQ(beats.size(), 1u);
  EXPECT_EQ(beats[0].base_mode, mav::kModeFlagCustomModeEnabled);
  EXPECT_EQ(beats[0].custom_mode, mav::px4_custom_mode(4, 6));
  const auto states = all_of<mav::ExtendedSysState>(rig.sent);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].landed_state, mav::kLandedOnGround);
  const auto local = all_of<mav::LocalPositionNed>(rig.sent);
  ASSERT_EQ(local.size(), 1u);
  EXPECT_FLOAT_EQ(local[0].z, 0.0f);
  // The episode is over: no arming again.
  EXPECT_EQ(rig.ask(kArm), mav::kResultDenied);
}

TEST(Px4Emulation, LandingOutsideAFinishAreaLandsThereAndTheEpisodeGoesOn) {
  Rig rig;
  const auto setpoint = position_setpoint(10, 30);
  rig.take_off_towards(setpoint);
  rig.fly_to(setpoint, 5.0);
  EXPECT_EQ(rig.ask(px4_set_mode(mav::kPx4MainAuto, mav::kPx4SubAutoLand)), mav::kResultAccepted);
  rig.step();
  EXPECT_FALSE(rig.sim.ended());
  EXPECT_DOUBLE_EQ(rig.sim.score().finish_reward, 0.0);
  // On the ground it does not move, whatever is streamed, until armed in OFFBOARD again.
  rig.fly_for(1.0, position_setpoint(10, 60));
  EXPECT_EQ(rig.sim.vehicle_position(), Vec2(30, 10));
  EXPECT_FALSE(rig.px4.in_air());
  EXPECT_EQ(rig.ask(kArm), mav::kResultAccepted);
  rig.step();
  EXPECT_FALSE(rig.px4.in_air());  // armed in LAND: still on the ground
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultAccepted);
  rig.send(position_setpoint(10, 60));
  rig.step();
  EXPECT_TRUE(rig.px4.in_air());
  EXPECT_GT(rig.sim.vehicle_position().x(), 30.0);
}

TEST(Px4Emulation, AFreshClassifyIntentMakesTheSimulatorClassify) {
  Rig rig;
  const Mission& mission = rig.sim.mission();
  const int target = test::first_target(mission);
  ASSERT_GE(target, 0);
  Command classify;
  classify.sequence = 7;
  classify.action = Action::classify;
  classify.target = target;
  // On the ground the payload's intent changes nothing.
  rig.px4.take_payload_command(classify, rig.sim.time_s());
  EXPECT_EQ(rig.step().action, Action::hover);

  const auto setpoint = position_setpoint(10, 30, 0.5f);
  rig.take_off_towards(setpoint);
  rig.px4.take_payload_command(classify, rig.sim.time_s());
  rig.send(setpoint);
  const Command flown = rig.step();
  EXPECT_EQ(flown.action, Action::classify);
  EXPECT_EQ(flown.target, target);
  ASSERT_EQ(flown.waypoints.size(), 1u);
  EXPECT_EQ(flown.waypoints[0], Vec2(30, 10));
  EXPECT_NEAR(flown.camera_heading_rad, kPi / 2 - 0.5, 1e-6);
  EXPECT_EQ(rig.sim.active_command().action, Action::classify);
  // Refreshed, it is the same command; stale after 0.5 s, the Simulator flies on without it.
  const double refreshed_s = rig.sim.time_s();
  rig.px4.take_payload_command(classify, refreshed_s);
  rig.send(setpoint);
  EXPECT_EQ(rig.step().sequence, flown.sequence);
  while (rig.sim.time_s() < refreshed_s + 0.5 - 1e-9) {
    rig.send(setpoint);
    EXPECT_EQ(rig.step().action, Action::classify);
  }
  rig.send(setpoint);
  const Command after = rig.step();
  EXPECT_EQ(after.action, Action::fly);
  EXPECT_NE(after.sequence, flown.sequence);
  EXPECT_EQ(rig.sim.active_command().action, Action::fly);
  // A later FLY command of the payload ends the intent at once.
  rig.px4.take_payload_command(classify, rig.sim.time_s());
  rig.send(setpoint);
  EXPECT_EQ(rig.step().action, Action::classify);
  Command fly;
  fly.sequence = 8;
  fly.action = Action::fly;
  rig.px4.take_payload_command(fly, rig.sim.time_s());
  rig.send(setpoint);
  EXPECT_EQ(rig.step().action, Action::fly);
  // In HOLD it classifies hovering.
  rig.px4.take_payload_command(classify, rig.sim.time_s());
  ASSERT_EQ(rig.ask(kHold), mav::kResultAccepted);
  const Command hovering = rig.step();
  EXPECT_EQ(hovering.action, Action::classify);
  EXPECT_TRUE(hovering.waypoints.empty());
  // Each start and end of classifying is logged, the target by its id.
  int starts = 0, ends = 0;
  for (const Px4Event& event : rig.px4.take_events()) {
    starts += event.text == "the payload classifies " + mission.agents[target].id;
    ends += event.text == "the payload stops classifying";
  }
  EXPECT_EQ(starts, 3);
  EXPECT_EQ(ends, 2);
}

TEST(Px4Emulation, RefusedSetpointsAreCountedByReasonAndChangeNothing) {
  Rig rig;
  const auto good = position_setpoint(10, 30);
  auto nan = good;
  nan.x = std::numeric_limits<float>::quiet_NaN();
  auto infinite_yaw = good;
  infinite_yaw.yaw = std::numeric_limits<float>::infinity();
  auto body_frame = good;
  body_frame.coordinate_frame = 8;  // MAV_FRAME_BODY_NED
  auto velocity_only = good;        // the position's ignore bits set: a velocity setpoint
  velocity_only.type_mask = mav::kIgnoreAcceleration | mav::kIgnoreYawRate | 1 | 2 | 4;
  auto other_system = good;
  other_system.target_system = 2;
  auto other_component = good;
  other_component.target_component = 5;
  const std::vector<mav::SetPositionTargetLocalNed> refused{
      nan, infinite_yaw, body_frame, velocity_only, other_system, other_component};

  // Refused setpoints are no stream: OFFBOARD stays refused after 1.5 s of them.
  for (int step = 0; step < 30; ++step) {
    for (const auto& setpoint : refused) rig.send(setpoint);
    rig.step();
  }
  EXPECT_EQ(rig.ask(kOffboard), mav::kResultTemporarilyRejected);
  const Px4EmulationCounts& counts = rig.px4.counts();
  EXPECT_EQ(counts.setpoints_taken, 0);
  EXPECT_EQ(refused_for(counts, SetpointRefusal::not_finite), 60);
  EXPECT_EQ(refused_for(counts, SetpointRefusal::not_local_ned), 30);
  EXPECT_EQ(refused_for(counts, SetpointRefusal::not_position_and_yaw), 30);
  EXPECT_EQ(refused_for(counts, SetpointRefusal::addressed_elsewhere), 60);
  EXPECT_EQ(counts.setpoints_refused_total(), 180);

  // In OFFBOARD, flying a good setpoint: refused ones do not change the command flown.
  rig.take_off_towards(good);
  rig.send(good);
  const Command flown = rig.step();
  for (const auto& setpoint : refused) {
    rig.send(setpoint);
    const Command next = rig.step();
    EXPECT_EQ(next.sequence, flown.sequence);
    EXPECT_EQ(next.waypoints, flown.waypoints);
  }
  EXPECT_EQ(counts.setpoints_taken, 22);  // 21 streamed by take_off_towards, then one
  EXPECT_EQ(rig.sim.refused_commands(), 0);
}

TEST(Px4Emulation, AnyMaskGivingPositionAndYawIsFlownAsAPositionButNotPx4SetpointTypes) {
  Rig rig;
  const auto plain = position_setpoint(10, 30);
  rig.take_off_towards(plain);
  rig.send(plain);
  const Command flown = rig.step();
  ASSERT_EQ(flown.action, Action::fly);

  // Velocity and acceleration as feed-forward (their ignore bits clear, the fields set), yaw rate
  // given, and the force flag: taken, but the vehicle still flies to the position (the same
  // command), the rest ignored.
  auto feed_forward = plain;
  feed_forward.vx = 3.0f;
  feed_forward.vy = -2.0f;
  feed_forward.afx = 1.0f;
  feed_forward.yaw_rate = 0.5f;
  const long taken_before = rig.px4.counts().setpoints_taken;
  for (const std::uint16_t mask :
       {std::uint16_t{0}, std::uint16_t{mav::kIgnoreAcceleration | mav::kIgnoreYawRate},
        std::uint16_t{mav::kIgnoreVelocity}, std::uint16_t{512 | mav::kIgnoreVelocity}}) {
    feed_forward.type_mask = mask;
    rig.send(feed_forward);
    const Command next = rig.step();
    EXPECT_EQ(next.sequence, flown.sequence) << "type_mask " << mask;
    EXPECT_EQ(next.waypoints, flown.waypoints) << "type_mask " << mask;
  }
  EXPECT_EQ(rig.px4.counts().setpoints_taken, taken_before + 4);
  EXPECT_EQ(rig.px4.counts().setpoints_refused_total(), 0);

  // The yaw ignored, or z: not position and yaw. PX4's setpoint types (bits 12-15: takeoff
  // 0x1000, land 0x2000, loiter 0x3000, idle 0x4000), whatever the rest: refused as such.
  auto elsewhere = position_setpoint(40, 30);  // what a taken one would change
  elsewhere.type_mask = mav::kPositionAndYaw | 1024;
  rig.send(elsewhere);
  elsewhere.type_mask = mav::kPositionAndYaw | 4;
  rig.send(elsewhere);
  for (const std::uint16_t setpoint_type : {0x1000, 0x2000, 0x3000, 0x4000, 0x8000}) {
    elsewhere.type_mask = static_cast<std::uint16_t>(mav::kPositionAndYaw | setpoint_type);
    rig.send(elsewhere);
  }
  const Command after = rig.step();
  EXPECT_EQ(after.sequence, flown.sequence);
  const Px4EmulationCounts& counts = rig.px4.counts();
  EXPECT_EQ(refused_for(counts, SetpointRefusal::not_position_and_yaw), 2);
  EXPECT_EQ(refused_for(counts, SetpointRefusal::px4_setpoint_type), 5);
  EXPECT_STREQ(describe(SetpointRefusal::px4_setpoint_type),
               "PX4 takeoff, land, loiter or idle setpoint");
}

TEST(Px4Emulation, ASetpointOutsideTheWorldIsRefusedByTheSimulatorOnce) {
  Rig rig;
  const auto setpoint = position_setpoint(10, 30);
  rig.take_off_towards(setpoint);
  rig.fly_for(0.5, setpoint);
  const auto outside = position_setpoint(10, 500);  // east 500: the world is 200 m wide
  rig.fly_for(1.0, outside);
  EXPECT_EQ(rig.sim.refused_commands(), 1);
  EXPECT_EQ(rig.px4.counts().setpoints_taken, 21 + 10 + 20);
}

TEST(Px4Emulation, CommandsAreAnsweredAsPx4Does) {
  Scenario scenario = test::shipped_scenario("default");
  scenario.mission.vehicle.start = {30.0, 10.0};  // home: north 10, east 30
  Rig rig(scenario);
  rig.take_sent();
  EXPECT_EQ(rig.ask(command_long(mav::kCommandRequestMessage, 242)), mav::kResultAccepted);
  const auto home = all_of<mav::HomePosition>(rig.sent);
  ASSERT_EQ(home.size(), 1u);
  EXPECT_FLOAT_EQ(home[0].x, 10.0f);
  EXPECT_FLOAT_EQ(home[0].y, 30.0f);
  EXPECT_FLOAT_EQ(home[0].z, 0.0f);
  EXPECT_EQ(rig.ask(command_long(mav::kCommandRequestMessage, 33)), mav::kResultDenied);
  EXPECT_EQ(rig.ask(command_long(mav::kCommandSetMessageInterval, 32, 50000)),
            mav::kResultAccepted);
  EXPECT_EQ(rig.ask(command_long(mav::kCommandNavReturnToLaunch)), mav::kResultUnsupported);
  EXPECT_EQ(rig.ask(px4_set_mode(mav::kPx4MainPosctl)), mav::kResultUnsupported);
  EXPECT_EQ(rig.ask(command_long(mav::kCommandDoSetMode, 0, 6, 0)), mav::kResultUnsupported);
  EXPECT_EQ(rig.ask(command_long(mav::kCommandDoSetMode, 1, 6.5f, 0)), mav::kResultDenied);
  EXPECT_EQ(rig.ask(kHold), mav::kResultAccepted);

  // The ack goes back to its asker.
  rig.take_sent();
  rig.send(kHold);
  const auto acks = all_of<mav::CommandAck>(rig.sent);
  ASSERT_EQ(acks.size(), 1u);
  EXPECT_EQ(acks[0].target_system, 1);
  EXPECT_EQ(acks[0].target_component, mav::kComponentOnboardComputer);

  // Another vehicle's commands are neither obeyed nor answered.
  rig.take_sent();
  auto others = kArm;
  others.target_system = 2;
  rig.send(others);
  auto other_component = kArm;
  other_component.target_component = 100;
  rig.send(other_component);
  EXPECT_TRUE(rig.sent.empty());
  EXPECT_FALSE(rig.px4.armed());
  EXPECT_EQ(rig.px4.counts().commands_elsewhere, 2);
  auto broadcast = kArm;
  broadcast.target_system = 0;
  broadcast.target_component = 0;
  EXPECT_EQ(rig.ask(broadcast), mav::kResultAccepted);
  EXPECT_TRUE(rig.px4.armed());
}

TEST(Px4Emulation, TelemetryRatesOverTwoSeconds) {
  Rig rig;
  rig.fly_for(2.0, std::nullopt);  // 40 steps, on the ground, nothing changing
  EXPECT_EQ(all_of<mav::LocalPositionNed>(rig.sent).size(), 40u);
  EXPECT_EQ(all_of<mav::Attitude>(rig.sent).size(), 40u);
  EXPECT_EQ(all_of<mav::Heartbeat>(rig.sent).size(), 2u);  // at 0.05 and 1.05 s
  EXPECT_EQ(all_of<mav::ExtendedSysState>(rig.sent).size(), 2u);
  EXPECT_EQ(all_of<mav::HomePosition>(rig.sent).size(), 2u);
  EXPECT_EQ(all_of<mav::PositionTargetLocalNed>(rig.sent).size(), 0u);

  // In OFFBOARD, in the air: the target every step too; a change of state is told at once.
  const auto setpoint = position_setpoint(10, 150);
  rig.take_off_towards(setpoint);  // two changes: OFFBOARD, armed (in the same step)
  rig.take_sent();
  rig.fly_for(2.0, setpoint);
  const std::vector<mav::Message> sent = rig.take_sent();
  EXPECT_EQ(all_of<mav::LocalPositionNed>(sent).size(), 40u);
  EXPECT_EQ(all_of<mav::PositionTargetLocalNed>(sent).size(), 40u);
  EXPECT_EQ(all_of<mav::Heartbeat>(sent).size(), 2u);  // the change at once, then 1 s later
  const auto states = all_of<mav::ExtendedSysState>(sent);
  ASSERT_EQ(states.size(), 2u);
  EXPECT_EQ(states[0].landed_state, mav::kLandedInAir);
  const auto local = all_of<mav::LocalPositionNed>(sent);
  for (std::size_t index = 1; index < local.size(); ++index)
    EXPECT_EQ(local[index].time_boot_ms - local[index - 1].time_boot_ms, 50u);
}

TEST(Px4Emulation, EachStepsAttitudeComesBeforeItsPosition) {
  // A bridge reporting the vehicle on each LOCAL_POSITION_NED takes the newest ATTITUDE's yaw:
  // it must be the same step's.
  Rig rig;
  rig.fly_for(1.0, std::nullopt);
  std::optional<std::uint32_t> attitude_ms;
  int positions = 0;
  for (const mav::Message& message : rig.sent) {
    if (const auto* attitude = std::get_if<mav::Attitude>(&message))
      attitude_ms = attitude->time_boot_ms;
    if (const auto* position = std::get_if<mav::LocalPositionNed>(&message)) {
      ASSERT_TRUE(attitude_ms);
      EXPECT_EQ(*attitude_ms, position->time_boot_ms);
      ++positions;
    }
  }
  EXPECT_EQ(positions, 20);
}

}  // namespace
}  // namespace aloft::sim_tool
