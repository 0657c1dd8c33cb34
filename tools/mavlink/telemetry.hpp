// What aloft-mavlink makes of the autopilot's telemetry: VehicleTelemetry keeps the latest
// LOCAL_POSITION_NED, ATTITUDE and HOME_POSITION with when they came (refusing, and counting,
// any with a number that is not finite), vehicle_state_of turns a LOCAL_POSITION_NED into
// ALOFT_VEHICLE_STATE in aloft's frame (sim_time_s is the autopilot's time_boot_ms / 1000: its
// monotonic clock, the one aloftd needs), and status_message fills ALOFT_MAVLINK_STATUS.
// Pure: time is passed in (bridge seconds). One owner, one thread.
#pragma once

#include "aloft/mavlink_status_t.hpp"
#include "autopilot_modes.hpp"
#include "bridge/sim_messages.hpp"
#include "frame.hpp"
#include "local_frame.hpp"
#include "messages.hpp"
#include "setpoint_follower.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace aloft::mavlink_bridge {

class VehicleTelemetry {
 public:
  // Each is false, with refused() one more, when the message holds a number that is not finite.
  bool on_local_position(double now_s, const mavlink::LocalPositionNed& position);
  bool on_attitude(double now_s, const mavlink::Attitude& attitude);
  bool on_home(double now_s, const mavlink::HomePosition& home);

  const std::optional<mavlink::LocalPositionNed>& position() const { return position_; }
  // Bridge seconds since the last LOCAL_POSITION_NED; nothing before the first.
  std::optional<double> position_age_s(double now_s) const;
  // The last ATTITUDE's yaw (radians, clockwise from north), if one came.
  std::optional<double> yaw_rad() const { return yaw_rad_; }
  const std::optional<HomeNed>& home() const { return home_; }

  std::int64_t refused() const { return refused_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  bool refuse(std::string why);

  std::optional<mavlink::LocalPositionNed> position_;
  double position_s_ = 0.0;
  std::optional<double> yaw_rad_;
  std::optional<HomeNed> home_;
  std::int64_t refused_ = 0;
  std::string last_refusal_;
};

bridge::VehicleMode vehicle_mode_of(FollowerMode mode);

// ALOFT_VEHICLE_STATE of one LOCAL_POSITION_NED: position and velocity mapped to aloft's frame,
// the camera heading from `yaw_rad` (the last ATTITUDE's; without one, yaw 0: north), the mode
// the follower reports, and episode_over once finished or at the mission's duration.
bridge::VehicleState vehicle_state_of(const mavlink::LocalPositionNed& position,
                                      std::optional<double> yaw_rad, const LocalFrame& frame,
                                      FollowerMode mode, double mission_duration_s);

// Everything ALOFT_MAVLINK_STATUS reports, as the bridge holds it.
struct StatusFigures {
  std::string link;
  bool vehicle_heard = false;
  Autopilot autopilot = Autopilot::px4;
  bool armed = false;
  bool offboard = false;
  std::string vehicle_mode;
  std::string bridge_state;
  double setpoint_rate_hz = 0.0;
  std::optional<double> telemetry_age_s;
  std::optional<double> command_age_s;
  std::int64_t frames_received = 0;
  std::int64_t frames_sent = 0;
  mavlink::ParserCounts parser;
  std::int64_t commands_refused = 0;
  std::int64_t setpoints_sent = 0;
  std::int64_t telemetry_refused = 0;
};

// Ages not known yet are -1.
mavlink_status_t status_message(const StatusFigures& figures, std::int64_t utime);

}  // namespace aloft::mavlink_bridge
