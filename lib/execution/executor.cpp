#include "aloft/execution/executor.hpp"

#include "aloft/geometry/segment.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

// Ticks at 20 Hz sum 0.05 s steps, which land on T_r only up to rounding.
constexpr double kTimeTolerance_s = 1e-9;
// The simulator puts the vehicle exactly on a waypoint it reaches.
constexpr double kOnWaypoint_m = 1e-9;

const char* kind_name(ActionKind kind) {
  switch (kind) {
    case ActionKind::fly: return "fly";
    case ActionKind::classify: return "classify";
    case ActionKind::finish: return "finish";
  }
  return "unknown";
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Executor: " + what);
}

// The remaining route is what was last sent, less waypoints already passed.
bool is_suffix(const std::vector<Vec2>& tail, const std::vector<Vec2>& whole) {
  if (tail.size() > whole.size()) return false;
  const std::size_t skip = whole.size() - tail.size();
  for (std::size_t i = 0; i < tail.size(); ++i)
    if (tail[i] != whole[skip + i]) return false;
  return true;
}

}  // namespace

ExecutorOptions ExecutorOptions::from(const PlannerParameters& parameters) {
  ExecutorOptions options;
  options.replan_period_s = parameters.replan_period_s;
  options.classify_duration_s = parameters.classify_duration_s;
  return options;
}

Executor::Executor(const Mission& mission, const ExecutorOptions& options)
    : mission_(mission),
      sight_(sight_blocking_polygons(mission)),
      options_(options),
      next_sequence_(options.first_sequence) {
  require(options.replan_period_s > 0.0 && std::isfinite(options.replan_period_s),
          "replan_period_s = " + std::to_string(options.replan_period_s) +
              "; it must be positive and finite");
  require(options.classify_duration_s >= 0.0 && std::isfinite(options.classify_duration_s),
          "classify_duration_s = " + std::to_string(options.classify_duration_s) +
              "; it must be non-negative and finite");
  require(options.arrival_tolerance_m >= 0.0 && std::isfinite(options.arrival_tolerance_m),
          "arrival_tolerance_m = " + std::to_string(options.arrival_tolerance_m) +
              "; it must be non-negative and finite");
  require(options.camera_candidates >= 1,
          "camera_candidates = " + std::to_string(options.camera_candidates) + "; it must be ≥ 1");
  require(std::isfinite(options.initial_camera_heading_rad),
          "initial_camera_heading_rad is not finite");
  command_.camera_heading_rad = options.initial_camera_heading_rad;
}

std::vector<PlanAction> Executor::actions_of(const Plan& plan) const {
  if (!plan.has_action) return {};
  if (plan.sequence.empty()) return {plan.action};
  return plan.sequence;
}

void Executor::check_plan(const Plan& plan) const {
  if (plan.has_action && !plan.sequence.empty()) {
    const PlanAction& a = plan.action;
    const PlanAction& b = plan.sequence.front();
    require(a.kind == b.kind && a.edge == b.edge && a.target == b.target,
            "set_plan: plan.action is not plan.sequence[0]");
  }
  const std::vector<PlanAction> actions = actions_of(plan);
  const auto edge_count = static_cast<int>(plan.problem.edges.size());
  const auto agent_count = static_cast<int>(mission_.agents.size());
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const PlanAction& a = actions[i];
    const std::string where =
        "set_plan: action " + std::to_string(i) + " (" + kind_name(a.kind) + ")";
    switch (a.kind) {
      case ActionKind::fly: {
        require(a.edge >= 0 && a.edge < edge_count,
                where + " names edge " + std::to_string(a.edge) + ", but the problem has " +
                    std::to_string(edge_count) + " edges");
        const auto& waypoints = plan.problem.edges[static_cast<std::size_t>(a.edge)].path.waypoints;
        require(!waypoints.empty(), where + ": edge " + std::to_string(a.edge) + " has no path");
        for (const Vec2& p : waypoints)
          require(finite(p),
                  where + ": edge " + std::to_string(a.edge) + " has a non-finite waypoint");
        break;
      }
      case ActionKind::classify:
        require(a.target >= 0 && a.target < agent_count &&
                    mission_.agents[static_cast<std::size_t>(a.target)].kind == AgentKind::target,
                where + " names agent " + std::to_string(a.target) +
                    ", which is not an observation target of the mission (" +
                    std::to_string(agent_count) + " agents)");
        break;
      case ActionKind::finish: break;
      default: require(false, where + ": unknown action kind");
    }
  }
}

