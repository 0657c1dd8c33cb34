#include "setpoint_follower.hpp"

#include <algorithm>
#include <utility>

namespace aloft::mavlink_bridge {

SetpointFollower::SetpointFollower(FollowerSettings settings, std::vector<Box> finish_areas)
    : settings_(settings), finish_areas_(std::move(finish_areas)) {}

bool SetpointFollower::flies_waypoints() const {
  return command_ && command_->action != Action::hover && !command_->waypoints.empty();
}

void SetpointFollower::pass_reached_waypoints() {
  if (!flies_waypoints() || !vehicle_) return;
  const std::vector<Vec2>& waypoints = command_->waypoints;
  while (index_ < waypoints.size() &&
         (waypoints[index_] - *vehicle_).norm() <= settings_.acceptance_radius_m) {
    ++index_;
  }
}

std::optional<Setpoint> SetpointFollower::hold_here() const {
  if (!vehicle_) return std::nullopt;
  const std::optional<Setpoint> current = setpoint();
  return Setpoint{*vehicle_, current ? current->heading_rad : vehicle_heading_rad_};
}

FollowerEvent SetpointFollower::observe(double now_s, const Vec2& vehicle,
                                        double vehicle_heading_rad) {
  vehicle_ = vehicle;
  vehicle_heading_rad_ = vehicle_heading_rad;
  if (!command_ && !own_hold_) own_hold_ = Setpoint{vehicle, vehicle_heading_rad};
  if (command_hold_pending_) {
    command_hold_ = Setpoint{vehicle, command_->camera_heading_rad};
    command_hold_pending_ = false;
  }
  if (!lost_ && !landing_ && !finished_) pass_reached_waypoints();
  return check_commands(now_s);
}

FollowerEvent SetpointFollower::check_commands(double now_s) {
  if (lost_ || landing_ || finished_ || !last_command_s_) return FollowerEvent::none;
  if (now_s - *last_command_s_ < settings_.command_timeout_s) return FollowerEvent::none;
  own_hold_ = hold_here();
  lost_ = true;
  return FollowerEvent::commands_lost;
}

FollowerEvent SetpointFollower::take(double now_s, const Command& command) {
  last_command_s_ = now_s;
  if (landing_ || finished_) return FollowerEvent::none;
  const bool was_lost = std::exchange(lost_, false);
  if (!command_ || command_->sequence != command.sequence) {
    command_ = command;
    index_ = 0;
    command_hold_.reset();
    command_hold_pending_ = false;
    if (command.action == Action::hover || command.waypoints.empty()) {
      if (vehicle_)
        command_hold_ = Setpoint{*vehicle_, command.camera_heading_rad};
      else
        command_hold_pending_ = true;
    }
    pass_reached_waypoints();
  }
  return was_lost ? FollowerEvent::commands_back : FollowerEvent::none;
}

void SetpointFollower::start_landing() {
  if (landing_ || finished_) return;
  own_hold_ = hold_here();
  landing_ = true;
}

void SetpointFollower::finish() {
  if (!landing_) start_landing();
  finished_ = true;
}

std::optional<Setpoint> SetpointFollower::setpoint() const {
  if (!command_ || lost_ || landing_ || finished_) return own_hold_;
  if (flies_waypoints()) {
    const std::vector<Vec2>& waypoints = command_->waypoints;
    const Vec2& target = index_ < waypoints.size() ? waypoints[index_] : waypoints.back();
    return Setpoint{target, command_->camera_heading_rad};
  }
  return command_hold_;
}

FollowerMode SetpointFollower::mode() const {
  if (finished_) return FollowerMode::finished;
  if (landing_) return FollowerMode::landing;
  if (!command_) return FollowerMode::idle;
  if (lost_) return FollowerMode::hovering;
  switch (command_->action) {
    case Action::classify: return FollowerMode::classifying;
    case Action::hover: return FollowerMode::hovering;
    case Action::fly:
    case Action::finish: break;
  }
  return index_ < command_->waypoints.size() ? FollowerMode::flying : FollowerMode::hovering;
}

bool SetpointFollower::land_due() const {
  if (!command_ || command_->action != Action::finish || lost_ || landing_ || finished_ ||
      !vehicle_) {
    return false;
  }
  return std::any_of(finish_areas_.begin(), finish_areas_.end(),
                     [&](const Box& area) { return area.contains(*vehicle_); });
}

std::optional<double> SetpointFollower::command_age_s(double now_s) const {
  if (!last_command_s_) return std::nullopt;
  return now_s - *last_command_s_;
}

}  // namespace aloft::mavlink_bridge
