#include "telemetry.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

namespace aloft::mavlink_bridge {
namespace {

bool all_finite(std::initializer_list<double> values) {
  for (const double value : values)
    if (!std::isfinite(value)) return false;
  return true;
}

}  // namespace

bool VehicleTelemetry::refuse(std::string why) {
  ++refused_;
  last_refusal_ = std::move(why);
  return false;
}

bool VehicleTelemetry::on_local_position(double now_s, const mavlink::LocalPositionNed& position) {
  if (!all_finite({position.x, position.y, position.z, position.vx, position.vy, position.vz}))
    return refuse("LOCAL_POSITION_NED with a number that is not finite");
  position_ = position;
  position_s_ = now_s;
  return true;
}

bool VehicleTelemetry::on_attitude(double, const mavlink::Attitude& attitude) {
  if (!std::isfinite(attitude.yaw)) return refuse("ATTITUDE with a yaw that is not finite");
  yaw_rad_ = attitude.yaw;
  return true;
}

bool VehicleTelemetry::on_home(double, const mavlink::HomePosition& home) {
  if (!all_finite({home.x, home.y, home.z}))
    return refuse("HOME_POSITION with a local position that is not finite");
  home_ = HomeNed{home.x, home.y, home.z};
  return true;
}

std::optional<double> VehicleTelemetry::position_age_s(double now_s) const {
  if (!position_) return std::nullopt;
  return now_s - position_s_;
}

bridge::VehicleMode vehicle_mode_of(FollowerMode mode) {
  switch (mode) {
    case FollowerMode::idle: return bridge::VehicleMode::idle;
    case FollowerMode::flying: return bridge::VehicleMode::flying;
    case FollowerMode::hovering:
    case FollowerMode::landing: return bridge::VehicleMode::hovering;
    case FollowerMode::classifying: return bridge::VehicleMode::classifying;
    case FollowerMode::finished: return bridge::VehicleMode::finished;
  }
  return bridge::VehicleMode::idle;
}

bridge::VehicleState vehicle_state_of(const mavlink::LocalPositionNed& position,
                                      std::optional<double> yaw_rad, const LocalFrame& frame,
                                      FollowerMode mode, double mission_duration_s) {
  bridge::VehicleState state;
  state.time_s = static_cast<double>(position.time_boot_ms) / 1000.0;
  state.position = frame.to_aloft(NorthEast{position.x, position.y});
  state.velocity = frame.velocity_to_aloft(NorthEast{position.vx, position.vy});
  state.camera_heading_rad = frame.heading_of_yaw(yaw_rad.value_or(0.0));
  state.mode = vehicle_mode_of(mode);
  state.episode_over = mode == FollowerMode::finished || state.time_s >= mission_duration_s;
  return state;
}

mavlink_status_t status_message(const StatusFigures& figures, std::int64_t utime) {
  mavlink_status_t message;
  message.utime = utime;
  message.link = figures.link;
  message.vehicle_heard = figures.vehicle_heard;
  message.autopilot = autopilot_name(figures.autopilot);
  message.armed = figures.armed;
  message.offboard = figures.offboard;
  message.vehicle_mode = figures.vehicle_mode;
  message.bridge_state = figures.bridge_state;
  message.setpoint_rate_hz = figures.setpoint_rate_hz;
  message.telemetry_age_s = figures.telemetry_age_s.value_or(-1.0);
  message.command_age_s = figures.command_age_s.value_or(-1.0);
  message.frames_received = figures.frames_received;
  message.frames_sent = figures.frames_sent;
  const mavlink::ParserCounts& parser = figures.parser;
  message.garbage_bytes = parser.garbage_bytes;
  message.truncated_bytes = parser.truncated_bytes;
  message.bad_checksum = parser.bad_checksum;
  message.unknown_id = parser.unknown_id;
  message.unhandled_message = parser.unhandled_message;
  message.mavlink1 = parser.mavlink1;
  message.unsupported_flags = parser.unsupported_flags;
  message.unsigned_refused = parser.unsigned_refused;
  message.bad_signature = parser.bad_signature;
  message.replayed = parser.replayed;
  message.commands_refused = figures.commands_refused;
  message.setpoints_sent = figures.setpoints_sent;
  message.telemetry_refused = figures.telemetry_refused;
  return message;
}

}  // namespace aloft::mavlink_bridge
