#include "bridge/command_message.hpp"

#include "bridge/world_checks.hpp"

#include <cmath>
#include <string>

namespace aloft::bridge {
namespace {

static_assert(command_t::ACTION_FLY == static_cast<int>(Action::fly));
static_assert(command_t::ACTION_HOVER == static_cast<int>(Action::hover));
static_assert(command_t::ACTION_CLASSIFY == static_cast<int>(Action::classify));
static_assert(command_t::ACTION_FINISH == static_cast<int>(Action::finish));

}  // namespace

command_t to_message(const Command& command, const Mission& mission, std::int64_t utime) {
  command_t out;
  out.utime = utime;
  out.sequence = static_cast<std::int64_t>(command.sequence);
  out.action = static_cast<std::int8_t>(command.action);
  for (const Vec2& w : command.waypoints) out.waypoints.push_back({w.x(), w.y()});
  out.num_waypoints = static_cast<std::int32_t>(out.waypoints.size());
  out.camera_heading_rad = command.camera_heading_rad;
  if (command.action == Action::classify && command.target >= 0 &&
      command.target < static_cast<int>(mission.agents.size())) {
    out.target_id = mission.agents[command.target].id;
  }
  return out;
}

Decoded<Command> from_message(const command_t& message, const Mission& mission) {
  using Result = Decoded<Command>;
  if (message.action < command_t::ACTION_FLY || message.action > command_t::ACTION_FINISH)
    return Result::fail("action: unknown action " + std::to_string(message.action));
  if (message.num_waypoints < 0 || message.num_waypoints > kMaxWaypoints ||
      static_cast<std::size_t>(message.num_waypoints) != message.waypoints.size()) {
    return Result::fail("waypoints: count " + std::to_string(message.num_waypoints) +
                        " outside 0.." + std::to_string(kMaxWaypoints) +
                        " or not the list's length");
  }
  if (!std::isfinite(message.camera_heading_rad))
    return Result::fail("camera_heading_rad: not finite");
  Command command;
  command.sequence = static_cast<std::uint64_t>(message.sequence);
  command.action = static_cast<Action>(message.action);
  command.camera_heading_rad = message.camera_heading_rad;
  command.waypoints.reserve(message.waypoints.size());
  for (std::size_t k = 0; k < message.waypoints.size(); ++k) {
    const waypoint_t& w = message.waypoints[k];
    const std::string field = "waypoints[" + std::to_string(k) + "]";
    const Vec2 p(w.x_m, w.y_m);
    if (!finite(p)) return Result::fail(field + ": not finite");
    if (!inside_world(p, mission)) return Result::fail(field + ": outside the world");
    command.waypoints.push_back(p);
  }
  if (command.action == Action::classify) {
    for (std::size_t i = 0; i < mission.agents.size(); ++i) {
      if (mission.agents[i].id == message.target_id && mission.agents[i].kind == AgentKind::target)
        command.target = static_cast<int>(i);
    }
    if (command.target < 0)
      return Result::fail("target_id: '" + message.target_id + "' is no observation target");
  }
  return Result::ok(std::move(command));
}

}  // namespace aloft::bridge
