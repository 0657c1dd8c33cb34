// Tests of tools/mavlink/offboard_handshake.hpp: the stream first; OFFBOARD asked for only when
// configured (once) or on request, arming first only when configured; retries once a second, at
// most five, each ack logged; the vehicle leaving OFFBOARD by itself; the hand-backs (commands
// gone, telemetry stale, exit) and the finish's land. Time is bridge seconds, passed in.
#include "offboard_handshake.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace aloft::mavlink_bridge {
namespace {

const std::uint32_t kOffboard = mavlink::px4_custom_mode(mavlink::kPx4MainOffboard);
const std::uint32_t kHold =
    mavlink::px4_custom_mode(mavlink::kPx4MainAuto, mavlink::kPx4SubAutoLoiter);
const std::uint32_t kLand =
    mavlink::px4_custom_mode(mavlink::kPx4MainAuto, mavlink::kPx4SubAutoLand);

mavlink::Heartbeat heartbeat(std::uint32_t custom_mode, bool armed = true,
                             std::uint8_t autopilot = mavlink::kAutopilotPx4) {
  mavlink::Heartbeat h;
  h.type = mavlink::kTypeQuadrotor;
  h.autopilot = autopilot;
  h.custom_mode = custom_mode;
  h.base_mode = mavlink::kModeFlagCustomModeEnabled | (armed ? mavlink::kModeFlagSafetyArmed : 0);
  return h;
}

mavlink::CommandAck ack(std::uint16_t command, std::uint8_t result) {
  mavlink::CommandAck a;
  a.command = command;
  a.result = result;
  return a;
}

// The vehicle's position is known, telemetry and commands `command_age_s` old.
BridgeView view(std::optional<double> command_age_s = 0.0, double telemetry_age_s = 0.0) {
  BridgeView v;
  v.vehicle_heard = true;
  v.position_known = telemetry_age_s < 1.0;
  v.telemetry_age_s = telemetry_age_s;
  v.command_age_s = command_age_s;
  return v;
}

bool logged(const HandshakeOutput& out, const std::string& text) {
  return std::any_of(out.log.begin(), out.log.end(), [&](const LogLine& line) {
    return line.text.find(text) != std::string::npos;
  });
}

bool is_set_mode(const mavlink::CommandLong& c, float main_mode, float sub_mode) {
  return c.command == mavlink::kCommandDoSetMode && c.param1 == 1.0f && c.param2 == main_mode &&
         c.param3 == sub_mode && c.target_system == 1 && c.target_component == 1;
}

// Runs ticks every 0.05 s from `from_s` to `to_s` (excluded) with `v`, collecting what is sent.
std::vector<mavlink::CommandLong> run(OffboardHandshake& handshake, double from_s, double to_s,
                                      const BridgeView& v, std::vector<LogLine>* log = nullptr) {
  std::vector<mavlink::CommandLong> sent;
  for (int step = 0; from_s + 0.05 * step < to_s - 1e-9; ++step) {
    HandshakeOutput out = handshake.tick(from_s + 0.05 * step, v);
    sent.insert(sent.end(), out.commands.begin(), out.commands.end());
    if (log) log->insert(log->end(), out.log.begin(), out.log.end());
  }
  return sent;
}

HandshakeSettings settings(bool request_offboard = false, bool arm = false) {
  HandshakeSettings s;
  s.request_offboard = request_offboard;
  s.arm = arm;
  return s;
}

TEST(OffboardHandshake, WaitsForTheVehicleThenStreamsAndNeverAsksUnlessTold) {
  OffboardHandshake handshake(settings());
  BridgeView nothing;
  nothing.waiting_for = "a mission";
  EXPECT_EQ(handshake.state_text(nothing), "waiting for the vehicle");
  handshake.tick(0.0, nothing);
  EXPECT_FALSE(handshake.streaming());
  handshake.on_heartbeat(heartbeat(kHold, false));
  BridgeView heard = nothing;
  heard.vehicle_heard = true;
  EXPECT_EQ(handshake.state_text(heard), "waiting for a mission");
  const HandshakeOutput first = handshake.tick(0.1, view());
  EXPECT_TRUE(handshake.streaming());
  EXPECT_TRUE(logged(first, "streaming setpoints"));
  EXPECT_TRUE(run(handshake, 0.15, 9.0, view()).empty());  // no request: the pilot switches
  EXPECT_EQ(handshake.state_text(view()), "streaming");
  // The pilot switches to OFFBOARD: the bridge follows.
  handshake.on_heartbeat(heartbeat(kOffboard));
  EXPECT_TRUE(handshake.offboard());
  EXPECT_EQ(handshake.state_text(view()), "following");
  EXPECT_EQ(handshake.state_text(view(0.62)), "holding: no command for 0.6 s");
}

TEST(OffboardHandshake, ConfiguredItAsksOnceAfterStreamingWithRetriesAtMostFive) {
  OffboardHandshake handshake(settings(true));
  handshake.on_heartbeat(heartbeat(kHold));
  // Streaming starts at 0; nothing is asked before 1 s of it.
  EXPECT_TRUE(run(handshake, 0.0, 0.99, view()).empty());
  const HandshakeOutput asked = handshake.tick(1.0, view());
  ASSERT_EQ(asked.commands.size(), 1u);
  EXPECT_TRUE(is_set_mode(asked.commands[0], 6.0f, 0.0f));
  EXPECT_EQ(handshake.state_text(view()), "requesting offboard");
  // Unanswered: once a second, four more times, then it gives up.
  std::vector<LogLine> log;
  const std::vector<mavlink::CommandLong> retries = run(handshake, 1.05, 12.0, view(), &log);
  ASSERT_EQ(retries.size(), 4u);
  for (const mavlink::CommandLong& c : retries) EXPECT_TRUE(is_set_mode(c, 6.0f, 0.0f));
  EXPECT_TRUE(std::any_of(log.begin(), log.end(), [](const LogLine& line) {
    return line.text.find("gave up asking for OFFBOARD after 5 attempts") != std::string::npos;
  }));
  EXPECT_FALSE(handshake.request_pending());
  EXPECT_EQ(handshake.state_text(view()), "streaming");
  // Once: it does not ask again by itself.
  EXPECT_TRUE(run(handshake, 12.0, 20.0, view()).empty());
}

TEST(OffboardHandshake, ConfiguredItWaitsForAloftdsCommands) {
  OffboardHandshake handshake(settings(true));
  handshake.on_heartbeat(heartbeat(kHold));
  EXPECT_TRUE(run(handshake, 0.0, 5.0, view(std::nullopt)).empty());
  EXPECT_TRUE(run(handshake, 5.0, 6.0, view(0.7)).empty());  // stale commands
  EXPECT_EQ(run(handshake, 6.0, 6.1, view(0.0)).size(), 1u);
}

TEST(OffboardHandshake, TemporarilyRejectedIsAskedAgainAndAcceptedEndsIt) {
  OffboardHandshake handshake(settings(true));
  handshake.on_heartbeat(heartbeat(kHold));
  run(handshake, 0.0, 1.01, view());
  EXPECT_TRUE(handshake.request_pending());
  const HandshakeOutput rejected =
      handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultTemporarilyRejected));
  EXPECT_TRUE(logged(rejected, "OFFBOARD: DO_SET_MODE TEMPORARILY_REJECTED"));
  EXPECT_TRUE(handshake.request_pending());
  EXPECT_TRUE(run(handshake, 1.05, 1.95, view()).empty());
  EXPECT_EQ(run(handshake, 1.95, 2.1, view()).size(), 1u);  // a second after the first
  const HandshakeOutput accepted =
      handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultAccepted));
  EXPECT_TRUE(logged(accepted, "OFFBOARD: DO_SET_MODE ACCEPTED"));
  EXPECT_FALSE(handshake.request_pending());
  EXPECT_TRUE(run(handshake, 2.1, 8.0, view()).empty());
  handshake.on_heartbeat(heartbeat(kOffboard));
  EXPECT_EQ(handshake.state_text(view()), "following");
}

