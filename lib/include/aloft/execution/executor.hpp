// Executor: follows the current Plan one tick at a time (docs/model.md §8, paper §6.2–6.3) — flies
// the chosen edge, classifies, finishes, points the camera greedily — and says when to replan. It
// turns each tick's inputs into the aloft::Command to send and a status; it holds the plan it
// follows (shared, immutable) and a copy of the mission data it reads. No clock, no randomness:
// time comes in with every call. Single-threaded: the daemon's executor thread (20 Hz) or the
// bench's lock-step loop; hand it plans through set_plan on that same thread.
//
// Choices (docs/model.md):
// - Commands: a new sequence id exactly when the action, its target, its route or the camera
//   heading changes; the waypoints sent are the route's remaining ones from the vehicle's position.
//   Passing a waypoint is progress, not a change, so it sends nothing.
// - fly(edge): Action::fly along the edge's path without its first waypoint (the node the plan
//   started from). Complete when the vehicle is within arrival_tolerance_m of the edge's last
//   waypoint. A waypoint counts as passed once the vehicle is within that tolerance of the leg
//   after it and beyond its start (so a re-sent route never sends the vehicle back).
// - classify(ot): Action::classify without waypoints (hover), the camera on the target
//   (target_camera_heading). Complete after classify_duration_s or when the target is classified.
// - finish: Action::finish without waypoints, the camera greedy; it ends when progress.finished.
// - After the action completes: hover (camera greedy) until set_plan, or with continue_sequence
//   go on with the plan's next action while the replan is requested. Off by default: the paper
//   replans at once and never flies a stale sequence.
// - needs_replan is a level, true from the moment T_r has passed since set_plan, the action has
//   completed, or there is no plan, until the next set_plan; false once finished.
// - The camera keeps its last heading while no candidate sees anything relevant (rather than
//   swinging to candidate 0 and sending a new command for nothing).
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/execution/camera_pointing.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/sim/command.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace aloft {

struct ExecutorOptions {
  double replan_period_s = PlannerParameters{}.replan_period_s;          // T_r
  double classify_duration_s = PlannerParameters{}.classify_duration_s;  // one classify(ot)
  // Arrival at an edge's end node, and passing a waypoint. The simulator lands exactly on
  // waypoints; a real vehicle needs some slack, and a 1 m corner cut stays inside the planner's
  // 2 m safety margin.
  double arrival_tolerance_m = 1.0;
  int camera_candidates = 36;
  bool continue_sequence = false;  // see the header comment
  double initial_camera_heading_rad = 0.0;
  // The first command's sequence id. A vehicle refuses ids that go back (aloft-sim's command
  // intake), so an executor that takes over from another on the same vehicle (aloftd's, at each
  // new mission) goes on from the previous one's next_sequence().
  std::uint64_t first_sequence = 1;

  // The planner's T_r and classify duration, everything else default.
  static ExecutorOptions from(const PlannerParameters& parameters);
};

enum class ExecutorMode {
  no_plan,   // never given a plan (or given a null one): hover, camera greedy
  acting,    // following `action`
  hovering,  // the plan's action(s) completed, or it had none: hover until a new plan
  finished,  // progress.finished: nothing more to do
};

enum class ReplanReason { none, no_plan, period, action_complete };

struct ExecutorStatus {
  ExecutorMode mode = ExecutorMode::no_plan;
  // The action followed (acting), or the last one completed (hovering); none otherwise.
  std::optional<PlanAction> action;
  int action_index = -1;         // into the plan's sequence
  bool action_complete = false;  // `action` has completed
  bool needs_replan = true;
  ReplanReason replan_reason = ReplanReason::no_plan;
  bool new_command = false;  // this tick's command has a new sequence id
  CameraChoice camera;       // the heading chosen this tick
};

struct ExecutorOutput {
  Command command;
  ExecutorStatus status;
};

class Executor {
 public:
  // Copies what it needs of the mission (agents, camera, sight blockers). Throws
  // std::invalid_argument for options out of range (non-positive T_r, negative durations or
  // tolerance, fewer than 1 candidate, non-finite values), naming the field.
  explicit Executor(const Mission& mission, const ExecutorOptions& options = {});

  // Follow `plan` from time_s (the T_r clock restarts; a null plan means none). Throws
  // std::invalid_argument, keeping the current plan, when an action of the plan names an edge
  // the problem lacks or with an empty or non-finite path, or a classify target that is not an
  // observation target of the mission, or when time_s is not finite.
  void set_plan(std::shared_ptr<const Plan> plan, double time_s);

  // Lets a period request pass (the compute-aware planner's "continue without replanning"): the
  // T_r clock restarts at time_s, the plan and the progress through it are kept. A request for
  // any other reason (no plan, an action complete) stands. Throws std::invalid_argument for a
  // non-finite time.
  void defer_replan(double time_s);

  // One tick. Throws std::invalid_argument for a non-finite time or position, a time earlier than
  // the last tick's, progress.classified not parallel to the mission's agents (empty is allowed:
  // none classified), or a belief the camera cannot use (see camera_heading_relevance); the
  // executor's state is then unchanged.
  ExecutorOutput tick(double time_s, const Vec2& vehicle, const BeliefSnapshot& belief,
                      const MissionProgress& progress);

  const std::shared_ptr<const Plan>& plan() const { return plan_; }
  const Command& last_command() const { return command_; }
  const ExecutorOptions& options() const { return options_; }

  // The id the next new command will take.
  std::uint64_t next_sequence() const { return next_sequence_; }

 private:
  std::vector<PlanAction> actions_of(const Plan& plan) const;
  void check_plan(const Plan& plan) const;
  void start_action(std::size_t index, double time_s);
  void advance_route(const Vec2& vehicle);
  bool current_action_complete(double time_s, const Vec2& vehicle,
                               const MissionProgress& progress) const;
  void update_actions(double time_s, const Vec2& vehicle, const MissionProgress& progress);
  CameraChoice choose_camera(const Vec2& vehicle, const BeliefSnapshot& belief,
                             const MissionProgress& progress) const;
  bool issue(Action action, int target, double heading_rad);
  ExecutorStatus status_at(double time_s, const MissionProgress& progress) const;

  Mission mission_;
  SightBlockers sight_;
  ExecutorOptions options_;

  std::shared_ptr<const Plan> plan_;
  double plan_time_s_ = 0.0;
  std::vector<PlanAction> actions_;  // plan.sequence, or {plan.action}
  std::size_t current_ = 0;          // index into actions_
  bool acting_ = false;              // actions_[current_] is being followed
  bool completed_since_plan_ = false;
  double action_start_s_ = 0.0;
  std::vector<Vec2> route_;        // fly: the edge's path, its first point the node it left from
  std::size_t next_waypoint_ = 0;  // index into route_ of the next point to reach

  std::optional<double> last_tick_s_;
  Command command_;
  bool issued_ = false;
  std::uint64_t next_sequence_ = 1;
};

}  // namespace aloft
