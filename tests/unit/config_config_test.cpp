// Tests of lib/config: config/default.yaml against the struct's defaults, located errors of every
// kind, --set overrides, the listing, the YAML round trip and robustness against mutated files.
#include "aloft/config/config.hpp"
#include "aloft/core/random.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace aloft {
namespace {

const std::string kDefaultFile = std::string(ALOFT_SOURCE_DIR) + "/config/default.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> messages(const ConfigResult& result) {
  std::vector<std::string> out;
  for (const ConfigError& error : result.errors) out.push_back(error.to_string());
  return out;
}

// The one error of parsing `text`, which must have exactly one.
ConfigError only_error(const std::string& text) {
  const ConfigResult result = parse_config(text, "t.yaml");
  EXPECT_FALSE(result.config.has_value());
  EXPECT_EQ(result.errors.size(), 1u) << ::testing::PrintToString(messages(result));
  return result.errors.empty() ? ConfigError{} : result.errors.front();
}

std::string value_of(const AloftConfig& config, const std::string& key) {
  for (const ConfigEntry& entry : list_config(config))
    if (entry.key == key) return entry.value;
  ADD_FAILURE() << "no key " << key;
  return {};
}

TEST(ConfigDefaults, DefaultFileParsesToExactlyTheStructDefaults) {
  const ConfigResult result = load_config_file(kDefaultFile);
  ASSERT_TRUE(result.config.has_value()) << ::testing::PrintToString(messages(result));
  const auto expected = list_config(AloftConfig{});
  const auto actual = list_config(*result.config);
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i) {
    EXPECT_EQ(actual[i].key, expected[i].key);
    EXPECT_EQ(actual[i].value, expected[i].value) << actual[i].key;
  }
  EXPECT_TRUE(*result.config == AloftConfig{});
}

TEST(ConfigDefaults, DefaultFileSetsEveryKeyExplicitly) {
  // The file documents every key, so it must name them all: the listing of what it sets, with
  // each key's indentation, is the table's.
  const std::string text = read_text(kDefaultFile);
  for (const ConfigKeyInfo& key : config_keys()) {
    const std::size_t depth =
        static_cast<std::size_t>(std::count(key.key.begin(), key.key.end(), '.'));
    const std::string leaf = key.key.substr(key.key.find_last_of('.') + 1);
    std::string line_start = "\n";
    line_start.append(2 * depth, ' ').append(leaf).append(":");
    EXPECT_NE(text.find(line_start), std::string::npos) << key.key;
  }
}

TEST(ConfigDefaults, ReadmeHasARowForEveryKey) {
  // A row starts "| `key` |", the key without its group (channels keep "channels.").
  const std::string text = read_text(std::string(ALOFT_SOURCE_DIR) + "/config/README.md");
  for (const ConfigKeyInfo& key : config_keys()) {
    const std::string row = "| `" + key.key.substr(key.key.find('.') + 1) + "` |";
    EXPECT_NE(text.find(row), std::string::npos) << key.key;
  }
}

TEST(ConfigDefaults, TheDefaultIsTheComputeAwarePlannerFromItsFloor) {
  const AloftConfig config;
  EXPECT_TRUE(config.planner.compute_aware);
  EXPECT_EQ(config.planner.depth, 1);
  EXPECT_EQ(config.planner.n_pg, 10);
  EXPECT_EQ(config.planner.n_obs, 1);
  EXPECT_EQ(config.planner.n_pfs, 1);
  EXPECT_EQ(config.planner.n_pps, 1);
  EXPECT_EQ(config.simulated_dynamics.sd, SimulatedDynamicsMode::counted);
}

TEST(ConfigDefaults, PaperYamlIsThePapersFixedPlanner) {
  const ConfigResult result =
      load_config_file(std::string(ALOFT_SOURCE_DIR) + "/config/paper.yaml");
  ASSERT_TRUE(result.config) << (result.errors.empty() ? "" : result.errors[0].to_string());
  EXPECT_TRUE(*result.config == paper_config());
  // paper.yaml and default.yaml differ in the planner's floor and nothing else.
  AloftConfig paper = *result.config;
  paper.planner = compute_aware_planner();
  EXPECT_TRUE(paper == AloftConfig{});
}

