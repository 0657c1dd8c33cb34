// Tests of the scenario loader and validator (docs/model.md §11): valid files load into the
// expected Scenario, and each kind of bad input is reported with its exact line and key path.
#include "aloft/world/scenario_loader.hpp"

#include "aloft/world/limits.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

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
  mission.roads =
      RoadNetwork({"a", "b", "c"}, {{0, 100}, {100, 100}, {200, 100}}, {{0, 1}, {1, 2}});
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

TEST(ValidateScenario, AMissionAloneIsCheckedAsInItsScenarioButForTheTruth) {
  Scenario scenario = make_valid_scenario();
  EXPECT_TRUE(validate_mission(scenario.mission).empty());
  scenario.mission.agents[1].prior.sigma_m = -1.0;
  scenario.truth[1].position = {250, 45};  // the truth is not the mission's: not looked at
  const auto errors = validate_mission(scenario.mission);
  ASSERT_EQ(errors.size(), 1u) << all_messages(errors);
  EXPECT_TRUE(has_error(errors, "agents[1].prior.sigma", "> 0"));
  EXPECT_EQ(validate_scenario(scenario).size(), 2u);
}

TEST(LoadScenarioSource, RandomSeedOrAFile) {
  const ScenarioLoadResult random = load_scenario_source("random:7");
  ASSERT_TRUE(random.scenario);
  EXPECT_EQ(random.scenario->seed, make_random_world(7).seed);
  for (const char* bad : {"random:", "random:x", "random:7x"}) {
    const ScenarioLoadResult result = load_scenario_source(bad);
    EXPECT_FALSE(result.scenario) << bad;
    ASSERT_EQ(result.errors.size(), 1u) << bad;
    EXPECT_EQ(result.errors[0].to_string(),
              std::string(bad) + ": expected random:SEED with SEED a number");
  }
  EXPECT_FALSE(load_scenario_source("/nonexistent.yaml").scenario);
}

TEST(ValidateScenario, AllowsAFollowedTargetWithNegativeCMax) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.agents[0].c_max_per_s = -2.0;
  EXPECT_TRUE(validate_scenario(scenario).empty());
}

TEST(ValidateScenario, ChecksRoadsAndRoadAgents) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.roads =
      RoadNetwork({"a", "a", "c"}, {{0, 100}, {100, 100}, {200, 300}}, {{0, 1}, {1, 0}, {2, 2}});
  const auto errors = validate_scenario(scenario);
  EXPECT_TRUE(has_error(errors, "roads.nodes.a", "duplicate road node name 'a'"));
  EXPECT_TRUE(has_error(errors, "roads.nodes.c", "outside the world"));
  EXPECT_TRUE(has_error(errors, "roads.links[1]", "duplicate link"));
  EXPECT_TRUE(has_error(errors, "roads.links[2]", "to itself"));
  EXPECT_EQ(errors.size(), 4u) << all_messages(errors);

  scenario.mission.roads = RoadNetwork();
  EXPECT_TRUE(
      has_error(validate_scenario(scenario), "agents[0].motion", "needs a world with roads"));
}

TEST(ValidateScenario, RejectsNonFiniteAndBadGeometry) {
  Scenario scenario = make_valid_scenario();
  scenario.mission.duration_s = std::numeric_limits<double>::infinity();
  scenario.mission.obstacles[0].polygon = Polygon({{50, 50}, {90, 90}, {90, 50}, {50, 70}});
  scenario.mission.finish_areas[0].area = Box{{190, 170}, {170, 190}};
  scenario.truth[0].velocity = {std::nan(""), 0.0};
  const auto errors = validate_scenario(scenario);
  EXPECT_TRUE(has_error(errors, "duration_s", "finite"));
  EXPECT_TRUE(has_error(errors, "obstacles[0].polygon", "intersects itself"))
      << all_messages(errors);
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

// ---- the YAML path ----

// A valid scenario; tests edit one piece of it, keeping the line count, so lines stay known.
const std::string kBase = R"(aloft_scenario: 1
name: unit
seed: 7
duration_s: 300
world: {min: [0, 0], max: [200, 200]}
agent: {start: [10, 10], speed: 8.0, camera_range: 60, camera_fov_deg: 90}
costs: {time_per_s: 0.2}
sensor: {rate_hz: 10, p_max: 1.0, alpha: 0.1, epsilon: 0.01, beta: 0.1, gamma: 0.9}
obstacles:
  - {polygon: [[50, 50], [80, 50], [80, 90], [50, 90]], no_fly: true, blocks_sight: true}
  - {polygon: [[100, 150], [130, 150], [130, 170]], no_fly: true, blocks_sight: false}
finish_areas:
  - {min: [170, 170], max: [190, 190], reward: 30}
roads:
  nodes: {a: [0, 100], b: [100, 100], c: [200, 100], d: [100, 200]}
  links: [[a, b], [b, c], [b, d]]
agents:
  - {id: d1, kind: danger, motion: road, max_speed: 3, c_max: 5, cost_radius: 40,
     prior: {mean: [95, 100], sigma: 15}, truth: {position: [100, 100]}}
  - {id: t1, kind: target, motion: free, max_speed: 2, reward: 50, classification_radius: 50,
     lambda_max: 0.5, prior: {mean: [140, 40], sigma: 15}, truth: {position: [150, 45]}}
)";