TEST(OffboardHandshake, ADenialIsNotAskedAgain) {
  OffboardHandshake handshake(settings(true));
  handshake.on_heartbeat(heartbeat(kHold));
  run(handshake, 0.0, 1.01, view());
  const HandshakeOutput denied =
      handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultDenied));
  EXPECT_TRUE(logged(denied, "DENIED; not asking again"));
  EXPECT_TRUE(run(handshake, 1.05, 8.0, view()).empty());
}

TEST(OffboardHandshake, ArmsFirstOnlyWhenConfigured) {
  OffboardHandshake handshake(settings(true, true));
  handshake.on_heartbeat(heartbeat(kHold, false));
  const std::vector<mavlink::CommandLong> first = run(handshake, 0.0, 1.01, view());
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].command, mavlink::kCommandComponentArmDisarm);
  EXPECT_EQ(first[0].param1, 1.0f);
  EXPECT_EQ(handshake.state_text(view()), "arming");
  handshake.on_ack(ack(mavlink::kCommandComponentArmDisarm, mavlink::kResultAccepted));
  const std::vector<mavlink::CommandLong> then = run(handshake, 1.05, 1.1, view());
  ASSERT_EQ(then.size(), 1u);
  EXPECT_TRUE(is_set_mode(then[0], 6.0f, 0.0f));

  // Without vehicle.arm a disarmed vehicle is only asked for the mode.
  OffboardHandshake unarmed(settings(true, false));
  unarmed.on_heartbeat(heartbeat(kHold, false));
  const std::vector<mavlink::CommandLong> only = run(unarmed, 0.0, 1.01, view());
  ASSERT_EQ(only.size(), 1u);
  EXPECT_TRUE(is_set_mode(only[0], 6.0f, 0.0f));
}

