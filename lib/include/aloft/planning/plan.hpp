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

struct PlanFigures {
  int depth_requested = 0;
  int depth_reached = 0;                  // deepest search iteration that finished
  std::uint64_t nodes_expanded = 0;
  std::uint64_t utility_evaluations = 0;  // §7.1's first counted operation (point utilities)
  std::uint64_t simulation_steps = 0;     // §7.1's second (τ_plan prediction steps in the search)
  // The same operations weighed by their size: the particles (all agents together) each utility
  // evaluation averaged over, and each simulation step predicted — what the counted model's
  // per-particle unit costs multiply (execution/deliberation.hpp).
  std::uint64_t utility_particle_terms = 0;
  std::uint64_t simulation_particle_steps = 0;
  double time_used_s = 0.0;               // by the deadline's clock (0 without one)
  bool deadline_hit = false;
  double expected_value = 0.0;            // the search's estimate for the chosen action
};

struct Plan {
  Problem problem;
  bool has_action = false;  // false: nothing applicable (e.g. no problem edges and nothing else)
  PlanAction action;        // the first action of `sequence`
  std::vector<PlanAction> sequence;
  PlanFigures figures;
};

}  // namespace aloft
