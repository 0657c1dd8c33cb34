// The aloft planner behind the Planner interface (planner_interface.hpp), and the oracle, the
// same planner fed the truth. AloftPlanner is `replan` (planner.hpp), the paper's fixed planner,
// or with PlannerParameters::compute_aware `plan_compute_aware` (compute_aware.hpp), on the
// request's belief; it owns a copy of its parameters, which must be the ones its requests'
// PlanningContext was built with. One driver's planning thread calls it.
#pragma once

#include "aloft/planning/parameters.hpp"
#include "aloft/planning/planner_interface.hpp"

namespace aloft {

class AloftPlanner : public Planner {
 public:
  explicit AloftPlanner(const PlannerParameters& parameters) : parameters_(parameters) {}

  std::string_view name() const override { return "aloft"; }
  // compute_aware as the parameters say; the driver may anticipate its deliberation.
  PlannerTraits traits() const override;
  // plan_compute_aware(context, parameters, belief, vehicle, time_s, progress, terms, deadline,
  // rng) when compute-aware; otherwise replan(..., deadline, rng, Deepening::automatic,
  // terms.deliberation_delay_s).
  Plan plan(const PlanRequest& request, Rng& rng) override;

 private:
  PlannerParameters parameters_;
};

// The oracle: an upper reference for what a better belief could buy. The aloft planner on the
// truth — the driver passes the truth as the belief: each agent's particle set is ONE particle
// with weight 1 holding its true state (the planner's subsamples then are N copies of it); free
// agents: position and velocity; road agents: the nearest point of the roads to the true
// position (RoadNetwork::project: at a node, one of its links), speed |v|, direction the sign of
// v along the link (+1 at rest). The executor points the camera by this true snapshot too; the
// estimator still runs (its figures are unused). It plans for the moment it began: no
// deliberation is anticipated.
class OraclePlanner final : public AloftPlanner {
 public:
  using AloftPlanner::AloftPlanner;

  std::string_view name() const override { return "oracle"; }
  PlannerTraits traits() const override;
};

}  // namespace aloft