TEST(ConfigDefaults, TableOneValues) {
  const AloftConfig config = paper_config();
  EXPECT_FALSE(config.planner.compute_aware);
  EXPECT_EQ(config.planner.n_pg, 7);
  EXPECT_EQ(config.planner.depth, 1);
  EXPECT_EQ(config.planner.n_obs, 8);
  EXPECT_EQ(config.planner.replan_period_s, 2.0);
  EXPECT_EQ(config.planner.n_pfs, 5);
  EXPECT_EQ(config.planner.n_pps, 5);
  EXPECT_EQ(config.simulated_dynamics.sd, SimulatedDynamicsMode::counted);
  EXPECT_EQ(config.daemon.channels.score, "ALOFT_SCORE");
}

TEST(ConfigDefaults, StructsHaveNoFieldsTheTableMisses) {
  // A tripwire: a field added to one of these structs changes its size, and needs a key in
  // lib/config/config.cpp's table, a line in config/default.yaml and a row in config/README.md.
  EXPECT_EQ(sizeof(PlannerParameters), 168u)
      << "PlannerParameters changed: give the new field a key";
  EXPECT_EQ(sizeof(FilterOptions), 24u) << "FilterOptions changed: give the new field a key";
  EXPECT_EQ(config_keys().size(), 60u);
}

TEST(ConfigParse, EmptyAndCommentOnlyFilesGiveTheDefaults) {
  for (const std::string text : {"", "# nothing\n", "\n\n"}) {
    const ConfigResult result = parse_config(text, "e.yaml");
    ASSERT_TRUE(result.config.has_value()) << text;
    EXPECT_TRUE(*result.config == AloftConfig{});
  }
}

TEST(ConfigParse, GivenKeysChangeOnlyThemselves) {
  const ConfigResult result = parse_config(
      "planner:\n  n_obs: 3\n  prune_rule: literal\nsimulated_dynamics:\n  sd: measured\n"
      "daemon:\n  lcm_url: \"udpm://239.255.76.67:7700?ttl=0\"\n  channels: {plan: MY_PLAN}\n",
      "p.yaml");
  ASSERT_TRUE(result.config.has_value()) << ::testing::PrintToString(messages(result));
  const AloftConfig& c = *result.config;
  EXPECT_EQ(c.planner.n_obs, 3);
  EXPECT_EQ(c.planner.prune_rule, PruneRule::literal);
  EXPECT_EQ(c.simulated_dynamics.sd, SimulatedDynamicsMode::measured);
  EXPECT_EQ(c.daemon.lcm_url, "udpm://239.255.76.67:7700?ttl=0");
  EXPECT_EQ(c.daemon.channels.plan, "MY_PLAN");
  EXPECT_EQ(c.daemon.channels.status, "ALOFT_STATUS");
  EXPECT_EQ(c.planner.n_pg, AloftConfig{}.planner.n_pg);  // untouched
  EXPECT_EQ(c.filter.particles, 500u);
}

TEST(ConfigPlannerKind, NamesAPlannerOfTheRegistry) {
  EXPECT_EQ(AloftConfig{}.planner_kind, "aloft");
  for (const std::string name : {"aloft", "greedy", "oracle"}) {
    const ConfigResult file = parse_config("planner:\n  kind: " + name + "\n", "k.yaml");
    ASSERT_TRUE(file.config.has_value()) << name;
    EXPECT_EQ(file.config->planner_kind, name);
    EXPECT_EQ(value_of(*file.config, "planner.kind"), name);
    const ConfigResult set = apply_overrides(AloftConfig{}, {"kind=" + name});
    ASSERT_TRUE(set.config.has_value()) << name;
    EXPECT_EQ(set.config->planner_kind, name);
  }
  const ConfigKeyInfo info = config_keys().front();
  EXPECT_EQ(info.key, "planner.kind");
  EXPECT_EQ(info.type, "aloft | greedy | oracle");
}

