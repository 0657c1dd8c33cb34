#include "aloft/execution/deliberation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aloft {

double counted_deliberation_s(const PlanFigures& figures, const SimulatedDynamics& dynamics) {
  return static_cast<double>(figures.utility_evaluations) * dynamics.utility_evaluation_cost_s +
         static_cast<double>(figures.utility_particle_terms) * dynamics.utility_particle_cost_s +
         static_cast<double>(figures.simulation_steps) * dynamics.simulation_step_cost_s +
         static_cast<double>(figures.simulation_particle_steps) *
             dynamics.simulation_particle_cost_s;
}

void check_unit_costs(const SimulatedDynamics& dynamics) {
  const struct {
    const char* name;
    double value;
  } costs[] = {{"utility_evaluation_cost_s", dynamics.utility_evaluation_cost_s},
               {"utility_particle_cost_s", dynamics.utility_particle_cost_s},
               {"simulation_step_cost_s", dynamics.simulation_step_cost_s},
               {"simulation_particle_cost_s", dynamics.simulation_particle_cost_s}};
  for (const auto& cost : costs) {
    if (!(std::isfinite(cost.value) && cost.value >= 0.0)) {
      throw std::invalid_argument(std::string("run_episode: ") + cost.name + " = " +
                                  std::to_string(cost.value) +
                                  "; it must be non-negative and finite");
    }
  }
}

}  // namespace aloft