// kBase with each `from` (which must occur exactly once) replaced by its `to`.
std::string edited(std::initializer_list<std::pair<std::string, std::string>> edits) {
  std::string text = kBase;
  for (const auto& [from, to] : edits) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "not in the base: " << from;
    if (at == std::string::npos) continue;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "twice in the base: " << from;
    text.replace(at, from.size(), to);
  }
  return text;
}

std::vector<ScenarioError> errors_of(const std::string& text) {
  const ScenarioLoadResult result = parse_scenario(text, "t.yaml");
  EXPECT_EQ(result.scenario.has_value(), result.errors.empty());
  return result.errors;
}

// True when some error has exactly this line and key path, and its reason contains `reason_part`.
bool has_located(const std::vector<ScenarioError>& errors, int line, const std::string& key_path,
                 const std::string& reason_part) {
  return std::any_of(errors.begin(), errors.end(), [&](const ScenarioError& e) {
    return e.file == "t.yaml" && e.line == line && e.key_path == key_path &&
           e.reason.find(reason_part) != std::string::npos;
  });
}

// The text has exactly one error, at this line and key path.
void expect_only_error(const std::string& text, int line, const std::string& key_path,
                       const std::string& reason_part) {
  const auto errors = errors_of(text);
  EXPECT_EQ(errors.size(), 1u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, line, key_path, reason_part)) << all_messages(errors);
}

TEST(ParseScenario, MapsEveryKeyIntoTheScenario) {
  const ScenarioLoadResult result = parse_scenario(kBase, "t.yaml");
  ASSERT_TRUE(result.scenario) << all_messages(result.errors);
  const Scenario& s = *result.scenario;
  const Mission& m = s.mission;
  EXPECT_EQ(m.name, "unit");
  EXPECT_EQ(s.seed, 7u);
  EXPECT_DOUBLE_EQ(m.duration_s, 300.0);
  EXPECT_DOUBLE_EQ(m.bounds.max.x(), 200.0);
  EXPECT_EQ(m.vehicle.start, Vec2(10, 10));
  EXPECT_DOUBLE_EQ(m.vehicle.camera_fov_rad, std::numbers::pi / 2.0);
  EXPECT_DOUBLE_EQ(m.sensor.gamma, 0.9);
  ASSERT_EQ(m.obstacles.size(), 2u);
  EXPECT_FALSE(m.obstacles[1].blocks_sight);
  EXPECT_DOUBLE_EQ(m.obstacles[0].polygon.area(), 30.0 * 40.0);
  ASSERT_EQ(m.finish_areas.size(), 1u);
  EXPECT_DOUBLE_EQ(m.finish_areas[0].reward, 30.0);
  EXPECT_EQ(m.roads.node_count(), 4u);
  ASSERT_EQ(m.roads.link_count(), 3u);
  EXPECT_EQ(m.roads.node_name(m.roads.link(2).to), "d");
  ASSERT_EQ(m.agents.size(), 2u);
  EXPECT_EQ(m.agents[0].motion, MotionKind::road);
  EXPECT_EQ(m.agents[1].kind, AgentKind::target);
  EXPECT_EQ(m.agents[1].prior.mean, Vec2(140, 40));
  ASSERT_EQ(s.truth.size(), 2u);
  EXPECT_EQ(s.truth[1].position, Vec2(150, 45));
}