TEST(ConfigPlannerKind, RefusesANameTheRegistryDoesNotKnow) {
  EXPECT_EQ(only_error("planner:\n  kind: paper\n").to_string(),
            "t.yaml:2: planner.kind: expected one of aloft | greedy | oracle, got 'paper'");
  EXPECT_EQ(only_error("planner:\n  kind: \"greedy\"\n").reason,
            "expected one of aloft | greedy | oracle, got the string 'greedy'");
  const ConfigResult set = apply_overrides(AloftConfig{}, {"planner.kind=Greedy"});
  ASSERT_EQ(set.errors.size(), 1u);
  EXPECT_EQ(set.errors[0].to_string(),
            "--set planner.kind=Greedy: planner.kind: expected one of aloft | greedy | oracle, got "
            "'Greedy'");
  AloftConfig config;
  config.planner_kind = "bogus";
  const auto errors = validate_config(config);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].to_string(),
            "planner.kind: expected one of aloft | greedy | oracle, got 'bogus'");
}

TEST(ConfigErrors, UnknownKeyWithSuggestionAndLine) {
  const ConfigError e = only_error("planner:\n  n_pg: 7\n  n_ob: 3\n");
  EXPECT_EQ(e.to_string(), "t.yaml:3: planner.n_ob: unknown key 'n_ob' (did you mean 'n_obs'?)");
}

