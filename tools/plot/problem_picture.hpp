// The problem picture (the paper's Fig. 2): one replan drawn — the belief's particles, the
// expected point utility of docs/model.md §5.1 over the world as a heat map, the selected points,
// the pruned problem graph's paths, and the chosen action. Any thread, one canvas each.
#pragma once

#include "canvas.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aloft::plot {

struct ProblemScene {
  Scenario scenario;
  // The replan's context (Table 1's parameters), kept for the picture's utility field: building
  // it again would repeat the roadmap's construction.
  std::shared_ptr<const PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;  // parallel to the mission's agents: whose utility still counts
  Plan plan;
  double time_s = 0.0;
  bool from_log = false;  // aloftd's replan read back, not one made here
  // From a log: what its reading skipped or could not reach, one line each (empty otherwise).
  std::vector<std::string> notes;
};

// The scene at `at_s`: the estimator (seeded by `seed`) fed the simulator's sensor frames while
// the vehicle hovers at its start until at_s (0: the prior alone), then one replan there with
// Table 1's parameters and no deadline. Throws std::invalid_argument for an at_s that is not in
// [0, the mission's duration), and what the simulator or planner throw.
ProblemScene problem_scene(const Scenario& scenario, std::uint64_t seed, double at_s);

// One of a daemon run's replans, from an lcm-logger file of its bus: the mission (its first valid
// ALOFT_MISSION), the last ALOFT_PLAN made at or before `at_s` (the first plan when none was), and
// the last ALOFT_BELIEF published at or before that plan (the first belief when none was) as the
// particles — a sample of at most 100 per agent, so the utility field is coarser than aloftd's —
// with its classified flags. Events are checked as aloftd checks them; what was skipped, and an
// unreadable tail, are counted in `notes`. Throws std::invalid_argument, naming the file, for one
// that does not open or holds no valid mission, plan or belief.
ProblemScene problem_scene_from_log(const std::string& log_file, double at_s);

void problem_picture(Canvas& canvas, const ProblemScene& scene);

}  // namespace aloft::plot
