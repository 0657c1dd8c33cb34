// The planner's full replan end to end on random worlds of the paper's family and on hand-built
// missions: it answers with an action that leaves the agent's node, deterministically, finishes
// when that is all there is to do, honours a deadline and refuses bad input by name.
#include "aloft/planning/planner.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

// A mission's context and a belief snapshot after a second of ticks with nothing detected.
struct Case {
  explicit Case(const Mission& mission, std::uint64_t seed = 1)
      : context(std::make_unique<PlanningContext>(mission, parameters)) {
    Rng rng(seed);
    Estimator estimator(mission, rng);
    const std::vector<std::optional<Vec2>> none(mission.agents.size());
    for (int k = 0; k < 10; ++k) {
      estimator.tick(0.1, Camera::omnidirectional(mission.vehicle.start, 60.0), none, rng);
    }
    belief = estimator.snapshot();
    progress.classified.assign(mission.agents.size(), false);
  }

  Plan replan(const Deadline& deadline, std::uint64_t seed,
              Deepening deepening = Deepening::automatic) const {
    Rng rng(seed);
    return aloft::replan(*context, parameters, *belief, context->mission().vehicle.start,
                         belief->time_s, progress, deadline, rng, deepening);
  }

  PlannerParameters parameters;
  std::unique_ptr<PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;
};

class CountingClock : public Clock {
 public:
  double now_s() const override { return static_cast<double>(reads_++); }

 private:
  mutable long reads_ = 0;
};

TEST(PlanningPlanner, ReplansRandomWorldsWithAnActionFromTheAgentsNode) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const Case c(make_random_world(seed).mission, seed);
    const Plan plan = c.replan(Deadline::never(), 100 + seed);
    ASSERT_FALSE(plan.problem.nodes.empty());
    EXPECT_EQ(plan.problem.nodes[0], c.context->mission().vehicle.start);
    EXPECT_LE(plan.problem.nodes.size(), static_cast<std::size_t>(c.parameters.n_pg) + 1);
    ASSERT_TRUE(plan.has_action);
    ASSERT_FALSE(plan.sequence.empty());
    EXPECT_EQ(plan.sequence.front().kind, plan.action.kind);
    if (plan.action.kind == ActionKind::fly) {
      ASSERT_GE(plan.action.edge, 0);
      ASSERT_LT(plan.action.edge, static_cast<int>(plan.problem.edges.size()));
      EXPECT_EQ(plan.problem.edges[plan.action.edge].from, 0);
    }
    EXPECT_EQ(plan.figures.depth_requested, 1);
    EXPECT_EQ(plan.figures.depth_reached, 1);
    EXPECT_FALSE(plan.figures.deadline_hit);
    EXPECT_EQ(plan.figures.nodes_expanded, 1u);  // depth 1: the root alone
    // Point selection evaluates at least one utility per restart and point.
    EXPECT_GE(plan.figures.utility_evaluations,
              static_cast<std::uint64_t>(c.parameters.n_pg * c.parameters.hill_climb_restarts));
    EXPECT_GT(plan.figures.simulation_steps, 0u);
    EXPECT_TRUE(std::isfinite(plan.figures.expected_value));
  }
}

TEST(PlanningPlanner, SameEngineSamePlanBitForBit) {
  const Case c(make_random_world(7).mission, 7);
  const Plan a = c.replan(Deadline::never(), 42);
  const Plan b = c.replan(Deadline::never(), 42);
  ASSERT_EQ(a.problem.nodes.size(), b.problem.nodes.size());
  for (std::size_t i = 0; i < a.problem.nodes.size(); ++i)
    EXPECT_EQ(a.problem.nodes[i], b.problem.nodes[i]);
  EXPECT_EQ(a.problem.edges.size(), b.problem.edges.size());
  EXPECT_EQ(a.action.kind, b.action.kind);
  EXPECT_EQ(a.action.edge, b.action.edge);
  EXPECT_EQ(a.action.target, b.action.target);
  EXPECT_EQ(a.figures.expected_value, b.figures.expected_value);
  EXPECT_EQ(a.figures.utility_evaluations, b.figures.utility_evaluations);
  EXPECT_EQ(a.figures.simulation_steps, b.figures.simulation_steps);
}

TEST(PlanningPlanner, FinishesInsideAFinishAreaWhenNothingElseIsWorthIt) {
  Mission mission;
  mission.name = "finish-here";
  mission.vehicle.start = {180, 180};
  mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 30.0});
  mission.finish_areas.push_back({Box{{10, 10}, {30, 30}}, 20.0});
  const Case c(mission);
  const Plan plan = c.replan(Deadline::never(), 3);
  ASSERT_TRUE(plan.has_action);
  EXPECT_EQ(plan.action.kind, ActionKind::finish);
  EXPECT_EQ(plan.figures.expected_value, 30.0);
}

TEST(PlanningPlanner, NoActionOnceFinished) {
  Case c(make_random_world(2).mission, 2);
  c.progress.finished = true;
  const Plan plan = c.replan(Deadline::never(), 5);
  EXPECT_FALSE(plan.has_action);
  EXPECT_EQ(plan.problem.nodes.size(), 1u);
}

TEST(PlanningPlanner, DeepensUntilTheDeadlineAndAnswersFromAFinishedDepth) {
  Case c(make_random_world(3).mission, 3);
  c.parameters.depth = 4;
  // A clock read per expansion and per step, 3000 reads: depth 1 (a few hundred steps) fits,
  // depth 4 (N_obs = 8, about 10^6 steps) cannot.
  CountingClock clock;
  const Plan plan = c.replan(Deadline::after(clock, 3000.0), 9);
  EXPECT_TRUE(plan.figures.deadline_hit);
  EXPECT_GE(plan.figures.depth_reached, 1);
  EXPECT_LT(plan.figures.depth_reached, 4);
  EXPECT_TRUE(plan.has_action);
  EXPECT_GT(plan.figures.time_used_s, 0.0);
  EXPECT_LE(plan.sequence.size(), static_cast<std::size_t>(plan.figures.depth_reached));
}

TEST(PlanningPlanner, RejectsBadInputNamingWhat) {
  const Case c(make_random_world(4).mission, 4);
  Rng rng(1);
  const Vec2 start = c.context->mission().vehicle.start;
  BeliefSnapshot short_belief = *c.belief;
  short_belief.agents.pop_back();
  const auto message = [&](auto&& call) -> std::string {
    try {
      call();
    } catch (const std::invalid_argument& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_NE(message([&] {
              replan(*c.context, c.parameters, short_belief, start, 0.0, c.progress,
                     Deadline::never(), rng);
            }).find("snapshot"),
            std::string::npos);
  MissionProgress bad_progress;
  EXPECT_NE(message([&] {
              replan(*c.context, c.parameters, *c.belief, start, 0.0, bad_progress,
                     Deadline::never(), rng);
            }).find("progress.classified"),
            std::string::npos);
  EXPECT_NE(message([&] {
              replan(*c.context, c.parameters, *c.belief, Vec2(std::nan(""), 0.0), 0.0, c.progress,
                     Deadline::never(), rng);
            }).find("position"),
            std::string::npos);
  PlannerParameters no_particles = c.parameters;
  no_particles.n_pfs = 0;
  EXPECT_NE(message([&] {
              replan(*c.context, no_particles, *c.belief, start, 0.0, c.progress, Deadline::never(),
                     rng);
            }).find("n_pfs"),
            std::string::npos);
}

}  // namespace
}  // namespace aloft