TEST(OffboardHandshake, LeavingOffboardByItselfIsReportedAndNotAskedAgainUntilTold) {
  OffboardHandshake handshake(settings(true));
  handshake.on_heartbeat(heartbeat(kHold));
  run(handshake, 0.0, 1.01, view());
  handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultAccepted));
  const HandshakeOutput entered = handshake.on_heartbeat(heartbeat(kOffboard));
  EXPECT_TRUE(logged(entered, "vehicle mode HOLD -> OFFBOARD"));
  const HandshakeOutput left = handshake.on_heartbeat(heartbeat(kHold));
  EXPECT_TRUE(logged(left, "vehicle mode OFFBOARD -> HOLD"));
  EXPECT_TRUE(logged(left, "left OFFBOARD by itself (now HOLD)"));
  EXPECT_EQ(left.log.back().level, LogLine::Level::warn);
  EXPECT_TRUE(handshake.streaming());  // it keeps streaming, so the pilot can switch back
  EXPECT_TRUE(run(handshake, 1.05, 10.0, view()).empty());
  // SIGUSR1: asked again.
  const HandshakeOutput told = handshake.ask_for_offboard();
  EXPECT_TRUE(logged(told, "asked for OFFBOARD (SIGUSR1)"));
  const std::vector<mavlink::CommandLong> again = run(handshake, 10.0, 10.1, view());
  ASSERT_EQ(again.size(), 1u);
  EXPECT_TRUE(is_set_mode(again[0], 6.0f, 0.0f));
}

