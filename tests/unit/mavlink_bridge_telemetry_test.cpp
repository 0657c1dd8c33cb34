// Tests of tools/mavlink/telemetry.hpp: LOCAL_POSITION_NED to ALOFT_VEHICLE_STATE in aloft's
// frame (clock, position, velocity, camera heading, mode, episode over), refused telemetry, and
// ALOFT_MAVLINK_STATUS's content.
#include "telemetry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace aloft::mavlink_bridge {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-5;  // the wire's floats

mavlink::LocalPositionNed position(std::uint32_t time_boot_ms, float north, float east,
                                   float v_north = 0.0f, float v_east = 0.0f) {
  mavlink::LocalPositionNed p;
  p.time_boot_ms = time_boot_ms;
  p.x = north;
  p.y = east;
  p.z = -20.0f;
  p.vx = v_north;
  p.vy = v_east;
  return p;
}

const LocalFrame kEast({10.0, 10.0}, {0.0, 0.0}, 0.0, kPi / 2.0);

TEST(VehicleState, MappedToAloftsFrameOnTheAutopilotsClock) {
  const bridge::VehicleState state = vehicle_state_of(
      position(12345, 110.0f, 30.0f, 5.0f, -2.0f), kPi / 6.0, kEast, FollowerMode::flying, 300.0);
  EXPECT_DOUBLE_EQ(state.time_s, 12.345);
  EXPECT_NEAR(state.position.x(), 40.0, kTolerance);
  EXPECT_NEAR(state.position.y(), 120.0, kTolerance);
  EXPECT_NEAR(state.velocity.x(), -2.0, kTolerance);  // east
  EXPECT_NEAR(state.velocity.y(), 5.0, kTolerance);   // north
  EXPECT_NEAR(state.camera_heading_rad, kPi / 3.0, kTolerance);
  EXPECT_EQ(state.mode, bridge::VehicleMode::flying);
  EXPECT_FALSE(state.episode_over);
}

TEST(VehicleState, WithoutAttitudeTheCameraPointsNorth) {
  const bridge::VehicleState state =
      vehicle_state_of(position(0, 0.0f, 0.0f), std::nullopt, kEast, FollowerMode::idle, 300.0);
  EXPECT_NEAR(state.camera_heading_rad, kPi / 2.0, kTolerance);
  EXPECT_EQ(state.mode, bridge::VehicleMode::idle);
}

TEST(VehicleState, EpisodeOverWhenFinishedOrAtTheDuration) {
  EXPECT_FALSE(vehicle_state_of(position(299999, 0, 0), 0.0, kEast, FollowerMode::hovering, 300.0)
                   .episode_over);
  EXPECT_TRUE(vehicle_state_of(position(300000, 0, 0), 0.0, kEast, FollowerMode::hovering, 300.0)
                  .episode_over);
  const bridge::VehicleState finished =
      vehicle_state_of(position(1000, 0, 0), 0.0, kEast, FollowerMode::finished, 300.0);
  EXPECT_TRUE(finished.episode_over);
  EXPECT_EQ(finished.mode, bridge::VehicleMode::finished);
}

TEST(VehicleState, ModesAsReported) {
  EXPECT_EQ(vehicle_mode_of(FollowerMode::idle), bridge::VehicleMode::idle);
  EXPECT_EQ(vehicle_mode_of(FollowerMode::flying), bridge::VehicleMode::flying);
  EXPECT_EQ(vehicle_mode_of(FollowerMode::hovering), bridge::VehicleMode::hovering);
  EXPECT_EQ(vehicle_mode_of(FollowerMode::classifying), bridge::VehicleMode::classifying);
  EXPECT_EQ(vehicle_mode_of(FollowerMode::landing), bridge::VehicleMode::hovering);
  EXPECT_EQ(vehicle_mode_of(FollowerMode::finished), bridge::VehicleMode::finished);
}

