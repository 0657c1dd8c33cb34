// Tests of the scenario loader and validator (MODEL.md §11): valid files load into the expected
// Scenario, and each kind of bad input is reported with its exact line and key path.
#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace aloft {
namespace {

// A small valid scenario built in code, for validate_scenario.
Scenario make_valid_scenario() {
  Scenario scenario;
  Mission& mission = scenario.mission;
  mission.name = "unit";
  mission.vehicle.start = {10.0, 10.0};
  mission.obstacles.push_back({Polygon({{50, 50}, {80, 50}, {80, 90}, {50, 90}}), true, true});
  mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 30.0});
  mission.roads = RoadNetwork({"a", "b", "c"}, {{0, 100}, {100, 100}, {200, 100}}, {{0, 1}, {1, 2}});
  AgentSpec danger;
  danger.id = "d1";
  danger.motion = MotionKind::road;
  danger.prior.mean = {95, 100};
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.max_speed_mps = 2.0;
  target.prior.mean = {140, 40};
  mission.agents = {danger, target};
  scenario.truth = {{{100, 100}, {0, 0}}, {{150, 45}, {0, 0}}};
  return scenario;
}

// True when some error has exactly this key path and its reason contains `reason_part`.
bool has_error(const std::vector<ScenarioError>& errors, const std::string& key_path,
               const std::string& reason_part = "") {
  return std::any_of(errors.begin(), errors.end(), [&](const ScenarioError& e) {
    return e.key_path == key_path && e.reason.find(reason_part) != std::string::npos;
  });
}

std::string all_messages(const std::vector<ScenarioError>& errors) {
  std::string text;
  for (const auto& e : errors) text += e.to_string() + "\n";
  return text;
}

TEST(ValidateScenario, AcceptsAValidScenario) {
  const auto errors = validate_scenario(make_valid_scenario());
  EXPECT_TRUE(errors.empty()) << all_messages(errors);
}

TEST(ValidateScenario, ReportsEveryProblemWithItsKeyPath) {
  Scenario scenario = make_valid_scenario();
  Mission& mission = scenario.mission;
  mission.name.clear();
  mission.vehicle.start = {60, 60};  // inside the building
  mission.sensor.gamma = 0.05;       // below beta
  mission.finish_areas[0].reward = 0.0;
  mission.agents[0].c_max_per_s = 0.0;
  mission.agents[1].id = "d1";
  mission.agents[1].prior.sigma_m = -1.0;
  scenario.truth[1].position = {250, 45};
  const auto errors = validate_scenario(scenario);
  EXPECT_EQ(errors.size(), 8u) << all_messages(errors);
  EXPECT_TRUE(has_error(errors, "name", "must not be empty"));
  EXPECT_TRUE(has_error(errors, "agent.start", "inside the no-fly obstacle obstacles[0]"));
  EXPECT_TRUE(has_error(errors, "sensor.gamma", "greater than beta"));
  EXPECT_TRUE(has_error(errors, "finish_areas[0].reward", "> 0"));
  EXPECT_TRUE(has_error(errors, "agents[0].c_max", "non-zero"));
  EXPECT_TRUE(has_error(errors, "agents[1].id", "duplicate agent id 'd1'"));
  EXPECT_TRUE(has_error(errors, "agents[1].prior.sigma", "> 0"));
  EXPECT_TRUE(has_error(errors, "agents[1].truth.position", "outside the world"));
  for (const auto& e : errors) EXPECT_EQ(e.line, 0);
}

TEST(ValidateScenario, AllowsAFollowedTargetWithNegativeCMax) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.agents[0].c_max_per_s = -2.0;
  EXPECT_TRUE(validate_scenario(scenario).empty());
}

TEST(ValidateScenario, ChecksRoadsAndRoadAgents) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.roads = RoadNetwork({"a", "a", "c"}, {{0, 100}, {100, 100}, {200, 300}},
                                       {{0, 1}, {1, 0}, {2, 2}});
  const auto errors = validate_scenario(scenario);
  EXPECT_TRUE(has_error(errors, "roads.nodes.a", "duplicate road node name 'a'"));
  EXPECT_TRUE(has_error(errors, "roads.nodes.c", "outside the world"));
  EXPECT_TRUE(has_error(errors, "roads.links[1]", "duplicate link"));
  EXPECT_TRUE(has_error(errors, "roads.links[2]", "to itself"));
  EXPECT_EQ(errors.size(), 4u) << all_messages(errors);

  scenario.mission.roads = RoadNetwork();
  EXPECT_TRUE(has_error(validate_scenario(scenario), "agents[0].motion", "needs a world with roads"));
}

TEST(ValidateScenario, RejectsNonFiniteAndBadGeometry) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.duration_s = std::numeric_limits<double>::infinity();
  scenario.mission.obstacles[0].polygon = Polygon({{50, 50}, {90, 90}, {90, 50}, {50, 70}});
  scenario.mission.finish_areas[0].area = Box{{190, 170}, {170, 190}};
  scenario.truth[0].velocity = {std::nan(""), 0.0};
  const auto errors = validate_scenario(scenario);
  EXPECT_TRUE(has_error(errors, "duration_s", "finite"));
  EXPECT_TRUE(has_error(errors, "obstacles[0].polygon", "intersects itself")) << all_messages(errors);
  EXPECT_TRUE(has_error(errors, "finish_areas[0]", "must be below max"));
  EXPECT_TRUE(has_error(errors, "agents[0].truth.velocity", "finite"));
  EXPECT_EQ(errors.size(), 4u) << all_messages(errors);
}

TEST(ValidateScenario, SkipsContainmentWhenTheWorldIsBroken) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.bounds = Box{{200, 0}, {0, 200}};
  const auto errors = validate_scenario(scenario);
  ASSERT_EQ(errors.size(), 1u) << all_messages(errors);
  EXPECT_EQ(errors[0].key_path, "world");
}

TEST(ValidateScenario, ChecksTheTruthIsParallelToTheAgents) {
  Scenario scenario = make_valid_scenario();
  scenario.truth.pop_back();
  EXPECT_TRUE(has_error(validate_scenario(scenario), "agents", "the truth has 1 entries for 2"));
}

}  // namespace
}  // namespace aloft
