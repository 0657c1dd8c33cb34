#include "aloft/planning/greedy_planner.hpp"

#include "aloft/planning/finish_reflex.hpp"

#include <optional>
#include <utility>

namespace aloft {

Plan GreedyPlanner::plan(const PlanRequest& request, Rng& /*rng*/) {
  Plan plan;
  plan.problem.nodes = {request.vehicle};
  plan.problem.edges_from = {{}};
  std::optional<FinishReflex> reflex = finish_reflex(
      request.context, request.vehicle, request.time_s, arrival_tolerance_m_ + kGoalMargin_m);
  if (!reflex) return plan;
  plan.has_action = true;
  plan.figures.expected_value = reflex->value;
  if (reflex->inside) {
    plan.action = {ActionKind::finish, -1, -1};
  } else {
    plan.problem.nodes.push_back(reflex->path.waypoints.back());
    plan.problem.edges.push_back({0, 1, std::move(reflex->path)});
    plan.problem.edges_from = {{0}, {}};
    plan.problem.planned_paths = 1;
    plan.action = {ActionKind::fly, 0, -1};
  }
  plan.sequence = {plan.action};
  return plan;
}

}  // namespace aloft