TEST(ConfigErrors, KeyInTheWrongGroupNamesWhereItBelongs) {
  const ConfigError e = only_error("filter:\n  particles: 10\nn_obs: 3\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.key_path, "n_obs");
  EXPECT_EQ(e.reason, "unknown key 'n_obs' in the top level (did you mean 'planner.n_obs'?)");
}

TEST(ConfigErrors, UnknownGroup) {
  const ConfigError e = only_error("\n\nplaner:\n  depth: 2\n");
  EXPECT_EQ(e.to_string(), "t.yaml:3: planer: unknown key 'planer' (did you mean 'planner'?)");
}

TEST(ConfigErrors, WrongTypes) {
  EXPECT_EQ(only_error("planner:\n  depth: abc\n").to_string(),
            "t.yaml:2: planner.depth: expected an integer, got 'abc'");
  EXPECT_EQ(only_error("planner:\n  depth: 1.5\n").reason, "expected an integer, got '1.5'");
  EXPECT_EQ(only_error("planner:\n  depth: \"2\"\n").reason,
            "expected an integer, got the string '2'");
  EXPECT_EQ(only_error("planner:\n  tau_plan_s: fast\n").reason, "expected a number, got 'fast'");
  EXPECT_EQ(only_error("filter:\n  regularise: yes\n").reason, "expected true or false, got 'yes'");
  EXPECT_EQ(only_error("simulated_dynamics:\n  sd: yes\n").to_string(),
            "t.yaml:2: simulated_dynamics.sd: expected one of off | counted | measured, got 'yes'");
  EXPECT_EQ(only_error("planner:\n  n_pg: [1, 2]\n").reason, "expected an integer, got a list");
  EXPECT_EQ(only_error("planner: 3\n").to_string(),
            "t.yaml:1: planner: expected a map of keys (kind, n_pg, depth, n_obs, replan_period_s, "
            "n_pfs, n_pps, tau_plan_s, hill_climb_restarts, diversity_penalty, diversity_radius_m, "
            "prune_alpha, prune_rule, safety_margin_m, classify_duration_s, "
            "anticipate_deliberation, compute_aware, max_depth, max_n_obs, max_n_pfs, min_n_pg, "
            "deliberation_budget_s, hover_price_per_s, flying_price_per_s, value_change_prior, "
            "replan_worth, max_skipped_replans, reuse_plan, one_point_per_finish_area), got '3'");
  EXPECT_EQ(only_error("- 1\n").reason,
            "the top level must be a map of groups (planner:, filter:, ...)");
}

TEST(ConfigErrors, EmptyValueIsNotTheDefault) {
  const ConfigError e = only_error("daemon:\n  plan_stale_s:\n  executor_rate_hz: 20\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.key_path, "daemon.plan_stale_s");
  EXPECT_EQ(e.reason, "has no value; leave the key out to keep its default");
}

TEST(ConfigErrors, NonFiniteAndOutOfRange) {
  EXPECT_EQ(only_error("planner:\n  replan_period_s: .inf\n").to_string(),
            "t.yaml:2: planner.replan_period_s: must be finite, got .inf");
  EXPECT_EQ(only_error("planner:\n  replan_period_s: .nan\n").reason, "must be finite, got .nan");
  EXPECT_EQ(only_error("planner:\n  replan_period_s: 1e999\n").reason,
            "out of the range of a double, got '1e999'");
  EXPECT_EQ(only_error("planner:\n  replan_period_s: 0\n").reason,
            "must be > 0 and <= 3600, got 0");
  EXPECT_EQ(only_error("planner:\n  n_pg: 0\n").reason, "must be 1 to 1000, got 0");
  EXPECT_EQ(only_error("planner:\n  depth: 0\n").reason, "must be 1 to 20, got 0");
  EXPECT_EQ(only_error("planner:\n  n_obs: -1\n").reason, "must be 1 to 10000, got -1");
  EXPECT_EQ(only_error("planner:\n  n_pfs: 0\n").reason, "must be 1 to 10000, got 0");
  EXPECT_EQ(only_error("planner:\n  n_pps: 0\n").reason, "must be 1 to 10000, got 0");
  EXPECT_EQ(only_error("filter:\n  resample_fraction: 0\n").reason, "must be > 0 and <= 1, got 0");
  EXPECT_EQ(only_error("filter:\n  resample_fraction: 1.01\n").reason,
            "must be > 0 and <= 1, got 1.01");
  EXPECT_EQ(only_error("filter:\n  particles: 99999999999999999999\n").reason,
            "expected an integer, got '99999999999999999999'");
  EXPECT_EQ(only_error("daemon:\n  channels:\n    plan: \"\"\n").to_string(),
            "t.yaml:3: daemon.channels.plan: must not be empty");
  EXPECT_EQ(only_error("daemon:\n  lcm_url: \"a b\"\n").reason,
            "must be printable ASCII without spaces, got 'a b'");
  // The bounds themselves are allowed.
  const ConfigResult edge =
      parse_config("filter:\n  resample_fraction: 1\n  max_prior_redraws: 0\n", "t");
  ASSERT_TRUE(edge.config.has_value());
  EXPECT_EQ(edge.config->filter.resample_fraction, 1.0);
  EXPECT_EQ(edge.config->filter.max_prior_redraws, 0);
}

TEST(ConfigErrors, AbsurdFiniteValuesAreRefusedWithTheirLimit) {
  // estimator_rate_hz = 1e20 was finite and > 0, and spun aloftd's SCHED_FIFO estimator for ever
  // (issue 15): every number has an upper bound now (docs/limits.md).
  EXPECT_EQ(only_error("daemon:\n  estimator_rate_hz: 1e20\n").to_string(),
            "t.yaml:2: daemon.estimator_rate_hz: must be >= 0.1 and <= 1000, got 1e+20");
  EXPECT_EQ(only_error("daemon:\n  executor_rate_hz: 0.01\n").reason,
            "must be >= 0.1 and <= 50, got 0.01");
  // Above 50 Hz the vehicle would take aloftd's own commands for a flood (command_intake.hpp).
  EXPECT_EQ(only_error("daemon:\n  executor_rate_hz: 100\n").reason,
            "must be >= 0.1 and <= 50, got 100");
  EXPECT_EQ(only_error("daemon:\n  planner_deadline_s: 1e300\n").reason,
            "must be > 0 and <= 2, got 1e+300");
  EXPECT_EQ(only_error("daemon:\n  plan_stale_s: 1e6\n").reason,
            "must be > 0 and <= 3600, got 1e+06");
  EXPECT_EQ(only_error("filter:\n  particles: 5001\n").reason, "must be 1 to 5000, got 5001");
  EXPECT_EQ(only_error("simulated_dynamics:\n  cost_scale: 1e300\n").reason,
            "must be >= 0 and <= 1e+06, got 1e+300");
  EXPECT_EQ(only_error("planner:\n  safety_margin_m: 1e12\n").reason,
            "must be >= 0 and <= 1e+05, got 1e+12");
  // The limits themselves are allowed.
  const ConfigResult edge = parse_config(
      "daemon:\n  estimator_rate_hz: 1000\n  executor_rate_hz: 0.1\n"
      "  planner_deadline_s: 2\nfilter:\n  particles: 5000\n",
      "t");
  ASSERT_TRUE(edge.config.has_value());
  EXPECT_EQ(edge.config->daemon.estimator_rate_hz, 1000.0);
}

TEST(ConfigOverrides, AbsurdFiniteValuesAreRefusedWithTheirLimit) {
  const ConfigResult result = apply_overrides(AloftConfig{}, {"estimator_rate_hz=1e20"});
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].to_string(),
            "--set estimator_rate_hz=1e20: daemon.estimator_rate_hz: must be >= 0.1 and <= 1000, "
            "got 1e+20");
  EXPECT_FALSE(result.config.has_value());
}