TEST(ParseScenario, FillsInMissingOptionalKeysWithModelDefaults) {
  const ScenarioLoadResult result = parse_scenario(R"(aloft_scenario: 1
name: minimal
world: {min: [0, 0], max: [200, 200]}
agent: {start: [5, 5]}
agents:
  - {id: d, kind: danger, motion: free, prior: {mean: [50, 50]}, truth: {position: [50, 50]}}
  - {id: t, kind: target, motion: free, prior: {mean: [60, 60]}, truth: {position: [60, 60]}}
)",
                                                   "t.yaml");
  ASSERT_TRUE(result.scenario) << all_messages(result.errors);
  const Mission& m = result.scenario->mission;
  EXPECT_EQ(result.scenario->seed, 0u);
  EXPECT_DOUBLE_EQ(m.duration_s, 300.0);
  EXPECT_DOUBLE_EQ(m.vehicle.speed_mps, 8.0);
  EXPECT_DOUBLE_EQ(m.time_cost_per_s, 0.2);
  EXPECT_TRUE(m.obstacles.empty());
  EXPECT_TRUE(m.roads.empty());
  EXPECT_DOUBLE_EQ(m.agents[0].max_speed_mps, 3.0);
  EXPECT_DOUBLE_EQ(m.agents[0].cost_radius_m, 40.0);
  EXPECT_DOUBLE_EQ(m.agents[1].max_speed_mps, 2.0);
  EXPECT_DOUBLE_EQ(m.agents[1].lambda_max_per_s, 0.5);
  EXPECT_DOUBLE_EQ(m.agents[1].prior.sigma_m, 15.0);
  EXPECT_EQ(result.scenario->truth[0].velocity, Vec2(0, 0));
}

TEST(ParseScenario, FormatsErrorsAsFileLinePathReason) {
  const auto errors = errors_of(edited({{"cost_radius: 40", "cost_radus: 40"}}));
  ASSERT_EQ(errors.size(), 1u) << all_messages(errors);
  EXPECT_EQ(
      errors[0].to_string(),
      "t.yaml:18: agents[0].cost_radus: unknown key 'cost_radus' (did you mean 'cost_radius'?)");
}

TEST(LoadScenarioFile, ReportsAMissingFileWithoutALine) {
  const auto result = load_scenario_file("/nonexistent/x.yaml");
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_FALSE(result.scenario);
  EXPECT_EQ(result.errors[0].to_string(), "/nonexistent/x.yaml: cannot open: no such file");
}

TEST(LoadScenarioFile, ReportsADirectory) {
  const auto result = load_scenario_file(ALOFT_TEST_DATA_DIR);
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_NE(result.errors[0].reason.find("is a directory"), std::string::npos);
}

