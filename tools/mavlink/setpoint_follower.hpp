// SetpointFollower: what aloft-mavlink asks the autopilot to fly, from aloftd's active command and
// where the vehicle is (aloft's frame). FLY, CLASSIFY and FINISH fly their waypoints in order (a
// new sequence id starts at its first waypoint; a waypoint is reached within the acceptance
// radius, and the next becomes the setpoint), then hold at the last; HOVER, and a command without
// waypoints, holds where the vehicle was when it came. The yaw is the command's camera heading.
// Before any command it holds where the vehicle first was; when commands stop for
// command_timeout_s it holds where the vehicle is, until one comes again (the same id resumes
// where it was, a new one starts afresh). FINISH: once the vehicle is inside a finish area
// (boundary included) the land is due; the caller sends it and says when it was taken.
// Pure: time is passed in (bridge seconds). One owner, one thread.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/sim/command.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace aloft::mavlink_bridge {

struct Setpoint {
  Vec2 position{0.0, 0.0};   // aloft's frame, m
  double heading_rad = 0.0;  // the camera's, counter-clockwise from +x
};

// What the vehicle is doing, as ALOFT_VEHICLE_STATE's mode reports it (landing is reported as
// hovering: the land is not the finish until the autopilot took it).
enum class FollowerMode { idle, flying, hovering, classifying, landing, finished };

struct FollowerSettings {
  double acceptance_radius_m = 1.0;
  double command_timeout_s = 0.5;
};

// What changed in a call, for the log and for the command intake (lost(): aloftd may restart).
enum class FollowerEvent { none, commands_lost, commands_back };

class SetpointFollower {
 public:
  SetpointFollower(FollowerSettings settings, std::vector<Box> finish_areas);

  // The vehicle is at `vehicle` with its camera at `vehicle_heading_rad`, at `now_s`: passes the
  // waypoints reached, and holds when commands have stopped.
  FollowerEvent observe(double now_s, const Vec2& vehicle, double vehicle_heading_rad);
  // Commands stopped if none came for command_timeout_s (also called without a new position).
  FollowerEvent check_commands(double now_s);
  // A command the intake took at `now_s`.
  FollowerEvent take(double now_s, const Command& command);
  // The finish's land was sent: hold where the vehicle is, ignore commands.
  void start_landing();
  // The autopilot took the land: the mission is finished.
  void finish();

  // Nothing until the vehicle's position is known.
  std::optional<Setpoint> setpoint() const;
  FollowerMode mode() const;
  // A FINISH command is active, commands are coming, and the vehicle is in a finish area.
  bool land_due() const;
  bool commands_lost() const { return lost_; }
  // Seconds since the last command was taken; nothing before the first.
  std::optional<double> command_age_s(double now_s) const;
  std::size_t waypoint_index() const { return index_; }
  const std::optional<Command>& command() const { return command_; }

 private:
  bool flies_waypoints() const;
  void pass_reached_waypoints();
  // Where the vehicle is with the heading of the current setpoint (or the vehicle's own).
  std::optional<Setpoint> hold_here() const;

  FollowerSettings settings_;
  std::vector<Box> finish_areas_;
  std::optional<Vec2> vehicle_;
  double vehicle_heading_rad_ = 0.0;
  std::optional<Command> command_;
  std::size_t index_ = 0;
  std::optional<double> last_command_s_;
  // The command's own hold (HOVER, or no waypoints): where the vehicle was when it came; set at
  // the first position if none was known then.
  std::optional<Setpoint> command_hold_;
  bool command_hold_pending_ = false;
  // The bridge's own hold: before any command, on command loss, while landing.
  std::optional<Setpoint> own_hold_;
  bool lost_ = false;
  bool landing_ = false;
  bool finished_ = false;
};

}  // namespace aloft::mavlink_bridge
