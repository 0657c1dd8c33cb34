// OperationCosts: what a planner's counted operations cost in seconds (docs/model.md §9's counted
// model, with aloft's per-particle parts), and CountedClock, the Clock whose time is the cost of
// the work counted so far — so that a Deadline can stop a search under the counted model as the
// CPU clock stops it under measured compute, deterministically. Plain values; a CountedClock
// borrows the figures it reads and is read by the thread that updates them.
#pragma once

#include "aloft/planning/deadline.hpp"
#include "aloft/planning/plan.hpp"

namespace aloft {

struct OperationCosts {
  double utility_evaluation_s = 0.0;   // per point-utility evaluation
  double utility_particle_s = 0.0;     // per particle of a point-utility evaluation
  double simulation_step_s = 0.0;      // per forward-search simulation step
  double simulation_particle_s = 0.0;  // per particle of a simulation step

  // The cost of the operations counted in `work`.
  double seconds(const PlanFigures& work) const {
    return static_cast<double>(work.utility_evaluations) * utility_evaluation_s +
           static_cast<double>(work.utility_particle_terms) * utility_particle_s +
           static_cast<double>(work.simulation_steps) * simulation_step_s +
           static_cast<double>(work.simulation_particle_steps) * simulation_particle_s;
  }
  bool free() const {
    return utility_evaluation_s == 0.0 && utility_particle_s == 0.0 && simulation_step_s == 0.0 &&
           simulation_particle_s == 0.0;
  }
};

class CountedClock final : public Clock {
 public:
  CountedClock(const OperationCosts& costs, const PlanFigures& work) : costs_(costs), work_(work) {}
  double now_s() const override { return costs_.seconds(work_); }

 private:
  OperationCosts costs_;
  const PlanFigures& work_;
};

}  // namespace aloft
