// Plan: one replan's answer — the generated problem, the chosen action and the whole action
// sequence the search expects to follow, and the figures the paper's deliberation-time model and
// the monitors need. A plain value: the planner builds it, the executor and monitors read it
// (shared as shared_ptr<const Plan> between threads).
#pragma once

#include "aloft/planning/problem.hpp"

#include <cstdint>
#include <vector>

namespace aloft {

enum class ActionKind { fly, classify, finish };

struct PlanAction {
  ActionKind kind = ActionKind::fly;
  int edge = -1;    // fly: index into Problem::edges
  int target = -1;  // classify: index into mission.agents
};

// Why the compute-aware planner stopped growing its search (compute_aware.hpp).
enum class GrowthStop {
  fixed,     // the paper's planner: no growth
  value,     // the next step's expected gain did not outweigh its price
  budget,    // the next step was predicted not to fit the deliberation budget
  limits,    // depth, N_obs and N_pfs were all at their maxima (or nothing was left to decide)
  deadline,  // a step was started and the deadline stopped it; the last complete answer stands
};

struct PlanFigures {
  int depth_requested = 0;
  int depth_reached = 0;  // deepest search iteration that finished
  std::uint64_t nodes_expanded = 0;
  std::uint64_t utility_evaluations = 0;  // §7.1's first counted operation (point utilities)
  std::uint64_t simulation_steps = 0;     // §7.1's second (τ_plan prediction steps in the search)
  // The same operations weighed by their size: the particles (all agents together) each utility
  // evaluation averaged over, and each simulation step predicted — what the counted model's
  // per-particle unit costs multiply (execution/deliberation.hpp).
  std::uint64_t utility_particle_terms = 0;
  std::uint64_t simulation_particle_steps = 0;
  double time_used_s = 0.0;  // by the deadline's clock (0 without one)
  bool deadline_hit = false;
  double expected_value = 0.0;  // the search's estimate for the chosen action

  // What the replan chose and bought. The paper's planner reports its fixed parameters, one
  // iteration per depth searched and stop = fixed.
  int n_pg_used = 0;  // points selected (asked for; fewer may be found)
  int n_pps_used = 0;
  int n_obs_used = 0;  // of the answering iteration
  int n_pfs_used = 0;
  int iterations = 0;  // search iterations run, complete or not
  GrowthStop stop = GrowthStop::fixed;
  double deliberation_s = 0.0;  // in the planner's time model (counted seconds or the clock's)
  double selection_s = 0.0;     // of it, point selection's (compute-aware only)
  double price_per_s = 0.0;     // what the meta level charged a second of deliberation, points
  // The step it did not take: its expected gain (points) and predicted cost (s); 0 when none.
  double declined_gain = 0.0;
  double declined_cost_s = 0.0;
  // Plan reuse: whether the plan being flown was a candidate (its next node a problem node), the
  // search's value of continuing it, and whether the answer continues it.
  bool has_continuation = false;
  double continue_value = 0.0;
  bool kept = false;
};

struct Plan {
  Problem problem;
  bool has_action = false;  // false: nothing applicable (e.g. no problem edges and nothing else)
  PlanAction action;        // the first action of `sequence`
  std::vector<PlanAction> sequence;
  PlanFigures figures;
};

}  // namespace aloft
