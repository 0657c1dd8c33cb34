// The aloft planner (and the oracle) through the Planner interface give, for one seed, the very
// plan of the direct call they stand for: replan (the paper's fixed planner, with the request's
// deliberation delay) or plan_compute_aware (with the request's terms).
#include "aloft/planning/aloft_planner.hpp"

#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

namespace aloft {
namespace {

// A random world's context and its belief after a second of ticks with nothing detected.
struct Case {
  Case(std::uint64_t world, bool compute_aware) : mission(make_random_world(world).mission) {
    parameters.compute_aware = compute_aware;
    parameters.n_obs = 2;
    parameters.n_pfs = 2;
    parameters.n_pps = 2;
    context = std::make_unique<PlanningContext>(mission, parameters);
    Rng rng(world);
    Estimator estimator(mission, rng);
    const std::vector<std::optional<Vec2>> none(mission.agents.size());
    for (int k = 0; k < 10; ++k) {
      estimator.tick(0.1, Camera::omnidirectional(mission.vehicle.start, 60.0), none, rng);
    }
    belief = estimator.snapshot();
    progress.classified.assign(mission.agents.size(), false);
    terms.counted = OperationCosts{1.149e-4, 3.452e-6, 1.152e-3, 2.788e-4};
    terms.deliberation_delay_s = 0.5;
  }

  PlanRequest request() const {
    return {*context, *belief, mission.vehicle.start, belief->time_s,
            progress, terms,   Deadline::never()};
  }

  Mission mission;
  PlannerParameters parameters;
  std::unique_ptr<PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;
  DeliberationTerms terms;
};

void expect_same_plan(const Plan& a, const Plan& b) {
  EXPECT_EQ(a.has_action, b.has_action);
  EXPECT_EQ(a.action.kind, b.action.kind);
  EXPECT_EQ(a.action.edge, b.action.edge);
  EXPECT_EQ(a.action.target, b.action.target);
  EXPECT_EQ(a.sequence.size(), b.sequence.size());
  EXPECT_EQ(a.problem.nodes, b.problem.nodes);
  EXPECT_EQ(a.problem.edges.size(), b.problem.edges.size());
  EXPECT_EQ(a.figures.expected_value, b.figures.expected_value);
  EXPECT_EQ(a.figures.depth_reached, b.figures.depth_reached);
  EXPECT_EQ(a.figures.utility_evaluations, b.figures.utility_evaluations);
  EXPECT_EQ(a.figures.simulation_steps, b.figures.simulation_steps);
  EXPECT_EQ(a.figures.simulation_particle_steps, b.figures.simulation_particle_steps);
  EXPECT_EQ(a.figures.n_pg_used, b.figures.n_pg_used);
  EXPECT_EQ(a.figures.kept, b.figures.kept);
}

TEST(AloftPlanner, FixedIsReplanWithTheRequestsDelay) {
  for (std::uint64_t world = 1; world <= 3; ++world) {
    SCOPED_TRACE(world);
    const Case c(world, false);
    AloftPlanner planner(c.parameters);
    Rng through_interface(11), direct(11);
    const Plan a = planner.plan(c.request(), through_interface);
    const Plan b =
        replan(*c.context, c.parameters, *c.belief, c.mission.vehicle.start, c.belief->time_s,
               c.progress, Deadline::never(), direct, Deepening::automatic, 0.5);
    ASSERT_GT(a.problem.nodes.size(), 1u);
    expect_same_plan(a, b);
    // Both drew the same: the engines are in one state.
    EXPECT_EQ(through_interface(), direct());
  }
}

TEST(AloftPlanner, ComputeAwareIsPlanComputeAwareWithTheRequestsTerms) {
  for (std::uint64_t world = 1; world <= 3; ++world) {
    SCOPED_TRACE(world);
    const Case c(world, true);
    AloftPlanner planner(c.parameters);
    Rng through_interface(13), direct(13);
    const Plan a = planner.plan(c.request(), through_interface);
    const Plan b =
        plan_compute_aware(*c.context, c.parameters, *c.belief, c.mission.vehicle.start,
                           c.belief->time_s, c.progress, c.terms, Deadline::never(), direct);
    ASSERT_GT(a.problem.nodes.size(), 1u);
    expect_same_plan(a, b);
    EXPECT_EQ(through_interface(), direct());
  }
}

TEST(OraclePlanner, PlansAsTheAloftPlannerOnTheBeliefItIsHanded) {
  const Case c(2, false);
  AloftPlanner aloft(c.parameters);
  OraclePlanner oracle(c.parameters);
  Rng a_rng(5), b_rng(5);
  expect_same_plan(oracle.plan(c.request(), a_rng), aloft.plan(c.request(), b_rng));
  EXPECT_EQ(oracle.name(), "oracle");
  EXPECT_TRUE(oracle.traits().wants_truth);
}

}  // namespace
}  // namespace aloft
