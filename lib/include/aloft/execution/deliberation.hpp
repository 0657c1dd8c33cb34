// The counted model of deliberation time (docs/model.md §9, the paper's §7.1): what a plan would
// have cost a planner whose operations take fixed unit times. Pure arithmetic on a plan's counts.
#pragma once

#include "aloft/execution/simulated_dynamics.hpp"
#include "aloft/planning/operation_costs.hpp"
#include "aloft/planning/plan.hpp"

namespace aloft {

// The counted model's unit costs, each × cost_scale.
OperationCosts counted_costs(const SimulatedDynamics& dynamics);

// (utility_evaluations × utility_evaluation_cost_s + utility_particle_terms ×
// utility_particle_cost_s + simulation_steps × simulation_step_cost_s +
// simulation_particle_steps × simulation_particle_cost_s) × cost_scale, in seconds.
double counted_deliberation_s(const PlanFigures& figures, const SimulatedDynamics& dynamics);

// Throws std::invalid_argument naming the first unit cost that is negative or not finite.
void check_unit_costs(const SimulatedDynamics& dynamics);

}  // namespace aloft