TEST(VehicleTelemetry, KeepsTheLatestAndRefusesNumbersThatAreNotFinite) {
  VehicleTelemetry telemetry;
  EXPECT_FALSE(telemetry.position_age_s(5.0).has_value());
  EXPECT_TRUE(telemetry.on_local_position(1.0, position(10, 1.0f, 2.0f)));
  EXPECT_NEAR(*telemetry.position_age_s(1.75), 0.75, 1e-12);
  mavlink::LocalPositionNed bad = position(20, 3.0f, 4.0f);
  bad.vy = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(telemetry.on_local_position(2.0, bad));
  EXPECT_EQ(telemetry.refused(), 1);
  EXPECT_EQ(telemetry.position()->x, 1.0f);  // the last good one stays
  EXPECT_NEAR(*telemetry.position_age_s(2.0), 1.0, 1e-12);
  mavlink::Attitude attitude;
  attitude.yaw = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(telemetry.on_attitude(2.0, attitude));
  EXPECT_FALSE(telemetry.yaw_rad().has_value());
  attitude.yaw = 0.5f;
  EXPECT_TRUE(telemetry.on_attitude(2.0, attitude));
  EXPECT_NEAR(*telemetry.yaw_rad(), 0.5, 1e-7);
  mavlink::HomePosition home;
  home.z = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(telemetry.on_home(2.0, home));
  EXPECT_FALSE(telemetry.home().has_value());
  home.x = 1.5f;
  home.y = -2.5f;
  home.z = -0.5f;
  EXPECT_TRUE(telemetry.on_home(2.0, home));
  EXPECT_EQ(telemetry.home()->north_m, 1.5);
  EXPECT_EQ(telemetry.home()->east_m, -2.5);
  EXPECT_EQ(telemetry.home()->down_m, -0.5);
  EXPECT_EQ(telemetry.refused(), 3);
  EXPECT_NE(telemetry.last_refusal().find("HOME_POSITION"), std::string::npos);
}

TEST(MavlinkStatus, EveryFigureLandsInItsField) {
  StatusFigures f;
  f.link = "udp:0.0.0.0:14540, peer 127.0.0.1:14580";
  f.vehicle_heard = true;
  f.autopilot = Autopilot::ardupilot;
  f.armed = true;
  f.offboard = true;
  f.vehicle_mode = "GUIDED";
  f.bridge_state = "following";
  f.setpoint_rate_hz = 19.5;
  f.telemetry_age_s = 0.05;
  f.frames_received = 11;
  f.frames_sent = 12;
  f.parser.garbage_bytes = 13;
  f.parser.bad_checksum = 14;
  f.parser.unknown_id = 15;
  f.parser.unhandled_message = 16;
  f.parser.truncated_bytes = 25;
  f.parser.mavlink1 = 17;
  f.parser.unsupported_flags = 18;
  f.parser.unsigned_refused = 19;
  f.parser.bad_signature = 20;
  f.parser.replayed = 21;
  f.commands_refused = 22;
  f.setpoints_sent = 23;
  f.telemetry_refused = 24;
  const mavlink_status_t m = status_message(f, 123456789);
  EXPECT_EQ(m.utime, 123456789);
  EXPECT_EQ(m.link, f.link);
  EXPECT_TRUE(m.vehicle_heard);
  EXPECT_EQ(m.autopilot, "ardupilot");
  EXPECT_TRUE(m.armed);
  EXPECT_TRUE(m.offboard);
  EXPECT_EQ(m.vehicle_mode, "GUIDED");
  EXPECT_EQ(m.bridge_state, "following");
  EXPECT_EQ(m.setpoint_rate_hz, 19.5);
  EXPECT_EQ(m.telemetry_age_s, 0.05);
  EXPECT_EQ(m.command_age_s, -1.0);  // none yet
  EXPECT_EQ(m.frames_received, 11);
  EXPECT_EQ(m.frames_sent, 12);
  EXPECT_EQ(m.garbage_bytes, 13);
  EXPECT_EQ(m.bad_checksum, 14);
  EXPECT_EQ(m.unknown_id, 15);
  EXPECT_EQ(m.unhandled_message, 16);
  EXPECT_EQ(m.truncated_bytes, 25);
  EXPECT_EQ(m.mavlink1, 17);
  EXPECT_EQ(m.unsupported_flags, 18);
  EXPECT_EQ(m.unsigned_refused, 19);
  EXPECT_EQ(m.bad_signature, 20);
  EXPECT_EQ(m.replayed, 21);
  EXPECT_EQ(m.commands_refused, 22);
  EXPECT_EQ(m.setpoints_sent, 23);
  EXPECT_EQ(m.telemetry_refused, 24);
}

}  // namespace
}  // namespace aloft::mavlink_bridge
