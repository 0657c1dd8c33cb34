// Planner: one replan behind one interface, so that both drivers (the bench's lock-step episode,
// execution/episode.hpp, and aloftd's planner thread) fly whichever planner the configuration's
// `planner.kind` names (planner_registry.hpp makes them). A driver hands each replan a PlanRequest
// of what it knows at that moment and honours the planner's PlannerTraits. A planner is owned by
// one driver's planning loop and called from that one thread; the planners here keep no state
// between calls (each draws only from the Rng it is given), so one planner may serve any number
// of missions.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/planning_context.hpp"

#include <string_view>

namespace aloft {

// What a driver knows when it asks for a plan. Borrowed for the call only.
struct PlanRequest {
  const PlanningContext& context;  // the mission's, built with the planner's parameters
  // The estimator's belief; for a planner that wants_truth, the truth as a belief (one weight-1
  // particle per agent holding its true state), which the driver builds.
  const BeliefSnapshot& belief;
  Vec2 vehicle;   // the vehicle's position, known exactly
  double time_s;  // mission time of the request
  const MissionProgress& progress;
  // The flight's circumstances, which a compute-aware planner prices; every planner may read
  // deliberation_delay_s (0 unless the driver anticipates deliberation for it, see traits).
  DeliberationTerms terms;
  // When an anytime search must stop; its clock, if any, also measures a compute-aware
  // planner's iterations. Deadline::never(): run to the requested depth.
  Deadline deadline;
};

// What a planner asks of its driver.
struct PlannerTraits {
  // It plans on the truth: the driver passes the truth as PlanRequest::belief and points the
  // camera by it too. Only a driver with a truth simulator can (the bench); aloftd refuses it.
  bool wants_truth = false;
  // It prices its own deliberation (compute_aware.hpp): the driver keeps a DeliberationPolicy
  // that may let T_r ticks pass and learns from each plan's figures, fills PlanRequest::terms,
  // and gives a measuring clock in the deadline even when there is no budget.
  bool compute_aware = false;
  // It takes PlanRequest::terms.deliberation_delay_s: when deliberation is charged and the agent
  // hovers through it (and PlannerParameters::anticipate_deliberation), the bench's driver
  // passes the last plan's charged time; otherwise 0.
  bool anticipates_deliberation = false;
};

class Planner {
 public:
  virtual ~Planner() = default;

  // Its name in the registry and in `planner.kind`.
  virtual std::string_view name() const = 0;
  virtual PlannerTraits traits() const = 0;
  // One replan. Throws std::invalid_argument, naming what, for a request it cannot plan from
  // (as replan does, planner.hpp).
  virtual Plan plan(const PlanRequest& request, Rng& rng) = 0;
};

}  // namespace aloft
