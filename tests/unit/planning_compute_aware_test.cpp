// The compute-aware replan's meta level with known answers: the value of computation's formula, a
// budget that allows exactly depth k, growth that stops when thinking cannot pay, plan reuse that
// never answers below continuing, one seed one plan, and SearchSession's iterations equal to
// forward_search's.
#include "aloft/planning/compute_aware.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/planning/forward_search.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace aloft {
namespace {

// The calibrated counted model's unit costs (config/default.yaml).
OperationCosts calibrated() { return {1.149e-4, 3.452e-6, 1.152e-3, 2.788e-4}; }

// A random world's context and its belief after a second of ticks with nothing detected.
struct Case {
  explicit Case(std::uint64_t world) : mission(make_random_world(world).mission) {
    parameters.compute_aware = true;
    parameters.n_obs = 1;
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
    terms.counted = calibrated();
  }

  Plan plan(std::uint64_t seed = 7) const {
    Rng rng(seed);
    return plan_compute_aware(*context, parameters, *belief, mission.vehicle.start, belief->time_s,
                              progress, terms, Deadline::never(), rng);
  }

  Mission mission;
  PlannerParameters parameters;
  std::unique_ptr<PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;
  DeliberationTerms terms;
};

TEST(ComputeAwareValueOfComputation, IsTheExpectedImprovementOfTheClosestAlternative) {
  // One alternative tied with the best, σ = 1: E[max(0, N(0, 1))] = φ(0) = 1/√(2π).
  EXPECT_NEAR(value_of_computation({0.0}, {1.0}), 0.3989422804, 1e-9);
  // Gap = σ = 2: 2 (φ(1) − Q(1)) = 2 (0.2419707245 − 0.1586552539).
  EXPECT_NEAR(value_of_computation({2.0}, {2.0}), 2.0 * (0.2419707245 - 0.1586552539), 1e-9);
  // The largest term counts: the far alternative adds nothing.
  EXPECT_NEAR(value_of_computation({0.0, 50.0}, {1.0, 1.0}), 0.3989422804, 1e-9);
  // Nothing can change: no gain.
  EXPECT_EQ(value_of_computation({1.0}, {0.0}), 0.0);
  EXPECT_EQ(value_of_computation({}, {}), 0.0);
  EXPECT_THROW(value_of_computation({1.0}, {}), std::invalid_argument);
}

TEST(ComputeAware, ABudgetBetweenTwoDepthsStopsAtTheShallowerOne) {
  Case c(3);
  // Thinking is nearly free and always looks worth it, points are fixed: only the budget stops.
  c.terms.hovering = false;
  c.parameters.flying_price_per_s = 1e-9;
  c.parameters.value_change_prior = 1e6;
  c.parameters.min_n_pg = c.parameters.n_pg;
  c.parameters.max_n_obs = c.parameters.n_obs;
  c.parameters.max_n_pfs = c.parameters.n_pfs;
  c.parameters.deliberation_budget_s = 1e9;
  std::vector<double> spent_s;  // spent_s[k]: the whole replan's cost with the search to depth k+1
  for (int depth = 1; depth <= 4; ++depth) {
    c.parameters.max_depth = depth;
    const Plan plan = c.plan();
    ASSERT_EQ(plan.figures.depth_reached, depth);
    EXPECT_EQ(plan.figures.iterations, depth);
    spent_s.push_back(plan.figures.deliberation_s);
  }
  c.parameters.max_depth = 10;
  for (int k = 1; k <= 3; ++k) {
    SCOPED_TRACE(k);
    ASSERT_LT(spent_s[k - 1], spent_s[k]);
    c.parameters.deliberation_budget_s = 0.5 * (spent_s[k - 1] + spent_s[k]);
    const Plan plan = c.plan();
    EXPECT_EQ(plan.figures.depth_reached, k);
    EXPECT_TRUE(plan.figures.stop == GrowthStop::budget ||
                plan.figures.stop == GrowthStop::deadline);
    EXPECT_LE(plan.figures.deliberation_s, c.parameters.deliberation_budget_s + 1e-12);
  }
}

TEST(ComputeAware, ThinkingThatCannotPayStaysAtTheFloor) {
  Case c(3);  // its root has several actions (the budget test deepens it)
  c.parameters.hover_price_per_s = 1e6;  // a second of hovering costs more than any gain
  const Plan plan = c.plan();
  EXPECT_EQ(plan.figures.depth_reached, c.parameters.depth);
  EXPECT_EQ(plan.figures.iterations, 1);
  EXPECT_EQ(plan.figures.stop, GrowthStop::value);
  EXPECT_GT(plan.figures.declined_cost_s, 0.0);
  // Point selection shrinks to its fewest points and then to one restart.
  EXPECT_EQ(plan.figures.n_pg_used, c.parameters.min_n_pg);
  EXPECT_GE(plan.figures.price_per_s, 1e6);
}

TEST(ComputeAware, CheapThoughtBuysEveryPointAndMoreSelectionParticles) {
  Case c(3);
  OperationCosts cheap = calibrated();
  for (double* cost : {&cheap.utility_evaluation_s, &cheap.utility_particle_s,
                       &cheap.simulation_step_s, &cheap.simulation_particle_s}) {
    *cost *= 1e-6;
  }
  c.terms.counted = cheap;
  const Plan plan = c.plan();
  EXPECT_EQ(plan.figures.n_pg_used, c.parameters.n_pg);
  // N_pps doubles from 2 while it fits, up to max_n_pfs = 20: 4, 8, 16.
  EXPECT_EQ(plan.figures.n_pps_used, 16);
}

TEST(ComputeAware, AnswersAreNeverRatedBelowContinuingThePlanBeingFlown) {
  for (std::uint64_t world = 1; world <= 6; ++world) {
    SCOPED_TRACE(world);
    Case c(world);
    // The plan being flown: the first replan's first flight.
    const Plan first = c.plan(11);
    ASSERT_TRUE(first.has_action);
    if (first.action.kind != ActionKind::fly) continue;
    const Vec2 heading = first.problem.edges[first.action.edge].path.waypoints.back();
    c.terms.continuation = heading;
    const Plan plan = c.plan(12);
    ASSERT_TRUE(plan.figures.has_continuation);
    bool is_node = false;
    for (const Vec2& node : plan.problem.nodes) is_node = is_node || (node - heading).norm() <= 1.0;
    EXPECT_TRUE(is_node);
    EXPECT_GE(plan.figures.expected_value, plan.figures.continue_value);
    if (plan.figures.kept) {
      ASSERT_EQ(plan.action.kind, ActionKind::fly);
      EXPECT_LE((plan.problem.edges[plan.action.edge].path.waypoints.back() - heading).norm(), 1.0);
    }
  }
}

TEST(ComputeAware, OneSeedGivesOnePlanUnderTheCountedModel) {
  const Case c(5);
  const Plan a = c.plan(21), b = c.plan(21);
  EXPECT_EQ(a.problem.nodes, b.problem.nodes);
  EXPECT_EQ(a.figures.depth_reached, b.figures.depth_reached);
  EXPECT_EQ(a.figures.simulation_steps, b.figures.simulation_steps);
  EXPECT_EQ(a.figures.expected_value, b.figures.expected_value);
  EXPECT_EQ(a.action.kind, b.action.kind);
  EXPECT_EQ(a.action.edge, b.action.edge);
}

TEST(ComputeAware, RefusesANegativeUnitCostByName) {
  Case c(2);
  c.terms.counted->simulation_step_s = -1.0;
  try {
    c.plan();
    FAIL() << "a negative unit cost was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("unit cost"), std::string::npos) << error.what();
  }
}

TEST(SearchSession, AnIterationIsForwardSearchAtThatDepth) {
  const Case c(6);
  Rng planner_rng(3);
  const Plan plan =
      replan(*c.context, c.parameters, *c.belief, c.mission.vehicle.start, c.belief->time_s,
             c.progress, Deadline::never(), planner_rng, Deepening::never);
  SearchRoot root;
  Rng draw(9);
  for (const AgentBelief& agent : c.belief->agents) {
    root.belief.push_back(subsample(agent.particles, 3, draw));
  }
  root.time_s = c.belief->time_s;
  root.progress = c.progress;
  const SearchModel model = search_model(*c.context);
  for (const int depth : {1, 2}) {
    SCOPED_TRACE(depth);
    SearchOptions options = SearchOptions::from(c.parameters);
    options.depth = depth;
    options.n_obs = 2;
    options.deepening = Deepening::never;
    Rng a(31);
    const SearchResult whole =
        forward_search(model, plan.problem, root, options, Deadline::never(), a);
    PlanFigures figures;
    SearchSession session(model, plan.problem, options, Deadline::never(), figures);
    const SearchIteration iteration = session.run(root, depth, 2, Rng(31));
    ASSERT_TRUE(iteration.completed);
    ASSERT_EQ(iteration.root_values.size(), whole.root_values.size());
    for (std::size_t i = 0; i < whole.root_values.size(); ++i) {
      EXPECT_EQ(iteration.root_values[i].value, whole.root_values[i].value);
    }
    EXPECT_EQ(iteration.value, whole.figures.expected_value);
    EXPECT_EQ(iteration.work.simulation_steps, whole.figures.simulation_steps);
    EXPECT_EQ(figures.simulation_steps, whole.figures.simulation_steps);
  }
}

}  // namespace
}  // namespace aloft
