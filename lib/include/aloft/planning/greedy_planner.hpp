// The greedy baseline behind the Planner interface (planner_interface.hpp): no belief in
// planning. Each replan is the finish reflex (finish_reflex.hpp): fly to the finish area with the
// best R_fa − c_t · (path length / v), among those with a planned path (PathPlanner, the
// planner's safety margin) short enough to fly before the mission's end, then finish. The goal is
// the area's point nearest the vehicle, moved the executor's arrival tolerance + 1 m inwards on
// each axis (to the middle when the area is thinner), so the executor's arrival, declared within
// the tolerance, is always inside the area. A plan is fly(edge 0) on a two-node problem, or
// finish when the vehicle is already in an area; none reachable: no action (hover). Zero counted
// operations; the executor's camera uses the driver's belief. Keeps no state; any one thread.
#pragma once

#include "aloft/planning/planner_interface.hpp"

namespace aloft {

class GreedyPlanner final : public Planner {
 public:
  // `arrival_tolerance_m`: the executor's (ExecutorOptions::arrival_tolerance_m).
  explicit GreedyPlanner(double arrival_tolerance_m) : arrival_tolerance_m_(arrival_tolerance_m) {}

  std::string_view name() const override { return "greedy"; }
  // Not compute-aware, nothing anticipated: no deliberation to price.
  PlannerTraits traits() const override { return {}; }
  // Reads the context, the vehicle and the time; draws nothing from `rng`.
  Plan plan(const PlanRequest& request, Rng& rng) override;

  // The greedy goal lies this much further inside its finish area than the arrival tolerance, so
  // wherever the executor declares arrival the vehicle is inside the area.
  static constexpr double kGoalMargin_m = 1.0;

 private:
  double arrival_tolerance_m_;
};

}  // namespace aloft