TEST(ConfigErrors, DuplicateKey) {
  EXPECT_EQ(only_error("planner:\n  depth: 1\n  depth: 2\n").to_string(),
            "t.yaml:3: planner.depth: duplicate key 'depth' (first at line 2)");
}

TEST(ConfigErrors, InvalidYamlAndSecondDocument) {
  const ConfigError bad = only_error("planner:\n  depth: [1,\n");
  EXPECT_GT(bad.line, 0);
  EXPECT_EQ(bad.reason.rfind("invalid YAML: ", 0), 0u) << bad.reason;
  const ConfigError two = only_error("planner:\n  depth: 1\n---\nfilter:\n  particles: 3\n");
  EXPECT_EQ(two.line, 3);
  EXPECT_NE(two.reason.find("one YAML document"), std::string::npos);
}

TEST(ConfigErrors, AllErrorsReportedInLineOrder) {
  const ConfigResult result = parse_config(
      "planner:\n  depth: 0\n  n_obs: x\nfilter:\n  particles: 0\n  regularize: true\n"
      "daemon:\n  channels:\n    bogus: X\n",
      "all.yaml");
  ASSERT_FALSE(result.config.has_value());
  EXPECT_EQ(
      messages(result),
      (std::vector<std::string>{
          "all.yaml:2: planner.depth: must be 1 to 20, got 0",
          "all.yaml:3: planner.n_obs: expected an integer, got 'x'",
          "all.yaml:5: filter.particles: must be 1 to 5000, got 0",
          "all.yaml:6: filter.regularize: unknown key 'regularize' (did you mean 'regularise'?)",
          "all.yaml:9: daemon.channels.bogus: unknown key 'bogus'; known here: mission, "
          "vehicle_state, detections, classification, command, belief, plan, status, score, "
          "mavlink_status"}));
}

TEST(ConfigErrors, FileErrorsNameTheFile) {
  const std::string path = std::string(ALOFT_TEST_DATA_DIR) + "/config/two_mistakes.yaml";
  const ConfigResult result = load_config_file(path);
  EXPECT_EQ(
      messages(result),
      (std::vector<std::string>{
          path + ":3: planner.n_obs: must be 1 to 10000, got 0",
          path +
              ":5: simulated_dynamics.sd: expected one of off | counted | measured, got 'yes'"}));
}

TEST(ConfigErrors, MissingFileAndDirectory) {
  const ConfigResult missing = load_config_file("/nonexistent/aloft.yaml");
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_EQ(missing.errors[0].to_string(), "/nonexistent/aloft.yaml: cannot open: no such file");
  const ConfigResult directory = load_config_file(ALOFT_SOURCE_DIR);
  ASSERT_EQ(directory.errors.size(), 1u);
  EXPECT_EQ(directory.errors[0].reason, "cannot read: is a directory");
}

