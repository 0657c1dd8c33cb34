// The mission limits of aloft/world/limits.hpp (docs/limits.md, issue 15): the largest mission
// at every count bound is accepted (so the bound aloft-microbench's BM_LargestMission* measure is
// the one enforced), one more of anything is refused, and an absurd finite value in any field is
// refused by name with its bound — on the YAML path and on the LCM path alike.
#include "aloft/world/limits.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/config/config.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace aloft {
namespace {

std::string all_messages(const std::vector<ScenarioError>& errors) {
  std::string text;
  for (const ScenarioError& e : errors) text += e.to_string() + "\n";
  return text;
}

// Some error is at `key_path` and its reason contains `reason_part`.
bool has_error(const std::vector<ScenarioError>& errors, const std::string& key_path,
               const std::string& reason_part) {
  return std::any_of(errors.begin(), errors.end(), [&](const ScenarioError& e) {
    return e.key_path == key_path && e.reason.find(reason_part) != std::string::npos;
  });
}

std::size_t total_vertices(const Mission& mission) {
  std::size_t total = 0;
  for (const Obstacle& obstacle : mission.obstacles) total += obstacle.polygon.size();
  return total;
}

TEST(LargestValidMission, IsAtEveryCountBoundAndIsAccepted) {
  const Mission mission = limits::largest_valid_mission();
  EXPECT_EQ(mission.obstacles.size(), limits::kMaxObstacles);
  EXPECT_EQ(total_vertices(mission), limits::kMaxTotalVertices);
  std::size_t largest_polygon = 0;
  for (const Obstacle& obstacle : mission.obstacles)
    largest_polygon = std::max(largest_polygon, obstacle.polygon.size());
  EXPECT_EQ(largest_polygon, limits::kMaxPolygonVertices);
  EXPECT_EQ(mission.finish_areas.size(), limits::kMaxFinishAreas);
  EXPECT_EQ(mission.roads.node_count(), limits::kMaxRoadNodes);
  EXPECT_EQ(mission.roads.link_count(), limits::kMaxRoadLinks);
  EXPECT_EQ(mission.agents.size(), limits::kMaxAgents);
  EXPECT_EQ(mission.name.size(), limits::kMaxNameLength);
  const auto errors = validate_mission(mission);
  EXPECT_TRUE(errors.empty()) << all_messages(errors);
}

TEST(LargestValidMission, IsWhatTheDaemonsThreadsBuildFrom) {
  // What aloftd builds when the mission is installed (aloft-microbench's BM_LargestMission*
  // measure how long each takes; no timing here): none of them refuses it.
  const Mission mission = limits::largest_valid_mission();
  const AloftConfig config;
  const PlanningContext context(mission, config.planner);
  EXPECT_GT(context.path_planner().statistics().roadmap_nodes, 2000);
  Rng rng(15);
  const Estimator estimator(mission, rng, config.filter);
  EXPECT_EQ(estimator.snapshot()->agents.size(), limits::kMaxAgents);
  EXPECT_NO_THROW(Executor(mission, executor_options(config)));
}

TEST(LargestValidMission, PassesTheMissionMessageToo) {
  const bridge::MissionDecodeResult decoded =
      bridge::from_message(bridge::to_message(limits::largest_valid_mission(), 0));
  EXPECT_TRUE(decoded.mission.has_value())
      << (decoded.errors.empty() ? std::string() : decoded.errors.front());
}

TEST(MissionLimits, OneMoreOfAnyCountIsRefused) {
  const Mission largest = limits::largest_valid_mission();
  struct Case {
    std::string key_path, reason;
    std::function<void(Mission&)> grow;
  };
  const std::vector<Case> cases = {
      {"obstacles", "65 obstacles is more than the limit of 64",
       [](Mission& m) {
         m.obstacles.push_back({Polygon({{1, 9990}, {2, 9990}, {2, 9991}})});
       }},
      {"obstacles", "more than the limit of " + std::to_string(limits::kMaxTotalVertices),
       [](Mission& m) {
         auto v = m.obstacles[1].polygon.vertices();
         v.insert(v.begin() + 1, (v[0] + v[1]) * 0.5);
         m.obstacles[1].polygon = Polygon(v);
       }},
      {"finish_areas", "101 finish areas is more than the limit of 100",
       [](Mission& m) { m.finish_areas.push_back(m.finish_areas.back()); }},
      {"agents", "65 agents is more than the limit of 64",
       [](Mission& m) {
         m.agents.push_back(m.agents.back());
         m.agents.back().id = "one-more";
       }},
      {"name", "longer than 256 characters", [](Mission& m) { m.name += "x"; }},
  };
  for (const Case& c : cases) {
    Mission mission = largest;
    c.grow(mission);
    const auto errors = validate_mission(mission);
    EXPECT_TRUE(has_error(errors, c.key_path, c.reason)) << c.key_path << "\n"
                                                         << all_messages(errors);
  }
}

TEST(MissionLimits, ARoadNetworkPastItsBoundsIsRefused) {
  std::vector<std::string> names;
  std::vector<Vec2> positions;
  std::vector<std::pair<int, int>> links;
  for (std::size_t n = 0; n <= limits::kMaxRoadNodes; ++n) {
    names.push_back(std::to_string(n));
    positions.emplace_back(0.1 * static_cast<double>(n), 1.0);
    if (n > 0) links.emplace_back(static_cast<int>(n - 1), static_cast<int>(n));
  }
  for (int from = 0; links.size() <= limits::kMaxRoadLinks; ++from) {
    for (int to = from + 2;
         to < static_cast<int>(names.size()) && links.size() <= limits::kMaxRoadLinks; ++to)
      links.emplace_back(from, to);
  }
  Scenario scenario = make_random_world(1);
  scenario.mission.roads = RoadNetwork(names, positions, links);
  const auto errors = validate_scenario(scenario);
  EXPECT_TRUE(has_error(errors, "roads.nodes", "1001 road nodes is more than the limit of 1000"))
      << all_messages(errors);
  EXPECT_TRUE(has_error(errors, "roads.links", "is more than the limit of 2000"))
      << all_messages(errors);
}

// Every number of a mission that 1e300 used to pass (issue 15: 17 fields), with its key path and
// its bound.
struct Field {
  std::string key_path, reason;
  std::function<void(Scenario&, double)> set;
};

std::vector<Field> bounded_fields() {
  return {
      {"duration_s", "is outside (0, 86400]",
       [](Scenario& s, double v) { s.mission.duration_s = v; }},
      {"world.max", "is outside ±1e+06 m",
       [](Scenario& s, double v) { s.mission.bounds.max.x() = v; }},
      {"agent.speed", "is outside (0, 100]",
       [](Scenario& s, double v) { s.mission.vehicle.speed_mps = v; }},
      {"agent.camera_range", "is outside (0, 10000]",
       [](Scenario& s, double v) { s.mission.vehicle.camera_range_m = v; }},
      {"costs.time_per_s", "is outside [0, 1e+06]",
       [](Scenario& s, double v) { s.mission.time_cost_per_s = v; }},
      {"sensor.rate_hz", "is outside (0, 1000]",
       [](Scenario& s, double v) { s.mission.sensor.rate_hz = v; }},
      {"sensor.alpha", "is outside (0, 1000]",
       [](Scenario& s, double v) { s.mission.sensor.alpha_per_m = v; }},
      {"finish_areas[0].reward", "is outside (0, 1e+06]",
       [](Scenario& s, double v) { s.mission.finish_areas[0].reward = v; }},
      {"agents[0].max_speed", "is outside (0, 100]",
       [](Scenario& s, double v) { s.mission.agents[0].max_speed_mps = v; }},
      {"agents[0].accel_sigma", "is outside (0, 100]",
       [](Scenario& s, double v) { s.mission.agents[0].accel_sigma = v; }},
      {"agents[0].c_max", "is outside [-1e+06, 1e+06]",
       [](Scenario& s, double v) { s.mission.agents[0].c_max_per_s = v; }},
      {"agents[0].cost_radius", "is outside (0, 100000]",
       [](Scenario& s, double v) { s.mission.agents[0].cost_radius_m = v; }},
      {"agents[2].reward", "is outside (0, 1e+06]",
       [](Scenario& s, double v) { s.mission.agents[2].reward = v; }},
      {"agents[2].classification_radius", "is outside (0, 100000]",
       [](Scenario& s, double v) { s.mission.agents[2].classification_radius_m = v; }},
      {"agents[2].lambda_max", "is outside (0, 1e+06]",
       [](Scenario& s, double v) { s.mission.agents[2].lambda_max_per_s = v; }},
      {"agents[2].prior.sigma", "is outside (0, 100000]",
       [](Scenario& s, double v) { s.mission.agents[2].prior.sigma_m = v; }},
      {"agents[1].truth.velocity", "is outside [0, 100]",
       [](Scenario& s, double v) { s.truth[1].velocity.x() = v; }},
  };
}

TEST(MissionLimits, AnAbsurdFiniteValueIsRefusedInEveryField) {
  const Scenario valid = make_random_world(1);  // dangers d1, d2 then target t1
  ASSERT_TRUE(validate_scenario(valid).empty());
  ASSERT_EQ(valid.mission.agents[2].kind, AgentKind::target);
  for (const Field& field : bounded_fields()) {
    Scenario scenario = valid;
    field.set(scenario, 1e300);
    const auto errors = validate_scenario(scenario);
    EXPECT_TRUE(has_error(errors, field.key_path, "1e+300 " + field.reason) ||
                has_error(errors, field.key_path, field.reason))
        << field.key_path << "\n"
        << all_messages(errors);
  }
}

TEST(MissionLimits, AWorldOfATrillionMetresOrWiderThan100KmIsRefused) {
  Scenario scenario = make_random_world(1);
  scenario.mission.bounds.min = Vec2(-1e12, -1e12);
  EXPECT_TRUE(has_error(validate_scenario(scenario), "world.min", "is outside ±1e+06 m"));
  scenario.mission.bounds.min = Vec2(-2e5, 0.0);
  EXPECT_TRUE(
      has_error(validate_scenario(scenario), "world", "more than the limit of 100000 m on a side"));
}

TEST(MissionLimits, TheYamlPathNamesTheLineAndTheBound) {
  const ScenarioLoadResult result = parse_scenario(
      "aloft_scenario: 1\nname: n\nworld: {min: [0, 0], max: [200, 200]}\nagent: {start: [10, "
      "10]}\n"
      "agents:\n  - {id: t1, kind: target, motion: free,\n     prior: {mean: [50, 50], sigma: "
      "1e300},"
      " truth: {position: [50, 50]}}\n",
      "t.yaml");
  ASSERT_EQ(result.errors.size(), 1u) << all_messages(result.errors);
  EXPECT_EQ(result.errors[0].to_string(),
            "t.yaml:7: agents[0].prior.sigma: 1e+300 is outside (0, 100000]");
}

TEST(MissionLimits, TheLcmPathRefusesWhatTheYamlPathRefuses) {
  Mission mission = make_random_world(1).mission;
  mission.agents[2].prior.sigma_m = 1e300;
  mission.vehicle.speed_mps = 1e300;
  const bridge::MissionDecodeResult decoded = bridge::from_message(bridge::to_message(mission, 0));
  EXPECT_FALSE(decoded.mission.has_value());
  const auto has = [&](const std::string& message) {
    return std::find(decoded.errors.begin(), decoded.errors.end(), message) != decoded.errors.end();
  };
  EXPECT_TRUE(has("agents[2].prior.sigma: 1e+300 is outside (0, 100000]"));
  EXPECT_TRUE(has("agent.speed: 1e+300 is outside (0, 100]"));
}

}  // namespace
}  // namespace aloft