void Executor::set_plan(std::shared_ptr<const Plan> plan, double time_s) {
  require(std::isfinite(time_s), "set_plan: time_s is not finite");
  if (plan) check_plan(*plan);
  actions_ = plan ? actions_of(*plan) : std::vector<PlanAction>{};
  plan_ = std::move(plan);
  plan_time_s_ = time_s;
  completed_since_plan_ = false;
  acting_ = false;
  route_.clear();
  next_waypoint_ = 0;
  if (!actions_.empty()) start_action(0, time_s);
}

void Executor::defer_replan(double time_s) {
  require(std::isfinite(time_s), "defer_replan: time_s is not finite");
  plan_time_s_ = time_s;
}

void Executor::start_action(std::size_t index, double time_s) {
  current_ = index;
  acting_ = true;
  action_start_s_ = time_s;
  route_.clear();
  next_waypoint_ = 0;
  const PlanAction& a = actions_[index];
  if (a.kind == ActionKind::fly) {
    route_ = plan_->problem.edges[static_cast<std::size_t>(a.edge)].path.waypoints;
    next_waypoint_ = 1;  // the first is the node the plan left from
  }
}

void Executor::advance_route(const Vec2& vehicle) {
  while (next_waypoint_ + 1 < route_.size()) {
    const Vec2& a = route_[next_waypoint_];
    const Vec2& b = route_[next_waypoint_ + 1];
    const bool on_it = (vehicle - a).norm() <= kOnWaypoint_m;
    const bool beyond = (vehicle - a).dot(b - a) > 0.0 &&
                        distance_point_to_segment(vehicle, a, b) <= options_.arrival_tolerance_m;
    if (!on_it && !beyond) return;
    ++next_waypoint_;
  }
}

bool Executor::current_action_complete(double time_s, const Vec2& vehicle,
                                       const MissionProgress& progress) const {
  const PlanAction& a = actions_[current_];
  switch (a.kind) {
    case ActionKind::fly: return (vehicle - route_.back()).norm() <= options_.arrival_tolerance_m;
    case ActionKind::classify:
      return time_s - action_start_s_ >= options_.classify_duration_s - kTimeTolerance_s ||
             (!progress.classified.empty() &&
              progress.classified[static_cast<std::size_t>(a.target)]);
    case ActionKind::finish: return progress.finished;
  }
  return false;
}

void Executor::update_actions(double time_s, const Vec2& vehicle, const MissionProgress& progress) {
  // Bounded: each pass either stops or moves to a later action of the sequence.
  while (acting_) {
    if (actions_[current_].kind == ActionKind::fly) advance_route(vehicle);
    if (!current_action_complete(time_s, vehicle, progress)) return;
    completed_since_plan_ = true;
    if (options_.continue_sequence && current_ + 1 < actions_.size()) {
      start_action(current_ + 1, time_s);
    } else {
      acting_ = false;
      route_.clear();
      next_waypoint_ = 0;
    }
  }
}

