// The greedy planner through the Planner interface is the finish reflex: from the start it flies
// the reflex's path (one edge of a two-node problem) worth its value; inside an area it finishes;
// with no time left it has no action; it never draws from its engine.
#include "aloft/planning/greedy_planner.hpp"

#include "aloft/planning/finish_reflex.hpp"
#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

namespace aloft {
namespace {

TEST(GreedyPlanner, IsTheFinishReflexWithTheArrivalToleranceAndAMetreInside) {
  const double tolerance_m = 1.5;
  for (std::uint64_t world = 1; world <= 5; ++world) {
    SCOPED_TRACE(world);
    const Mission mission = make_random_world(world).mission;
    const PlanningContext context(mission, PlannerParameters{});
    const BeliefSnapshot belief;  // unread
    MissionProgress progress;
    progress.classified.assign(mission.agents.size(), false);
    GreedyPlanner planner(tolerance_m);
    const Vec2 start = mission.vehicle.start;
    Rng rng(3), untouched(3);

    const Plan plan = planner.plan({context, belief, start, 0.0, progress, {}, {}}, rng);
    const auto reflex =
        finish_reflex(context, start, 0.0, tolerance_m + GreedyPlanner::kGoalMargin_m);
    ASSERT_TRUE(reflex);
    ASSERT_FALSE(reflex->inside);
    ASSERT_TRUE(plan.has_action);
    EXPECT_EQ(plan.action.kind, ActionKind::fly);
    EXPECT_EQ(plan.action.edge, 0);
    ASSERT_EQ(plan.sequence.size(), 1u);
    ASSERT_EQ(plan.problem.nodes.size(), 2u);
    EXPECT_EQ(plan.problem.nodes[0], start);
    EXPECT_EQ(plan.problem.nodes[1], reflex->path.waypoints.back());
    ASSERT_EQ(plan.problem.edges.size(), 1u);
    EXPECT_EQ(plan.problem.edges[0].path.waypoints, reflex->path.waypoints);
    EXPECT_EQ(plan.figures.expected_value, reflex->value);
    EXPECT_EQ(plan.figures.utility_evaluations, 0u);
    EXPECT_EQ(rng(), untouched());

    // At the goal: finish, no problem edges.
    const Vec2 goal = reflex->path.waypoints.back();
    const Plan there = planner.plan({context, belief, goal, 0.0, progress, {}, {}}, rng);
    ASSERT_TRUE(there.has_action);
    EXPECT_EQ(there.action.kind, ActionKind::finish);
    EXPECT_TRUE(there.problem.edges.empty());

    // No time left to reach an area: no action, the vehicle's node alone.
    const Plan late =
        planner.plan({context, belief, start, mission.duration_s - 0.01, progress, {}, {}}, rng);
    EXPECT_FALSE(late.has_action);
    EXPECT_EQ(late.problem.nodes.size(), 1u);
  }
}

// From inside the margin (1.72 m below default.yaml's L building, as seen in flight) greedy flies
// out instead of hovering: before, the reflex found no path and every plan had no action.
TEST(GreedyPlanner, FliesOutOfTheMargin) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const Mission& mission = loaded.scenario->mission;
  const PlanningContext context(mission, PlannerParameters{});
  const BeliefSnapshot belief;  // unread
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  GreedyPlanner planner(1.0);
  const Vec2 vehicle{121.71, 28.28};
  ASSERT_FALSE(context.path_planner().is_free(vehicle));
  Rng rng(3);
  const Plan plan = planner.plan({context, belief, vehicle, 0.0, progress, {}, {}}, rng);
  ASSERT_TRUE(plan.has_action);
  EXPECT_EQ(plan.action.kind, ActionKind::fly);
  ASSERT_EQ(plan.problem.edges.size(), 1u);
  const Path& path = plan.problem.edges[0].path;
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ(path.waypoints.front(), vehicle);
  EXPECT_TRUE(context.path_planner().is_free(path.waypoints[1]));
}

}  // namespace
}  // namespace aloft
