// The problem picture (the paper's Fig. 2): one replan drawn — the belief's particles, the
// expected point utility of MODEL.md §5.1 over the world as a heat map, the selected points, the
// pruned problem graph's paths, and the chosen action. Any thread, one canvas each.
#pragma once

#include "canvas.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <memory>

namespace aloft::plot {

struct ProblemScene {
  Scenario scenario;
  // The replan's context (Table 1's parameters), kept for the picture's utility field: building
  // it again would repeat the roadmap's construction.
  std::shared_ptr<const PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  Plan plan;
  double time_s = 0.0;
};

// The scene at `at_s`: the estimator (seeded by `seed`) fed the simulator's sensor frames while
// the vehicle hovers at its start until at_s (0: the prior alone), then one replan there with
// Table 1's parameters and no deadline. Throws std::invalid_argument for an at_s that is not in
// [0, the mission's duration), and what the simulator or planner throw.
ProblemScene problem_scene(const Scenario& scenario, std::uint64_t seed, double at_s);

void problem_picture(Canvas& canvas, const ProblemScene& scene);

}  // namespace aloft::plot