TEST(ConfigOverrides, ShortAndLongKeys) {
  const ConfigResult result =
      apply_overrides(AloftConfig{}, {"n_obs=3", "planner.depth=2", "sd=off", "channels.plan=P2",
                                      "lcm_url=udpm://239.255.76.67:7701?ttl=0", "regularise=false",
                                      "utility_evaluation_cost_s=2.5e-5", "prune_rule=literal"});
  ASSERT_TRUE(result.config.has_value()) << ::testing::PrintToString(messages(result));
  const AloftConfig& c = *result.config;
  EXPECT_EQ(c.planner.n_obs, 3);
  EXPECT_EQ(c.planner.depth, 2);
  EXPECT_EQ(c.simulated_dynamics.sd, SimulatedDynamicsMode::off);
  EXPECT_EQ(c.daemon.channels.plan, "P2");
  EXPECT_EQ(c.daemon.lcm_url, "udpm://239.255.76.67:7701?ttl=0");  // '=' after the first is kept
  EXPECT_FALSE(c.filter.regularise);
  EXPECT_EQ(c.simulated_dynamics.utility_evaluation_cost_s, 2.5e-5);
  EXPECT_EQ(c.planner.prune_rule, PruneRule::literal);
  EXPECT_EQ(c.planner.n_pg, AloftConfig{}.planner.n_pg);  // untouched
}

TEST(ConfigOverrides, LaterOverrideWinsAndBaseIsKept) {
  AloftConfig base;
  base.planner.n_pg = 12;
  const ConfigResult result = apply_overrides(base, {"depth=2", "depth=3"});
  ASSERT_TRUE(result.config.has_value());
  EXPECT_EQ(result.config->planner.depth, 3);
  EXPECT_EQ(result.config->planner.n_pg, 12);
}

TEST(ConfigOverrides, BadValuesNameTheOverride) {
  const ConfigResult result =
      apply_overrides(AloftConfig{}, {"depth=abc", "n_ob=3", "resample_fraction=0", "sd=yes",
                                      "depth", "=3", "channels=X", "n_pfs="});
  ASSERT_FALSE(result.config.has_value());
  EXPECT_EQ(messages(result),
            (std::vector<std::string>{
                "--set depth=abc: planner.depth: expected an integer, got 'abc'",
                "--set n_ob=3: unknown key 'n_ob' (did you mean 'n_obs'?)",
                "--set resample_fraction=0: filter.resample_fraction: must be > 0 and <= 1, got 0",
                "--set sd=yes: simulated_dynamics.sd: expected one of off | counted | measured, "
                "got 'yes'",
                "--set depth: expected KEY=VALUE", "--set =3: expected KEY=VALUE",
                "--set channels=X: 'channels' is a group of keys, not a key; give one of its keys",
                "--set n_pfs=: planner.n_pfs: expected an integer, got ''"}));
}

TEST(ConfigOverrides, UnknownLongKeySuggestsTheFullPath) {
  const ConfigResult result = apply_overrides(AloftConfig{}, {"planner.n_obz=3"});
  ASSERT_EQ(result.errors.size(), 1u);
  EXPECT_EQ(result.errors[0].reason, "unknown key 'planner.n_obz' (did you mean 'planner.n_obs'?)");
}

TEST(ConfigOverrides, ResolveKeyAmbiguityAndExactMatch) {
  const std::vector<std::string> candidates = {"a.rate_hz", "b.rate_hz", "b.c.depth", "rate_hz.x"};
  std::string reason;
  EXPECT_FALSE(resolve_config_key("rate_hz", candidates, reason).has_value());
  EXPECT_EQ(reason, "ambiguous key 'rate_hz': give one of a.rate_hz, b.rate_hz");
  EXPECT_EQ(resolve_config_key("b.rate_hz", candidates, reason).value_or(""), "b.rate_hz");
  EXPECT_EQ(resolve_config_key("depth", candidates, reason).value_or(""), "b.c.depth");
  EXPECT_EQ(resolve_config_key("c.depth", candidates, reason).value_or(""), "b.c.depth");
  // A tail must start at a dot: "ate_hz" is no key.
  EXPECT_FALSE(resolve_config_key("ate_hz", candidates, reason).has_value());
  EXPECT_EQ(reason, "unknown key 'ate_hz' (did you mean 'rate_hz'?)");
}

TEST(ConfigOverrides, EveryShortNameOfTheTableIsUnambiguous) {
  std::vector<std::string> paths;
  for (const ConfigKeyInfo& key : config_keys()) paths.push_back(key.key);
  for (const std::string& path : paths) {
    const std::string leaf = path.substr(path.find_last_of('.') + 1);
    std::string reason;
    EXPECT_EQ(resolve_config_key(leaf, paths, reason).value_or(reason), path);
  }
}