TEST(LoadScenarioFile, RefusesDevicesAndFilesOverOneMebibyte) {
  // Not regular files: refused before a byte is read (a FIFO blocked aloft-sim --check for ever).
  const auto endless = load_scenario_file("/dev/zero");
  ASSERT_EQ(endless.errors.size(), 1u) << all_messages(endless.errors);
  EXPECT_EQ(endless.errors[0].to_string(),
            "/dev/zero: cannot read: is a character device, not a regular file");
  EXPECT_EQ(load_scenario_file("/dev/null").errors.at(0).to_string(),
            "/dev/null: cannot read: is a character device, not a regular file");
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("aloft_huge_scenario_" + std::to_string(::getpid()));
  std::ofstream(path) << std::string((std::size_t{1} << 20) + 1, '#');
  const auto huge = load_scenario_file(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(huge.errors.size(), 1u) << all_messages(huge.errors);
  EXPECT_EQ(huge.errors[0].reason, "the file is larger than 1 MiB; a scenario is a few kilobytes");
  const std::filesystem::path empty_path = std::filesystem::temp_directory_path() /
                                           ("aloft_empty_scenario_" + std::to_string(::getpid()));
  std::ofstream{empty_path};
  const auto empty = load_scenario_file(empty_path.string());
  std::filesystem::remove(empty_path);
  ASSERT_EQ(empty.errors.size(), 1u);
  EXPECT_EQ(empty.errors[0].line, 1);
  EXPECT_NE(empty.errors[0].reason.find("the file is empty"), std::string::npos);
}

TEST(LoadScenarioFile, LocatesErrorsInABlockStyleFile) {
  const std::string path = std::string(ALOFT_TEST_DATA_DIR) + "/scenarios/bad_misspelt_key.yaml";
  const auto result = load_scenario_file(path);
  ASSERT_EQ(result.errors.size(), 2u) << all_messages(result.errors);
  EXPECT_EQ(
      result.errors[0].to_string(),
      path + ":9: agents[0].cost_radus: unknown key 'cost_radus' (did you mean 'cost_radius'?)");
  EXPECT_EQ(result.errors[1].to_string(), path + ":11: agents[0].prior.sigma: must be > 0, got 0");
}

TEST(LoadScenarioFile, AcceptsEveryShippedScenario) {
  // Every file in the folder, so a world is checked from the day it is added; the named ones
  // must be among them (a glob that found nothing would pass vacuously).
  const std::filesystem::path folder =
      std::filesystem::path(ALOFT_SOURCE_DIR) / "config" / "scenarios";
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  for (const char* expected :
       {"crossroads", "default", "harbour", "large-industrial", "large-port", "large-town"}) {
    EXPECT_TRUE(std::binary_search(names.begin(), names.end(), expected)) << expected;
  }
  for (const std::string& name : names) {
    const auto result = load_scenario_file((folder / (name + ".yaml")).string());
    EXPECT_TRUE(result.scenario) << name << "\n" << all_messages(result.errors);
  }
}

TEST(ParseScenario, RejectsEmptyFiles) {
  expect_only_error("", 1, "", "the file is empty");
  expect_only_error("# only a comment\n\n", 1, "", "the file is empty");
}

TEST(ParseScenario, ReportsTheParsersOwnLine) {
  expect_only_error("aloft_scenario: 1\nname: [a, b\nworld: x\n", 3, "",
                    "invalid YAML: end of sequence flow not found");
  expect_only_error("aloft_scenario: 1\nname: x\n  bad: indent\n", 3, "", "invalid YAML");
}

TEST(ParseScenario, RejectsDeepNestingWithoutExhaustingTheStack) {
  const std::string deep =
      "aloft_scenario: 1\nname: " + std::string(5000, '[') + std::string(5000, ']');
  const auto errors = errors_of(deep);
  ASSERT_EQ(errors.size(), 1u) << all_messages(errors);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_NE(errors[0].reason.find("invalid YAML: nested"), std::string::npos) << errors[0].reason;
}

TEST(ParseScenario, RejectsATopLevelThatIsNotAMap) {
  expect_only_error("- a\n- b\n", 1, "", "the top level must be a map of keys, got a list");
  expect_only_error("\n\njust text\n", 3, "",
                    "the top level must be a map of keys, got 'just text'");
}

TEST(ParseScenario, RejectsMoreThanOneDocument) {
  expect_only_error(kBase + "---\nname: second\n", 22, "",
                    "one YAML document, found a second here");
}

// yaml-cpp 0.7 loops for ever on a ',' outside a flow collection; the loader must not.
TEST(ParseScenario, RejectsAStrayCommaInsteadOfLooping) {
  expect_only_error("# comment\n, a\n", 2, "",
                    "invalid YAML: the parser cannot read past this line");
  expect_only_error("- a\n, b\n", 2, "", "invalid YAML: the parser cannot read past this line");
  // Inside a block map yaml-cpp itself reports it.
  expect_only_error(edited({{"costs: {time_per_s: 0.2}", ", costs: {time_per_s: 0.2}"}}), 7, "",
                    "invalid YAML: end of map not found");
}

TEST(ParseScenario, RejectsAnUnsupportedVersion) {
  expect_only_error(edited({{"aloft_scenario: 1", "aloft_scenario: 2"}}), 1, "aloft_scenario",
                    "unsupported format version 2");
}

TEST(ParseScenario, RejectsUnknownKeysAtEveryLevelWithSuggestions) {
  const auto errors =
      errors_of(edited({{"seed: 7", "sed: 7"},
                        {"max: [200, 200]}", "max: [200, 200], mid: [1, 1]}"},
                        {"speed: 8.0", "sped: 8.0"},
                        {"time_per_s", "time_per_sec"},
                        {"gamma: 0.9", "gama: 0.9"},
                        {"blocks_sight: true", "block_sight: true"},
                        {"reward: 30", "reward: 30, bonus: 1"},
                        {"links:", "lnks:"},
                        {"sigma: 15}, truth: {position: [100, 100]}",
                         "sigma: 15, spread: 1}, truth: {position: [100, 100], speed: 1}"}}));
  EXPECT_EQ(errors.size(), 11u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 3, "sed", "unknown key 'sed' (did you mean 'seed'?)"));
  EXPECT_TRUE(has_located(errors, 5, "world.mid", "unknown key 'mid' (did you mean 'min'?)"));
  EXPECT_TRUE(has_located(errors, 6, "agent.sped", "(did you mean 'speed'?)"));
  EXPECT_TRUE(has_located(errors, 7, "costs.time_per_sec", "(did you mean 'time_per_s'?)"));
  EXPECT_TRUE(has_located(errors, 8, "sensor.gama", "(did you mean 'gamma'?)"));
  EXPECT_TRUE(
      has_located(errors, 10, "obstacles[0].block_sight", "(did you mean 'blocks_sight'?)"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas[0].bonus", "unknown key 'bonus'"));
  EXPECT_TRUE(has_located(errors, 16, "roads.lnks", "(did you mean 'links'?)"));
  EXPECT_TRUE(has_located(errors, 19, "agents[0].prior.spread", "unknown key 'spread'"));
  EXPECT_TRUE(has_located(errors, 19, "agents[0].truth.speed", "unknown key 'speed'"));
  // No suggestion when nothing is within edit distance 2.
  EXPECT_TRUE(std::none_of(errors.begin(), errors.end(), [](const ScenarioError& e) {
    return e.key_path == "finish_areas[0].bonus" &&
           e.reason.find("did you mean") != std::string::npos;
  }));
  // The road agent lost its network with the links, and is told so.
  EXPECT_TRUE(has_located(errors, 18, "agents[0].motion", "(roads.links is empty)"));
}

TEST(ParseScenario, RejectsMissingRequiredKeys) {
  const auto errors = errors_of(edited({{"name: unit", ""},
                                        {"start: [10, 10], ", ""},
                                        {"reward: 30", "rewards: 30"},
                                        {"prior: {mean: [95, 100], sigma: 15}, ", ""},
                                        {"id: t1, kind: target, ", "kind: target, "}}));
  EXPECT_EQ(errors.size(), 6u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 1, "name", "missing required key 'name'"));
  EXPECT_TRUE(has_located(errors, 6, "agent.start", "missing required key 'start'"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas[0].reward", "missing required key 'reward'"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas[0].rewards", "did you mean 'reward'"));
  EXPECT_TRUE(has_located(errors, 18, "agents[0].prior", "missing required key 'prior'"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].id", "missing required key 'id'"));
}

TEST(ParseScenario, RejectsWrongTypes) {
  const auto errors =
      errors_of(edited({{"duration_s: 300", "duration_s: abc"},
                        {"seed: 7", "seed: '7'"},
                        {"start: [10, 10]", "start: 10"},
                        {"camera_range: 60", "camera_range: [60]"},
                        {"epsilon: 0.01", "epsilon: \"0.01\""},
                        {"[80, 90], [50, 90]]", "[80, 90, 1], [50, 90]]"},
                        {"blocks_sight: false", "blocks_sight: maybe"},
                        {"finish_areas:\n  - {min: [170, 170], max: [190, 190], reward: 30}",
                         "finish_areas:\n  {min: [170, 170], max: [190, 190], reward: 30}"},
                        {"kind: danger", "kind: dragon"},
                        {"motion: free", "motion: [free]"}}));
  EXPECT_EQ(errors.size(), 10u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 3, "seed", "expected an integer, got the string '7'"));
  EXPECT_TRUE(has_located(errors, 4, "duration_s", "expected a number, got 'abc'"));
  EXPECT_TRUE(
      has_located(errors, 6, "agent.start", "expected a point [x, y] of 2 numbers, got '10'"));
  EXPECT_TRUE(has_located(errors, 6, "agent.camera_range", "expected a number, got a list"));
  EXPECT_TRUE(has_located(errors, 8, "sensor.epsilon", "got the string '0.01'"));
  EXPECT_TRUE(has_located(errors, 10, "obstacles[0].polygon[2]", "got a list of 3"));
  EXPECT_TRUE(has_located(errors, 11, "obstacles[1].blocks_sight", "expected true or false"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas", "expected a list, got a map"));
  EXPECT_TRUE(
      has_located(errors, 18, "agents[0].kind", "expected 'danger' or 'target', got 'dragon'"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].motion", "expected a string, got a list"));
}

TEST(ParseScenario, RejectsNonFiniteNumbers) {
  const auto errors = errors_of(edited(
      {{"duration_s: 300", "duration_s: .nan"},
       {"speed: 8.0", "speed: .inf"},
       {"[130, 170]]", "[130, -.inf]]"},
       {"truth: {position: [150, 45]}", "truth: {position: [150, 45], velocity: [1e999, 0]}"}}));
  EXPECT_EQ(errors.size(), 4u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 4, "duration_s", "must be a finite number, got nan"));
  EXPECT_TRUE(has_located(errors, 6, "agent.speed", "must be a finite number, got inf"));
  EXPECT_TRUE(has_located(errors, 11, "obstacles[1].polygon", "not finite"));
  EXPECT_TRUE(has_located(errors, 21, "agents[1].truth.velocity", "must be a finite vector"));
}

TEST(ParseScenario, RejectsNonPositiveRadiiSpeedsSigmasDurationsAndRewards) {
  const auto errors = errors_of(edited(
      {{"duration_s: 300", "duration_s: 0"},
       {"camera_range: 60", "camera_range: -60"},
       {"reward: 30", "reward: 0"},
       {"cost_radius: 40", "cost_radius: -1"},
       {"sigma: 15}, truth: {position: [100, 100]}", "sigma: 0}, truth: {position: [100, 100]}"},
       {"max_speed: 2", "max_speed: 0"},
       {"reward: 50", "reward: -5"},
       {"classification_radius: 50", "classification_radius: 0"},
       {"lambda_max: 0.5", "lambda_max: 0"}}));
  EXPECT_EQ(errors.size(), 9u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 4, "duration_s", "must be > 0, got 0"));
  EXPECT_TRUE(has_located(errors, 6, "agent.camera_range", "must be > 0, got -60"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas[0].reward", "must be > 0"));
  EXPECT_TRUE(has_located(errors, 18, "agents[0].cost_radius", "must be > 0, got -1"));
  EXPECT_TRUE(has_located(errors, 19, "agents[0].prior.sigma", "must be > 0, got 0"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].max_speed", "must be > 0"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].reward", "must be > 0, got -5"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].classification_radius", "must be > 0"));
  EXPECT_TRUE(has_located(errors, 21, "agents[1].lambda_max", "must be > 0"));
}

TEST(ParseScenario, RejectsAZeroCMaxButAllowsANegativeOne) {
  expect_only_error(edited({{"c_max: 5", "c_max: 0"}}), 18, "agents[0].c_max", "non-zero");
  EXPECT_TRUE(errors_of(edited({{"c_max: 5", "c_max: -5"}})).empty());
}

TEST(ParseScenario, RejectsSensorProbabilitiesOutsideTheUnitIntervalAndGammaNotAboveBeta) {
  auto errors = errors_of(edited(
      {{"p_max: 1.0", "p_max: 1.5"}, {"epsilon: 0.01", "epsilon: 0"}, {"beta: 0.1", "beta: 1"}}));
  EXPECT_EQ(errors.size(), 3u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 8, "sensor.p_max", "(0, 1]"));
  EXPECT_TRUE(has_located(errors, 8, "sensor.epsilon", "(0, 1)"));
  EXPECT_TRUE(has_located(errors, 8, "sensor.beta", "(0, 1)"));
  expect_only_error(edited({{"gamma: 0.9", "gamma: 0.1"}}), 8, "sensor.gamma",
                    "must be greater than beta (0.1), got 0.1");
}

TEST(ParseScenario, RejectsAWorldWhoseMinIsNotBelowItsMax) {
  // One error only: the points are not all reported against a world the file did not mean.
  expect_only_error(edited({{"max: [200, 200]}", "max: [200, 0]}"}}), 5, "world",
                    "must be below max");
}

TEST(ParseScenario, RejectsSelfIntersectingAndDegeneratePolygons) {
  const auto errors = errors_of(edited(
      {{"[[50, 50], [80, 50], [80, 90], [50, 90]]", "[[50, 50], [80, 90], [80, 50], [50, 80]]"},
       {"[[100, 150], [130, 150], [130, 170]]", "[[100, 150], [110, 150], [120, 150]]"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 10, "obstacles[0].polygon", ""));
  EXPECT_TRUE(has_located(errors, 11, "obstacles[1].polygon", ""));
  expect_only_error(edited({{"[[100, 150], [130, 150], [130, 170]]", "[[100, 150], [130, 150]]"}}),
                    11, "obstacles[1].polygon", "at least 3 vertices");
}

TEST(ParseScenario, RejectsPointsAndAreasOutsideTheWorld) {
  const auto errors =
      errors_of(edited({{"start: [10, 10]", "start: [-5, 10]"},
                        {"[80, 50], [80, 90]", "[250, 50], [80, 90]"},
                        {"max: [190, 190]", "max: [210, 190]"},
                        {"c: [200, 100]", "c: [200, 201]"},
                        {"truth: {position: [100, 100]}", "truth: {position: [100, -1]}"},
                        {"mean: [140, 40]", "mean: [140, 400]"}}));
  EXPECT_EQ(errors.size(), 6u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 6, "agent.start", "outside the world"));
  EXPECT_TRUE(has_located(errors, 10, "obstacles[0].polygon[1]", "point [250, 50] is outside"));
  EXPECT_TRUE(has_located(errors, 13, "finish_areas[0].max", "outside the world"));
  EXPECT_TRUE(has_located(errors, 15, "roads.nodes.c", "outside the world"));
  EXPECT_TRUE(has_located(errors, 19, "agents[0].truth.position", "outside the world"));
  EXPECT_TRUE(has_located(errors, 21, "agents[1].prior.mean", "outside the world"));
}

TEST(ParseScenario, RejectsAStartInsideANoFlyObstacleOnly) {
  expect_only_error(edited({{"start: [10, 10]", "start: [60, 60]"}}), 6, "agent.start",
                    "inside the no-fly obstacle obstacles[0]");
  // An obstacle that only blocks sight may be flown over, so starting inside it is fine.
  EXPECT_TRUE(
      errors_of(edited({{"start: [10, 10]", "start: [60, 60]"},
                        {"no_fly: true, blocks_sight: true", "no_fly: false, blocks_sight: true"}}))
          .empty());
}

TEST(ParseScenario, RejectsAFinishAreaWhoseMinIsNotBelowItsMax) {
  expect_only_error(
      edited({{"min: [170, 170], max: [190, 190]", "min: [170, 190], max: [190, 190]"}}), 13,
      "finish_areas[0]", "must be below max");
}

TEST(ParseScenario, RejectsBadRoadLinks) {
  const auto errors =
      errors_of(edited({{"[[a, b], [b, c], [b, d]]", "[[a, b], [c, c], [b, x], [b, a], [d]]"}}));
  EXPECT_EQ(errors.size(), 4u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 16, "roads.links[1]", "links node 'c' to itself"));
  EXPECT_TRUE(has_located(errors, 16, "roads.links[2][1]", "unknown road node 'x'"));
  EXPECT_TRUE(has_located(errors, 16, "roads.links[3]", "duplicate link between 'b' and 'a'"));
  EXPECT_TRUE(
      has_located(errors, 16, "roads.links[4]", "expected a link [node, node], got a list of 1"));
}

TEST(ParseScenario, RejectsEmptyRoadNodeNamesAndNonScalarKeys) {
  const auto errors = errors_of(
      edited({{"d: [100, 200]}", "d: [100, 200], '': [5, 5]}"}, {"seed: 7", "[seed]: 7"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 3, "", "a key must be a plain name, got a list"));
  EXPECT_TRUE(has_located(errors, 15, "roads.nodes", "a road node name must be a non-empty name"));
}

TEST(ParseScenario, EscapesBytesThatAreNotPrintableUtf8InMessages) {
  const auto errors =
      errors_of(edited({{"seed: 7", "caf\xe9: 7"}, {"duration_s: 300", "caf\xc3\xa9: 1"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 3, "caf\\xe9", "unknown key 'caf\\xe9'"));
  EXPECT_TRUE(has_located(errors, 4, "caf\xc3\xa9", "unknown key 'caf\xc3\xa9'"));
}

TEST(ParseScenario, DetectsDuplicateMapKeysThatYamlWouldMerge) {
  const auto errors = errors_of(
      edited({{"d: [100, 200]}", "d: [100, 200], a: [5, 5]}"}, {"duration_s: 300", "seed: 8"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 4, "seed", "duplicate key 'seed' (first at line 3)"));
  EXPECT_TRUE(has_located(errors, 15, "roads.nodes.a", "duplicate road node name 'a'"));
}

TEST(ParseScenario, RejectsDuplicateAndEmptyIdsAndNames) {
  const auto errors = errors_of(edited({{"name: unit", "name: ''"}, {"id: t1", "id: d1"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 2, "name", "must not be empty"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].id", "duplicate agent id 'd1'"));
  expect_only_error(edited({{"id: t1", "id: \"\""}}), 20, "agents[1].id", "must not be empty");
}

TEST(ParseScenario, RejectsRoadAgentsInAWorldWithoutRoads) {
  expect_only_error(
      edited({{"roads:\n  nodes: {a: [0, 100], b: [100, 100], c: [200, 100], d: [100, 200]}\n"
               "  links: [[a, b], [b, c], [b, d]]",
               "#\n#\n#"}}),
      18, "agents[0].motion", "needs a world with roads");
}

TEST(ParseScenario, RejectsKeysOfTheOtherAgentKind) {
  const auto errors =
      errors_of(edited({{"max_speed: 3, c_max: 5", "max_speed: 3, reward: 5, c_max: 5"},
                        {"max_speed: 2, reward: 50", "max_speed: 2, cost_radius: 9, reward: 50"}}));
  EXPECT_EQ(errors.size(), 2u) << all_messages(errors);
  EXPECT_TRUE(has_located(errors, 18, "agents[0].reward",
                          "'reward' applies to targets only, and agents[0] is a danger"));
  EXPECT_TRUE(has_located(errors, 20, "agents[1].cost_radius",
                          "'cost_radius' applies to dangers only, and agents[1] is a target"));
}

// A polygon of n vertices on a circle of radius 40 m around (100, 100), as YAML.
std::string circle_polygon(int n) {
  std::string text = "[";
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / n;
    text += (i ? ", [" : "[") + std::to_string(100.0 + 40.0 * std::cos(angle)) + ", " +
            std::to_string(100.0 + 40.0 * std::sin(angle)) + "]";
  }
  return text + "]";
}

TEST(ParseScenario, LimitsPolygonSizesSoHostileFilesStayCheap) {
  const int most = static_cast<int>(limits::kMaxPolygonVertices);
  expect_only_error(
      edited({{"[[100, 150], [130, 150], [130, 170]]", circle_polygon(most + 1)}}), 11,
      "obstacles[1].polygon",
      "at most " + std::to_string(most) + " vertices, got " + std::to_string(most + 1));
  // 4 + `most` vertices before the aliases; the alias that passes the total is reported, once.
  std::string text =
      edited({{"[[100, 150], [130, 150], [130, 170]]", "&big " + circle_polygon(most)}});
  const std::string more_obstacles = "finish_areas:";
  std::string aliases;
  for (int i = 0; i < 25; ++i) aliases += "  - {polygon: *big, no_fly: false}\n";
  text.replace(text.find(more_obstacles), 0, aliases);
  const auto errors = errors_of(text);
  ASSERT_EQ(errors.size(), 1u) << all_messages(errors);
  const std::size_t first_past = (limits::kMaxTotalVertices - 4) / limits::kMaxPolygonVertices + 1;
  EXPECT_EQ(errors[0].key_path, "obstacles[" + std::to_string(first_past) + "].polygon");
  EXPECT_NE(errors[0].reason.find("more than " + std::to_string(limits::kMaxTotalVertices) +
                                  " vertices in all"),
            std::string::npos);
}

TEST(ParseScenario, ReportsAllErrorsOfAFileInLineOrder) {
  const auto errors = errors_of(edited(
      {{"gamma: 0.9", "gamma: 0.05"},
       {"name: unit", "name: [unit]"},
       {"sigma: 15}, truth: {position: [150, 45]}", "sigma: -3}, truth: {position: [150, 45]}"}}));
  ASSERT_EQ(errors.size(), 3u) << all_messages(errors);
  EXPECT_EQ(errors[0].line, 2);
  EXPECT_EQ(errors[1].line, 8);
  EXPECT_EQ(errors[2].line, 21);
}

}  // namespace
}  // namespace aloft
