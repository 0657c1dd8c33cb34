#include "aloft/execution/deliberation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

TEST(Deliberation, CountedTimeIsEachCountTimesItsUnitCost) {
  PlanFigures figures;
  figures.utility_evaluations = 1000;
  figures.utility_particle_terms = 15000;
  figures.simulation_steps = 40;
  figures.simulation_particle_steps = 600;
  SimulatedDynamics dynamics;
  dynamics.utility_evaluation_cost_s = 0.5;  // powers of two: the sums below are exact
  dynamics.utility_particle_cost_s = 0.25;
  dynamics.simulation_step_cost_s = 2.0;
  dynamics.simulation_particle_cost_s = 0.125;
  EXPECT_EQ(counted_deliberation_s(figures, dynamics), 500.0 + 3750.0 + 80.0 + 75.0);

  // Each unit cost multiplies its own count only.
  SimulatedDynamics only_particles{};
  only_particles.utility_evaluation_cost_s = 0.0;
  only_particles.utility_particle_cost_s = 0.0;
  only_particles.simulation_step_cost_s = 0.0;
  only_particles.simulation_particle_cost_s = 1.0;
  EXPECT_EQ(counted_deliberation_s(figures, only_particles), 600.0);
  EXPECT_EQ(counted_deliberation_s(PlanFigures{}, dynamics), 0.0);
}

TEST(Deliberation, EveryUnitCostMustBeNonNegativeAndFinite) {
  const double bad[] = {-1e-9, std::nan(""), std::numeric_limits<double>::infinity()};
  double SimulatedDynamics::*fields[] = {
      &SimulatedDynamics::utility_evaluation_cost_s, &SimulatedDynamics::utility_particle_cost_s,
      &SimulatedDynamics::simulation_step_cost_s, &SimulatedDynamics::simulation_particle_cost_s};
  const char* names[] = {"utility_evaluation_cost_s", "utility_particle_cost_s",
                         "simulation_step_cost_s", "simulation_particle_cost_s"};
  EXPECT_NO_THROW(check_unit_costs(SimulatedDynamics{}));
  for (int field = 0; field < 4; ++field) {
    for (const double value : bad) {
      SimulatedDynamics dynamics;
      dynamics.*fields[field] = value;
      try {
        check_unit_costs(dynamics);
        ADD_FAILURE() << names[field] << " = " << value << " was accepted";
      } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find(names[field]), std::string::npos) << error.what();
      }
    }
  }
}

}  // namespace
}  // namespace aloft