TEST(OffboardHandshake, NoCommandsForHandbackAfterHandsBackToHold) {
  OffboardHandshake handshake(settings());
  handshake.on_heartbeat(heartbeat(kOffboard));
  run(handshake, 0.0, 1.0, view());
  // The last command at 1.0 s; the hand-back at 11.0 s.
  std::vector<mavlink::CommandLong> sent;
  std::vector<LogLine> log;
  for (double t = 1.0; t < 11.0 - 1e-9; t += 0.05) {
    const HandshakeOutput out = handshake.tick(t, view(t - 1.0));
    sent.insert(sent.end(), out.commands.begin(), out.commands.end());
  }
  EXPECT_TRUE(sent.empty());
  EXPECT_TRUE(handshake.streaming());
  EXPECT_EQ(handshake.state_text(view(5.0)), "holding: no command for 5.0 s");
  const HandshakeOutput handed = handshake.tick(11.0, view(10.0));
  ASSERT_EQ(handed.commands.size(), 1u);
  EXPECT_TRUE(is_set_mode(handed.commands[0], 4.0f, 3.0f));
  EXPECT_TRUE(logged(handed, "handing the vehicle back (no command for 10.0 s)"));
  EXPECT_FALSE(handshake.streaming());
  EXPECT_EQ(handshake.state_text(view(10.0)), "handed back: no command for 10.0 s");
  handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultAccepted));
  const HandshakeOutput held = handshake.on_heartbeat(heartbeat(kHold));
  EXPECT_FALSE(logged(held, "by itself"));  // its own request
  // Commands back: the stream again, but no OFFBOARD unless told.
  EXPECT_TRUE(run(handshake, 11.05, 13.0, view(12.0)).empty());
  EXPECT_FALSE(handshake.streaming());
  const HandshakeOutput back = handshake.tick(13.0, view(0.0));
  EXPECT_TRUE(logged(back, "streaming setpoints again: commands are back"));
  EXPECT_TRUE(handshake.streaming());
  EXPECT_TRUE(run(handshake, 13.05, 20.0, view(0.0)).empty());
}

TEST(OffboardHandshake, CommandsThatNeverCameCountFromTheStreamsStart) {
  OffboardHandshake handshake(settings());
  handshake.on_heartbeat(heartbeat(kOffboard));
  EXPECT_TRUE(run(handshake, 0.0, 9.99, view(std::nullopt)).empty());
  EXPECT_EQ(handshake.state_text(view(std::nullopt)), "holding: no command yet");
  EXPECT_EQ(handshake.tick(10.0, view(std::nullopt)).commands.size(), 1u);
}

TEST(OffboardHandshake, StaleTelemetryHandsBackAndItsReturnStreamsAgain) {
  OffboardHandshake handshake(settings());
  handshake.on_heartbeat(heartbeat(kOffboard));
  run(handshake, 0.0, 1.0, view());
  EXPECT_TRUE(handshake.tick(1.0, view(0.0, 0.99)).commands.empty());
  const HandshakeOutput stale = handshake.tick(1.05, view(0.0, 1.0));
  ASSERT_EQ(stale.commands.size(), 1u);
  EXPECT_TRUE(is_set_mode(stale.commands[0], 4.0f, 3.0f));
  EXPECT_EQ(handshake.state_text(view(0.0, 1.0)), "handed back: telemetry stale");
  EXPECT_FALSE(handshake.streaming());
  const HandshakeOutput back = handshake.tick(2.0, view(0.0, 0.0));
  EXPECT_TRUE(logged(back, "streaming setpoints again: telemetry is back"));
}

TEST(OffboardHandshake, AFailsafeOutsideOffboardStopsTheStreamWithoutAHold) {
  OffboardHandshake handshake(settings());
  handshake.on_heartbeat(heartbeat(mavlink::px4_custom_mode(mavlink::kPx4MainPosctl)));
  run(handshake, 0.0, 1.0, view());
  const HandshakeOutput stale = handshake.tick(1.0, view(0.0, 2.0));
  EXPECT_TRUE(stale.commands.empty());
  EXPECT_TRUE(logged(stale, "the vehicle is in POSCTL, not OFFBOARD: nothing to hand back"));
  EXPECT_FALSE(handshake.streaming());
}