TEST(ConfigListing, StableOrderAndValues) {
  AloftConfig config;
  config.planner.replan_period_s = 0.1;
  config.simulated_dynamics.sd = SimulatedDynamicsMode::measured;
  const auto entries = list_config(config);
  ASSERT_EQ(entries.size(), config_keys().size());
  EXPECT_EQ(entries.front().key, "planner.kind");
  EXPECT_EQ(entries.back().key, "daemon.channels.mavlink_status");
  EXPECT_EQ(value_of(config, "planner.replan_period_s"), "0.1");
  EXPECT_EQ(value_of(config, "simulated_dynamics.sd"), "measured");
  EXPECT_EQ(value_of(config, "simulated_dynamics.utility_evaluation_cost_s"), "0.0001149");
  EXPECT_EQ(value_of(config, "daemon.lcm_url"), "");
  std::set<std::string> unique;
  for (const auto& entry : entries) unique.insert(entry.key);
  EXPECT_EQ(unique.size(), entries.size());
}

TEST(ConfigValidate, CatchesValuesSetInCode) {
  AloftConfig config;
  EXPECT_TRUE(validate_config(config).empty());
  config.planner.depth = 0;
  config.filter.resample_fraction = std::numeric_limits<double>::quiet_NaN();
  config.daemon.channels.belief = "";
  const auto errors = validate_config(config);
  ASSERT_EQ(errors.size(), 3u);
  EXPECT_EQ(errors[0].to_string(), "planner.depth: must be 1 to 20, got 0");
  EXPECT_EQ(errors[1].key_path, "filter.resample_fraction");
  EXPECT_EQ(errors[1].reason, "must be finite, got .nan");
  EXPECT_EQ(errors[2].key_path, "daemon.channels.belief");
}

TEST(ConfigRoundTrip, ToYamlParsesBackToTheSameConfig) {
  AloftConfig config;
  EXPECT_TRUE(*parse_config(config_to_yaml(config), "rt").config == config);
  config.planner.n_pg = 13;
  config.planner.replan_period_s = 0.1 + 0.2;  // not a short decimal
  config.planner.diversity_penalty = 1e-300;
  config.planner.prune_rule = PruneRule::literal;
  config.filter.particles = 5000;
  config.filter.regularise = false;
  config.simulated_dynamics.sd = SimulatedDynamicsMode::off;
  config.simulated_dynamics.simulation_step_cost_s = 3.0e-7;
  config.execution.camera_directions = 72;
  config.daemon.lcm_url = "udpm://239.255.76.67:7667?ttl=0#\"q\"\\";
  config.daemon.channels.command = "true";  // a string that looks like a boolean
  config.daemon.channels.status = "12";     // and one that looks like a number
  const std::string yaml = config_to_yaml(config);
  const ConfigResult back = parse_config(yaml, "rt");
  ASSERT_TRUE(back.config.has_value()) << yaml << ::testing::PrintToString(messages(back));
  EXPECT_TRUE(*back.config == config) << yaml;
  EXPECT_EQ(back.config->planner.replan_period_s, 0.1 + 0.2);
  EXPECT_EQ(back.config->daemon.lcm_url, config.daemon.lcm_url);
  EXPECT_FALSE(*back.config == AloftConfig{});
}

