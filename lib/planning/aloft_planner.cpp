#include "aloft/planning/aloft_planner.hpp"

#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/planner.hpp"

namespace aloft {

PlannerTraits AloftPlanner::traits() const {
  PlannerTraits traits;
  traits.compute_aware = parameters_.compute_aware;
  traits.anticipates_deliberation = true;
  return traits;
}

Plan AloftPlanner::plan(const PlanRequest& request, Rng& rng) {
  if (parameters_.compute_aware) {
    return plan_compute_aware(request.context, parameters_, request.belief, request.vehicle,
                              request.time_s, request.progress, request.terms, request.deadline,
                              rng);
  }
  return replan(request.context, parameters_, request.belief, request.vehicle, request.time_s,
                request.progress, request.deadline, rng, Deepening::automatic,
                request.terms.deliberation_delay_s);
}

PlannerTraits OraclePlanner::traits() const {
  PlannerTraits traits = AloftPlanner::traits();
  traits.wants_truth = true;
  // As the episode runner has always flown it: the oracle's replans plan for the moment they
  // began, whatever anticipate_deliberation says.
  traits.anticipates_deliberation = false;
  return traits;
}

}  // namespace aloft
