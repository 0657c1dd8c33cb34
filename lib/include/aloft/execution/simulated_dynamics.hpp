// SimulatedDynamics: how the bench's lock-step episodes charge the planner's deliberation time
// (docs/model.md §9). A plain value: AloftConfig holds one (the simulated_dynamics group), and
// run_episode and the counted model (deliberation.hpp) read it, so it lives in execution, below
// config. Any thread may read a copy.
#pragma once

namespace aloft {

// docs/model.md §9: how deliberation time is charged in the bench's lock-step episodes.
enum class SimulatedDynamicsMode {
  off,       // deliberation is free (the paper's "SD = no")
  counted,   // counted operations × unit costs (the paper's model, "SD = yes")
  measured,  // the CPU time the planner really took
};

struct SimulatedDynamics {
  SimulatedDynamicsMode sd = SimulatedDynamicsMode::counted;  // Table 1: SD = yes, counted
  // The counted model's unit costs (§7.1): an operation costs a fixed part plus a part per
  // particle it touches (all agents together), so N_pfs and N_pps cost deliberation time as they
  // do in the paper's Fig. 3. Calibrated in docs/results.md ("Calibration"): this machine's
  // costs (aloft-bench --fit-costs) × a slowdown of 1000 for utility evaluations and 6000 for
  // simulation steps, the pair at which Table 2's shape appears.
  double utility_evaluation_cost_s = 1.149e-4;   // per point-utility evaluation
  double utility_particle_cost_s = 3.452e-6;     // per particle of a point-utility evaluation
  double simulation_step_cost_s = 1.152e-3;      // per forward-search simulation step
  double simulation_particle_cost_s = 2.788e-4;  // per particle of a simulation step
  // Every unit cost above × this: how much slower than the calibrated computer the modelled one
  // is (0.01: a hundred times faster; 10: ten times slower). One key to sweep slowdowns with.
  // Under measured, the CPU clock × this (the planner's clock and what is charged): a computer
  // this many times slower than this one, as aloftd at --time-scale K is.
  double cost_scale = 1.0;
  // false: the agent hovers while it deliberates (the paper); true: it keeps flying its plan.
  bool plan_while_flying = false;
};

}  // namespace aloft