TEST(OffboardHandshake, TheLandIsAskedForUntilTakenAndThenItIsFinished) {
  OffboardHandshake handshake(settings());
  handshake.on_heartbeat(heartbeat(kOffboard));
  run(handshake, 0.0, 1.0, view());
  const HandshakeOutput land = handshake.land(1.0);
  ASSERT_EQ(land.commands.size(), 1u);
  EXPECT_EQ(land.commands[0].command, mavlink::kCommandNavLand);
  EXPECT_EQ(handshake.state_text(view()), "landing");
  // Beyond five attempts: the finish is not given up.
  const std::vector<mavlink::CommandLong> retries = run(handshake, 1.05, 9.0, view());
  EXPECT_EQ(retries.size(), 7u);
  handshake.on_ack(ack(mavlink::kCommandNavLand, mavlink::kResultFailed));
  EXPECT_TRUE(handshake.request_pending());
  const HandshakeOutput taken =
      handshake.on_ack(ack(mavlink::kCommandNavLand, mavlink::kResultAccepted));
  EXPECT_TRUE(logged(taken, "finished"));
  EXPECT_TRUE(handshake.finished());
  EXPECT_FALSE(handshake.streaming());
  EXPECT_EQ(handshake.state_text(view()), "finished");
  const HandshakeOutput landing = handshake.on_heartbeat(heartbeat(kLand));
  EXPECT_FALSE(logged(landing, "by itself"));
  EXPECT_TRUE(run(handshake, 9.0, 30.0, view(std::nullopt)).empty());  // no hand-back after
  // Nor on exit, even were the vehicle still in OFFBOARD: a HOLD would stop the landing.
  handshake.on_heartbeat(heartbeat(kOffboard));
  const HandshakeOutput exit = handshake.hand_back_for_exit(30.0);
  EXPECT_TRUE(exit.commands.empty());
  EXPECT_TRUE(logged(exit, "nothing to hand back"));
}

TEST(OffboardHandshake, ExitHandsBackOnlyFromOffboard) {
  OffboardHandshake flying(settings());
  flying.on_heartbeat(heartbeat(kOffboard));
  run(flying, 0.0, 1.0, view());
  const HandshakeOutput out = flying.hand_back_for_exit(1.0);
  ASSERT_EQ(out.commands.size(), 1u);
  EXPECT_TRUE(is_set_mode(out.commands[0], 4.0f, 3.0f));
  EXPECT_FALSE(flying.streaming());
  EXPECT_TRUE(flying.request_pending());
  EXPECT_EQ(flying.state_text(view()), "stopping: handing back");
  flying.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultAccepted));
  EXPECT_FALSE(flying.request_pending());

  OffboardHandshake holding(settings());
  holding.on_heartbeat(heartbeat(kHold));
  run(holding, 0.0, 1.0, view());
  const HandshakeOutput nothing = holding.hand_back_for_exit(1.0);
  EXPECT_TRUE(nothing.commands.empty());
  EXPECT_TRUE(logged(nothing, "nothing to hand back"));
  EXPECT_FALSE(holding.request_pending());
}

TEST(OffboardHandshake, ArdupilotIsAskedForGuidedAndHandedBackToLoiter) {
  HandshakeSettings s = settings(true);
  s.autopilot = Autopilot::ardupilot;
  OffboardHandshake handshake(s);
  handshake.on_heartbeat(heartbeat(mavlink::kCopterLoiter, true, mavlink::kAutopilotArdupilot));
  EXPECT_EQ(handshake.vehicle_mode(), "LOITER");
  const std::vector<mavlink::CommandLong> asked = run(handshake, 0.0, 1.01, view());
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_TRUE(is_set_mode(asked[0], 4.0f, 0.0f));
  handshake.on_ack(ack(mavlink::kCommandDoSetMode, mavlink::kResultAccepted));
  handshake.on_heartbeat(heartbeat(mavlink::kCopterGuided, true, mavlink::kAutopilotArdupilot));
  EXPECT_TRUE(handshake.offboard());
  EXPECT_EQ(handshake.vehicle_mode(), "GUIDED");
  const HandshakeOutput handed = handshake.tick(1.5, view(0.0, 5.0));
  ASSERT_EQ(handed.commands.size(), 1u);
  EXPECT_TRUE(is_set_mode(handed.commands[0], 5.0f, 0.0f));
}

TEST(OffboardHandshake, AnAutopilotOtherThanConfiguredIsWarnedOf) {
  OffboardHandshake handshake(settings());
  const HandshakeOutput out =
      handshake.on_heartbeat(heartbeat(mavlink::kCopterGuided, true, mavlink::kAutopilotArdupilot));
  EXPECT_TRUE(logged(out, "the vehicle says it is ArduPilot, but vehicle.autopilot is px4"));
}

}  // namespace
}  // namespace aloft::mavlink_bridge