bool Executor::issue(Action action, int target, double heading_rad) {
  std::vector<Vec2> remaining;
  if (action == Action::fly && next_waypoint_ < route_.size())
    remaining.assign(route_.begin() + static_cast<std::ptrdiff_t>(next_waypoint_), route_.end());
  const bool same = issued_ && command_.action == action && command_.target == target &&
                    command_.camera_heading_rad == heading_rad &&
                    is_suffix(remaining, command_.waypoints);
  if (same) return false;
  command_.sequence = next_sequence_++;
  command_.action = action;
  command_.target = target;
  command_.camera_heading_rad = heading_rad;
  command_.waypoints = std::move(remaining);
  issued_ = true;
  return true;
}

ExecutorStatus Executor::status_at(double time_s, const MissionProgress& progress) const {
  ExecutorStatus s;
  if (!actions_.empty() && (acting_ || completed_since_plan_)) {
    s.action = actions_[current_];
    s.action_index = static_cast<int>(current_);
  }
  s.action_complete = !acting_ && completed_since_plan_;
  if (progress.finished) {
    s.mode = ExecutorMode::finished;
    s.needs_replan = false;
    s.replan_reason = ReplanReason::none;
    return s;
  }
  s.mode = !plan_ ? ExecutorMode::no_plan : acting_ ? ExecutorMode::acting : ExecutorMode::hovering;
  if (!plan_) {
    s.replan_reason = ReplanReason::no_plan;
  } else if (completed_since_plan_) {
    s.replan_reason = ReplanReason::action_complete;
  } else if (time_s - plan_time_s_ >= options_.replan_period_s - kTimeTolerance_s) {
    s.replan_reason = ReplanReason::period;
  } else {
    s.replan_reason = ReplanReason::none;
  }
  s.needs_replan = s.replan_reason != ReplanReason::none;
  return s;
}

ExecutorOutput Executor::tick(double time_s, const Vec2& vehicle, const BeliefSnapshot& belief,
                              const MissionProgress& progress) {
  require(std::isfinite(time_s), "tick: time_s is not finite");
  require(finite(vehicle), "tick: the vehicle position is not finite");
  require(!last_tick_s_ || time_s >= *last_tick_s_, "tick: time_s = " + std::to_string(time_s) +
                                                        " is before the last tick's " +
                                                        std::to_string(last_tick_s_.value_or(0.0)));
  require(progress.classified.empty() || progress.classified.size() == mission_.agents.size(),
          "tick: " + std::to_string(progress.classified.size()) + " classified flags for " +
              std::to_string(mission_.agents.size()) + " agents");
  // First, as it checks the belief: nothing below throws, so an error leaves the state as it was.
  CameraPointingOptions camera_options;
  camera_options.candidate_count = options_.camera_candidates;
  const CameraChoice greedy =
      choose_camera_heading(vehicle, belief, mission_, progress.classified, sight_, camera_options);
  last_tick_s_ = time_s;

  ExecutorOutput out;
  if (progress.finished) {
    const bool first = !issued_;
    if (first) issue(Action::hover, -1, command_.camera_heading_rad);
    out.command = command_;
    out.status = status_at(time_s, progress);
    out.status.new_command = first;
    out.status.camera = {-1, command_.camera_heading_rad, 0.0};
    return out;
  }

  update_actions(time_s, vehicle, progress);
  const double keep_rad = command_.camera_heading_rad;
  CameraChoice camera = greedy.relevance > 0.0 ? greedy : CameraChoice{-1, keep_rad, 0.0};
  Action action = Action::hover;
  int target = -1;
  if (acting_) {
    const PlanAction& a = actions_[current_];
    switch (a.kind) {
      case ActionKind::fly: action = Action::fly; break;
      case ActionKind::finish: action = Action::finish; break;
      case ActionKind::classify:
        action = Action::classify;
        target = a.target;
        camera = target_camera_heading(vehicle, belief, mission_, target, sight_, keep_rad,
                                       options_.camera_candidates);
        break;
    }
  }
  const bool changed = issue(action, target, camera.heading_rad);
  out.command = command_;
  out.status = status_at(time_s, progress);
  out.status.new_command = changed;
  out.status.camera = camera;
  return out;
}

}  // namespace aloft