TEST(ConfigRoundTrip, EveryKeyRoundTripsAChangedValue) {
  // Change each key alone through an override, then write and read back: each must survive, and
  // the change must show in the comparison (so no key is left out of operator==).
  const std::vector<std::pair<std::string, std::string>> changes = {
      {"n_pg", "9"},
      {"hill_climb_restarts", "3"},
      {"diversity_radius_m", "12.5"},
      {"prune_alpha", "1.25"},
      {"safety_margin_m", "0"},
      {"classify_duration_s", "0.5"},
      {"max_prior_redraws", "4"},
      {"plan_while_flying", "true"},
      {"arrival_tolerance_m", "0.25"},
      {"continue_sequence", "true"},
      {"estimator_rate_hz", "5"},
      {"executor_rate_hz", "50"},
      {"planner_deadline_s", "0.2"},
      {"vehicle_stale_s", "1"},
      {"plan_stale_s", "9"},
      {"hover_while_planning", "true"},
      {"mission", "M"},
      {"vehicle_state", "V"},
      {"detections", "D"},
      {"classification", "C"},
      {"belief", "B"},
      {"score", "S"},
      {"tau_plan_s", "0.5"},
      {"n_pps", "4"}};
  for (const auto& [key, value] : changes) {
    const ConfigResult changed = apply_overrides(AloftConfig{}, {key + "=" + value});
    ASSERT_TRUE(changed.config.has_value()) << key;
    EXPECT_FALSE(*changed.config == AloftConfig{}) << key;
    const ConfigResult back = parse_config(config_to_yaml(*changed.config), "rt");
    ASSERT_TRUE(back.config.has_value()) << key;
    EXPECT_TRUE(*back.config == *changed.config) << key;
  }
}

TEST(ConfigRobustness, MutantsOfTheDefaultFileNeverThrow) {
  const std::string original = read_text(kDefaultFile);
  ASSERT_FALSE(original.empty());
  static constexpr char kAlphabet[] = " \n\t:-[]{},#&*!|>'\"%@`?0123456789.eE+abcxyz\\\x01\xff";
  Rng rng(20240611);
  int parsed = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string text = original;
    const std::uint64_t edits = 1 + rng.below(5);
    for (std::uint64_t k = 0; k < edits && !text.empty(); ++k) {
      const std::size_t at = rng.below(text.size());
      const char c = kAlphabet[rng.below(sizeof kAlphabet - 1)];
      switch (rng.below(4)) {
        case 0: text[at] = c; break;
        case 1: text.insert(at, 1, c); break;
        case 2: text.erase(at, 1 + rng.below(20)); break;
        default:  // duplicate a stretch, which makes duplicate keys and odd nesting
          text.insert(at, text.substr(at, 1 + rng.below(60)));
      }
    }
    ConfigResult result;
    ASSERT_NO_THROW(result = parse_config(text, "m.yaml")) << text;
    EXPECT_NE(result.config.has_value(), !result.errors.empty());
    for (const ConfigError& error : result.errors) {
      EXPECT_EQ(error.file, "m.yaml");
      EXPECT_GE(error.line, 0);
      EXPECT_FALSE(error.reason.empty());
      for (const char ch : error.to_string()) ASSERT_GE(static_cast<unsigned char>(ch), 0x20);
    }
    if (result.config) {
      ++parsed;
      EXPECT_TRUE(validate_config(*result.config).empty()) << text;
    }
  }
  // Many mutants hit only comments and stay valid; most do not.
  EXPECT_GT(parsed, 100);
  EXPECT_LT(parsed, 2900);
}

TEST(ConfigExecutor, ExecutorOptionsComeFromTheExecutionAndPlannerGroups) {
  const ConfigResult result = apply_overrides(
      AloftConfig{}, {"replan_period_s=3.5", "classify_duration_s=2", "arrival_tolerance_m=0.25",
                      "camera_directions=72", "continue_sequence=true"});
  ASSERT_TRUE(result.config);
  const ExecutorOptions options = executor_options(*result.config);
  EXPECT_EQ(options.replan_period_s, 3.5);
  EXPECT_EQ(options.classify_duration_s, 2.0);
  EXPECT_EQ(options.arrival_tolerance_m, 0.25);
  EXPECT_EQ(options.camera_candidates, 72);
  EXPECT_TRUE(options.continue_sequence);
  // The defaults agree with the executor's own.
  const ExecutorOptions defaults = executor_options(AloftConfig{});
  EXPECT_EQ(defaults.arrival_tolerance_m, ExecutorOptions{}.arrival_tolerance_m);
  EXPECT_EQ(defaults.camera_candidates, ExecutorOptions{}.camera_candidates);
  EXPECT_EQ(defaults.continue_sequence, ExecutorOptions{}.continue_sequence);
}

}  // namespace
}  // namespace aloft
