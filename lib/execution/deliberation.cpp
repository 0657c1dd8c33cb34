#include "aloft/execution/deliberation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aloft {

OperationCosts counted_costs(const SimulatedDynamics& dynamics) {
  const double k = dynamics.cost_scale;
  return {k * dynamics.utility_evaluation_cost_s, k * dynamics.utility_particle_cost_s,
          k * dynamics.simulation_step_cost_s, k * dynamics.simulation_particle_cost_s};
}

double counted_deliberation_s(const PlanFigures& figures, const SimulatedDynamics& dynamics) {
  return counted_costs(dynamics).seconds(figures);
}

void check_unit_costs(const SimulatedDynamics& dynamics) {
  const struct {
    const char* name;
    double value;
  } costs[] = {{"utility_evaluation_cost_s", dynamics.utility_evaluation_cost_s},
               {"utility_particle_cost_s", dynamics.utility_particle_cost_s},
               {"simulation_step_cost_s", dynamics.simulation_step_cost_s},
               {"simulation_particle_cost_s", dynamics.simulation_particle_cost_s},
               {"cost_scale", dynamics.cost_scale}};
  for (const auto& cost : costs) {
    if (!(std::isfinite(cost.value) && cost.value >= 0.0)) {
      throw std::invalid_argument(std::string("run_episode: ") + cost.name + " = " +
                                  std::to_string(cost.value) +
                                  "; it must be non-negative and finite");
    }
  }
}

}  // namespace aloft
