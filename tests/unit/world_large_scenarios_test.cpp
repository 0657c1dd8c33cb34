// The shipped large worlds (config/scenarios/large-*.yaml, issue 13 part 5) keep the promises their
// headers and docs/benchmarks.md make: 1 km × 1 km, 8, 16 and 32 agents of both kinds and both
// motions, several finish areas all reachable and all reachable in time, and nothing placed where
// the world's own rules would silently move it (a free agent inside a building, a road agent far
// from the roads, a road through a building). The loader accepts such mistakes, since they are
// legal, so they are checked here. About 0.1 s in all (the reachability grids).
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace aloft {
namespace {

struct LargeWorld {
  const char* name;
  std::size_t agents;
};

constexpr LargeWorld kLargeWorlds[] = {
    {"large-port", 8}, {"large-industrial", 16}, {"large-town", 32}};

// A road agent's truth further than this from every link is a typo: the simulator would project
// it silently onto whatever link is nearest.
constexpr double kRoadAgentMaxOffset_m = 5.0;

class LargeScenario : public ::testing::TestWithParam<LargeWorld> {};

TEST_P(LargeScenario, IsAKilometreSquareWithTheAgentsItPromises) {
  const Scenario scenario = test::shipped_scenario(GetParam().name);
  const Mission& mission = scenario.mission;
  EXPECT_EQ(mission.bounds.min, Vec2(0.0, 0.0));
  EXPECT_EQ(mission.bounds.max, Vec2(1000.0, 1000.0));
  ASSERT_EQ(mission.agents.size(), GetParam().agents);
  int dangers = 0, targets = 0, on_roads = 0, free = 0, followed = 0;
  for (const AgentSpec& agent : mission.agents) {
    (agent.kind == AgentKind::danger ? dangers : targets) += 1;
    (agent.motion == MotionKind::road ? on_roads : free) += 1;
    if (agent.kind == AgentKind::danger && agent.c_max_per_s < 0.0) ++followed;
  }
  EXPECT_GE(dangers, 2);
  EXPECT_GE(targets, 2);
  EXPECT_GE(on_roads, 2);
  EXPECT_GE(free, 2);
  EXPECT_GE(followed, 1);
  EXPECT_GE(mission.finish_areas.size(), 2u);
  EXPECT_GE(mission.obstacles.size(), 10u);
}

TEST_P(LargeScenario, EveryFinishAreaIsReachableAndTheMissionLongEnoughToCrossTheWorldTwice) {
  const Mission& mission = test::shipped_scenario(GetParam().name).mission;
  const std::vector<bool> reachable = reachable_finish_areas(mission);
  for (std::size_t i = 0; i < reachable.size(); ++i) {
    EXPECT_TRUE(reachable[i]) << "finish_areas[" << i << "]";
  }
  const double diagonal_m = (mission.bounds.max - mission.bounds.min).norm();
  EXPECT_GE(mission.duration_s, 2.0 * diagonal_m / mission.vehicle.speed_mps);
}

TEST_P(LargeScenario, PlacesNothingWhereTheSimulatorWouldMoveIt) {
  const Scenario scenario = test::shipped_scenario(GetParam().name);
  const Mission& mission = scenario.mission;
  ASSERT_EQ(scenario.truth.size(), mission.agents.size());
  const std::vector<Polygon> no_fly = no_fly_polygons(mission);
  const auto inside_no_fly = [&](const Vec2& p) {
    for (const Polygon& polygon : no_fly) {
      if (polygon.contains(p)) return true;
    }
    return false;
  };
  for (std::size_t a = 0; a < mission.agents.size(); ++a) {
    const AgentSpec& agent = mission.agents[a];
    const Vec2& truth = scenario.truth[a].position;
    EXPECT_FALSE(inside_no_fly(agent.prior.mean)) << agent.id << ": prior mean";
    EXPECT_FALSE(inside_no_fly(truth)) << agent.id << ": truth";
    if (agent.motion == MotionKind::road) {
      EXPECT_LE(mission.roads.project(truth).offset_m, kRoadAgentMaxOffset_m) << agent.id;
    }
  }
  // Roads run between obstacles, never through one (of any kind: a container stack or a
  // restricted zone on a road would be as much a mistake as a building).
  std::vector<Polygon> every_obstacle;
  for (const Obstacle& obstacle : mission.obstacles) every_obstacle.push_back(obstacle.polygon);
  const SightBlockers crossing(every_obstacle);
  for (const RoadLink& link : mission.roads.links()) {
    EXPECT_TRUE(crossing.clear(mission.roads.node_position(link.from),
                               mission.roads.node_position(link.to)))
        << mission.roads.node_name(link.from) << " – " << mission.roads.node_name(link.to);
  }
}

INSTANTIATE_TEST_SUITE_P(Shipped, LargeScenario, ::testing::ValuesIn(kLargeWorlds),
                         [](const ::testing::TestParamInfo<LargeWorld>& info) {
                           std::string name = info.param.name;
                           for (char& c : name) {
                             if (c == '-') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace aloft
