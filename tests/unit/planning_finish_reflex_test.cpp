// The finish reflex with known answers: inside a finish area it finishes at the area's reward;
// outside it flies a planned path to a goal inside the best area by R_fa - c_t t, worth exactly
// that; with no time left to reach any area there is none; and goals keep their inset.
#include "aloft/planning/finish_reflex.hpp"

#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

namespace aloft {
namespace {

TEST(FinishReflex, FliesToTheBestReachableAreaAndIsWorthItsRewardLessTheFlight) {
  for (std::uint64_t world = 1; world <= 5; ++world) {
    SCOPED_TRACE(world);
    const Mission mission = make_random_world(world).mission;
    const PlanningContext context(mission, PlannerParameters{});
    const Vec2 start = mission.vehicle.start;
    const auto reflex = finish_reflex(context, start, 0.0, 2.0);
    ASSERT_TRUE(reflex);
    ASSERT_FALSE(reflex->inside);
    ASSERT_FALSE(reflex->path.waypoints.empty());
    const Vec2 goal = reflex->path.waypoints.back();
    double best = -1e300;
    for (const FinishArea& area : mission.finish_areas) {
      const auto path = context.path_planner().plan(start, goal_inside(area.area, start, 2.0));
      if (!path) continue;
      best = std::max(
          best, area.reward - mission.time_cost_per_s * path->length_m / mission.vehicle.speed_mps);
    }
    EXPECT_DOUBLE_EQ(reflex->value, best);
    bool inside = false;
    for (const FinishArea& area : mission.finish_areas) inside = inside || area.area.contains(goal);
    EXPECT_TRUE(inside);
    // From the goal, the reflex is to finish, at that area's reward.
    const auto there = finish_reflex(context, goal, 0.0, 2.0);
    ASSERT_TRUE(there);
    EXPECT_TRUE(there->inside);
    EXPECT_GE(there->value, reflex->value);
    // With no time left to fly anywhere, there is none.
    EXPECT_FALSE(finish_reflex(context, start, mission.duration_s - 0.01, 2.0));
  }
}

TEST(FinishReflex, GoalsLieTheInsetInsideTheirAreaOrOnItsMiddle) {
  const Box area{{0.0, 0.0}, {20.0, 3.0}};
  EXPECT_EQ(goal_inside(area, {-10.0, -10.0}, 2.0), Vec2(2.0, 1.5));  // y: thinner than 2 × 2 m
  EXPECT_EQ(goal_inside(area, {30.0, 1.0}, 1.0), Vec2(19.0, 1.0));
  EXPECT_EQ(goal_inside(area, {5.0, 1.0}, 1.0), Vec2(5.0, 1.0));  // already inside
}

// A vehicle inside the margin (1.72 m below default.yaml's L building) still has a reflex: the
// path leaves the margin first. Before, no path left it and greedy hovered there to the end.
TEST(FinishReflex, FliesFromInsideTheMargin) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const Mission& mission = loaded.scenario->mission;
  const PlanningContext context(mission, PlannerParameters{});
  const Vec2 vehicle{121.71, 28.28};
  ASSERT_FALSE(context.path_planner().is_free(vehicle));
  const auto reflex = finish_reflex(context, vehicle, 0.0, 2.0);
  ASSERT_TRUE(reflex);
  ASSERT_FALSE(reflex->inside);
  ASSERT_GE(reflex->path.waypoints.size(), 3u);
  EXPECT_EQ(reflex->path.waypoints.front(), vehicle);
  EXPECT_TRUE(context.path_planner().is_free(reflex->path.waypoints[1]));
  bool inside = false;
  for (const FinishArea& area : mission.finish_areas)
    inside = inside || area.area.contains(reflex->path.waypoints.back());
  EXPECT_TRUE(inside);
}

}  // namespace
}  // namespace aloft
