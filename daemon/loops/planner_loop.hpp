// aloftd's planner loop (daemon/README.md, Threads): anytime, not fixed-rate. One cycle checks
// whether a plan is due (the executor asked, or the last plan is old enough) and everything it
// needs is there; if so it makes one plan from the latest belief, vehicle state and progress under
// daemon.planner_deadline_s, hands it to the executor (LoopHandoffs::plans) and publishes
// ALOFT_PLAN. It holds the mission's planning context, its engine, the plan sequence and what the
// last plan measured. The Runtime calls cycle() from the planner thread and waits on
// LoopHandoffs::replan_cv when it returns `waiting`; a unit test calls it directly.
#pragma once

#include "aloft/core/random.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/planner_interface.hpp"
#include "aloft/planning/planner_registry.hpp"
#include "aloft/planning/planning_context.hpp"
#include "loops/loop_wiring.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>

namespace aloft::daemon {

// The options aloftd builds planner.kind's planner with.
PlannerOptions daemon_planner_options(const AloftConfig& config);

// Why aloftd cannot fly planner.kind's planner; empty when it can. It has no truth simulator, so a
// planner that wants the truth (the oracle) is refused before anything starts.
std::string refused_planner(const AloftConfig& config);

class PlannerLoop {
 public:
  enum class Step {
    waiting,  // nothing due, or an input missing: wait for a request (or a short while)
    planned,  // a plan was published
    skipped,  // due, but progress did not match the mission: try again at once
    failed,   // planning threw (logged): back off before the next cycle
  };

  // `beat` is called when a cycle has done a long piece of work (the roadmap) and goes on to
  // the next (the replan), for the supervisor's watchdog.
  PlannerLoop(LoopWiring wiring, std::function<void()> beat);

  Step cycle(double now_s);

 private:
  // The one call that makes a plan: planner.kind's planner through the Planner interface.
  Plan make_plan(const BeliefSnapshot& belief, Vec2 position, double time_s,
                 const MissionProgress& progress, std::uint64_t generation,
                 const Deadline& deadline);
  // The compute-aware planner's terms: the clock is the time model (the deadline's), the flight
  // as the executor last described it when it asked.
  DeliberationTerms flight_terms(std::uint64_t generation) const;

  LoopWiring wiring_;
  std::function<void()> beat_;
  Rng rng_;
  std::unique_ptr<PlanningContext> context_;
  std::uint64_t generation_ = 0;
  std::uint64_t sequence_ = 0;  // of the last plan_t published
  double last_plan_s_ = -std::numeric_limits<double>::infinity();
  std::optional<double> selection_s_per_point_;  // the last plan's, for the compute-aware planner
  std::unique_ptr<Planner> planner_;
};

}  // namespace aloft::daemon
