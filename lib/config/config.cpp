// The configuration's keys, their YAML reader, the `--set` overrides and the writers. One table
// (key_table, a keyed_config::KeyTable) names every key once, with its type, its constraint and
// where it lives in AloftConfig; the reader, the overrides, the listing, the YAML writer and
// validate_config are all walks of that table, so a key cannot be known to one and missing from
// another.
#include "aloft/config/config.hpp"

#include "aloft/core/keyed_config.hpp"
#include "aloft/core/yaml_reading.hpp"
#include "aloft/planning/planner_registry.hpp"

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace aloft {
namespace {

using keyed_config::above_to;
using keyed_config::between;
using keyed_config::Bound;
using keyed_config::printable;
using keyed_config::Range;
using keyed_config::Reason;
using KeyTable = keyed_config::KeyTable<AloftConfig>;
using KeySpec = KeyTable::Key;

// The configuration's limits (docs/limits.md): each is far beyond any useful value, and keeps a
// typo, or a hostile --set, from asking for a search, an allocation or a loop that never ends.
// A finite number is not enough: estimator_rate_hz = 1e20 made the estimator's SCHED_FIFO loop
// spin for ever, deaf to SIGTERM.
constexpr std::int64_t kMaxParticles =
    5000;  // per agent: × limits::kMaxAgents at a mission's start
constexpr std::int64_t kMaxPlannerParticles = 10000;  // N_pfs, N_pps per simulation step
constexpr double kMinLoopRate_hz = 0.1;
constexpr double kMaxLoopRate_hz = 1000.0;
// A replanning holds the planner thread for its deadline, and aloftd's watchdog wants a beat of
// every thread within half its 5 s interval.
constexpr double kMaxPlannerDeadline_s = 2.0;
constexpr double kMaxPeriod_s = 3600.0;  // every other duration: periods, budgets, staleness
constexpr double kMaxDistance_m = 1e5;   // the largest world's span (limits::kMaxWorldSpan_m)
constexpr double kMaxFactor = 1e6;       // prices, penalties, scales
constexpr double kMaxUnitCost_s = 1e3;   // a counted operation's modelled cost

KeyTable build_key_table() {
  KeyTable keys("planner:, filter:, ...");
#define ALOFT_FIELD(expr) \
  [](auto& c) -> auto& { return c.expr; }
  // planner: which planner flies (AloftConfig::planner_kind, the planner registry's names), then
  // PlannerParameters (docs/model.md §5–7, §10; Table 1).
  keys.named("planner.kind", ALOFT_FIELD(planner_kind), planner_names());
  keys.integer("planner.n_pg", ALOFT_FIELD(planner.n_pg), 1, 1000);
  keys.integer("planner.depth", ALOFT_FIELD(planner.depth), 1, 20);
  keys.integer("planner.n_obs", ALOFT_FIELD(planner.n_obs), 1, 10000);
  keys.real("planner.replan_period_s", ALOFT_FIELD(planner.replan_period_s),
            above_to(0, kMaxPeriod_s));
  keys.integer("planner.n_pfs", ALOFT_FIELD(planner.n_pfs), 1, kMaxPlannerParticles);
  keys.integer("planner.n_pps", ALOFT_FIELD(planner.n_pps), 1, kMaxPlannerParticles);
  keys.real("planner.tau_plan_s", ALOFT_FIELD(planner.tau_plan_s), above_to(0, kMaxPeriod_s));
  keys.integer("planner.hill_climb_restarts", ALOFT_FIELD(planner.hill_climb_restarts), 1, 10000);
  keys.real("planner.diversity_penalty", ALOFT_FIELD(planner.diversity_penalty),
            between(0, kMaxFactor));
  keys.real("planner.diversity_radius_m", ALOFT_FIELD(planner.diversity_radius_m),
            above_to(0, kMaxDistance_m));
  keys.real("planner.prune_alpha", ALOFT_FIELD(planner.prune_alpha), between(0, kMaxFactor));
  keys.choice<PruneRule>(
      "planner.prune_rule", ALOFT_FIELD(planner.prune_rule),
      {{PruneRule::shorter_detours, "shorter_detours"}, {PruneRule::literal, "literal"}});
  keys.real("planner.safety_margin_m", ALOFT_FIELD(planner.safety_margin_m),
            between(0, kMaxDistance_m));
  keys.real("planner.classify_duration_s", ALOFT_FIELD(planner.classify_duration_s),
            above_to(0, kMaxPeriod_s));
  keys.boolean("planner.anticipate_deliberation", ALOFT_FIELD(planner.anticipate_deliberation));
  keys.boolean("planner.compute_aware", ALOFT_FIELD(planner.compute_aware));
  keys.integer("planner.max_depth", ALOFT_FIELD(planner.max_depth), 1, 20);
  keys.integer("planner.max_n_obs", ALOFT_FIELD(planner.max_n_obs), 1, 10000);
  keys.integer("planner.max_n_pfs", ALOFT_FIELD(planner.max_n_pfs), 1, kMaxPlannerParticles);
  keys.integer("planner.min_n_pg", ALOFT_FIELD(planner.min_n_pg), 1, 1000);
  keys.real("planner.deliberation_budget_s", ALOFT_FIELD(planner.deliberation_budget_s),
            above_to(0, kMaxPeriod_s));
  keys.real("planner.hover_price_per_s", ALOFT_FIELD(planner.hover_price_per_s),
            between(0, kMaxFactor));
  keys.real("planner.flying_price_per_s", ALOFT_FIELD(planner.flying_price_per_s),
            between(0, kMaxFactor));
  keys.real("planner.value_change_prior", ALOFT_FIELD(planner.value_change_prior),
            between(0, kMaxFactor));
  keys.real("planner.replan_worth", ALOFT_FIELD(planner.replan_worth), above_to(0, kMaxFactor));
  keys.integer("planner.max_skipped_replans", ALOFT_FIELD(planner.max_skipped_replans), 0, 1000);
  keys.boolean("planner.reuse_plan", ALOFT_FIELD(planner.reuse_plan));
  keys.boolean("planner.one_point_per_finish_area", ALOFT_FIELD(planner.one_point_per_finish_area));
  // filter: FilterOptions (docs/model.md §4).
  keys.integer("filter.particles", ALOFT_FIELD(filter.particles), 1, kMaxParticles);
  keys.real("filter.resample_fraction", ALOFT_FIELD(filter.resample_fraction),
            Range{Bound{0, false}, Bound{1, true}});
  keys.integer("filter.max_prior_redraws", ALOFT_FIELD(filter.max_prior_redraws), 0, 10000);
  keys.boolean("filter.regularise", ALOFT_FIELD(filter.regularise));
  // simulated_dynamics (docs/model.md §9).
  keys.choice<SimulatedDynamicsMode>("simulated_dynamics.sd", ALOFT_FIELD(simulated_dynamics.sd),
                                     {{SimulatedDynamicsMode::off, "off"},
                                      {SimulatedDynamicsMode::counted, "counted"},
                                      {SimulatedDynamicsMode::measured, "measured"}});
  keys.real("simulated_dynamics.utility_evaluation_cost_s",
            ALOFT_FIELD(simulated_dynamics.utility_evaluation_cost_s), between(0, kMaxUnitCost_s));
  keys.real("simulated_dynamics.utility_particle_cost_s",
            ALOFT_FIELD(simulated_dynamics.utility_particle_cost_s), between(0, kMaxUnitCost_s));
  keys.real("simulated_dynamics.simulation_step_cost_s",
            ALOFT_FIELD(simulated_dynamics.simulation_step_cost_s), between(0, kMaxUnitCost_s));
  keys.real("simulated_dynamics.simulation_particle_cost_s",
            ALOFT_FIELD(simulated_dynamics.simulation_particle_cost_s), between(0, kMaxUnitCost_s));
  keys.real("simulated_dynamics.cost_scale", ALOFT_FIELD(simulated_dynamics.cost_scale),
            between(0, kMaxFactor));
  keys.boolean("simulated_dynamics.plan_while_flying",
               ALOFT_FIELD(simulated_dynamics.plan_while_flying));
  // execution (docs/model.md §8).
  keys.real("execution.arrival_tolerance_m", ALOFT_FIELD(execution.arrival_tolerance_m),
            above_to(0, kMaxDistance_m));
  keys.integer("execution.camera_directions", ALOFT_FIELD(execution.camera_directions), 1, 3600);
  keys.boolean("execution.continue_sequence", ALOFT_FIELD(execution.continue_sequence));
  // daemon (daemon/README.md, Threads).
  keys.real("daemon.estimator_rate_hz", ALOFT_FIELD(daemon.estimator_rate_hz),
            between(kMinLoopRate_hz, kMaxLoopRate_hz));
  keys.real("daemon.executor_rate_hz", ALOFT_FIELD(daemon.executor_rate_hz),
            between(kMinLoopRate_hz, kMaxExecutorRate_hz));
  keys.real("daemon.planner_deadline_s", ALOFT_FIELD(daemon.planner_deadline_s),
            above_to(0, kMaxPlannerDeadline_s));
  keys.real("daemon.vehicle_stale_s", ALOFT_FIELD(daemon.vehicle_stale_s),
            above_to(0, kMaxPeriod_s));
  keys.real("daemon.plan_stale_s", ALOFT_FIELD(daemon.plan_stale_s), above_to(0, kMaxPeriod_s));
  keys.boolean("daemon.hover_while_planning", ALOFT_FIELD(daemon.hover_while_planning));
  keys.token("daemon.lcm_url", ALOFT_FIELD(daemon.lcm_url), true);
  keys.token("daemon.channels.mission", ALOFT_FIELD(daemon.channels.mission), false);
  keys.token("daemon.channels.vehicle_state", ALOFT_FIELD(daemon.channels.vehicle_state), false);
  keys.token("daemon.channels.detections", ALOFT_FIELD(daemon.channels.detections), false);
  keys.token("daemon.channels.classification", ALOFT_FIELD(daemon.channels.classification), false);
  keys.token("daemon.channels.command", ALOFT_FIELD(daemon.channels.command), false);
  keys.token("daemon.channels.belief", ALOFT_FIELD(daemon.channels.belief), false);
  keys.token("daemon.channels.plan", ALOFT_FIELD(daemon.channels.plan), false);
  keys.token("daemon.channels.status", ALOFT_FIELD(daemon.channels.status), false);
  keys.token("daemon.channels.score", ALOFT_FIELD(daemon.channels.score), false);
  keys.token("daemon.channels.mavlink_status", ALOFT_FIELD(daemon.channels.mavlink_status), false);
#undef ALOFT_FIELD
  return keys;
}

// The table is a constant; built once, never changed.
const KeyTable& key_table() {
  static const KeyTable table = build_key_table();
  return table;
}

std::string yaml_quoted(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

AloftConfig paper_config() {
  AloftConfig config;
  config.planner = PlannerParameters{};
  return config;
}

bool operator==(const AloftConfig& a, const AloftConfig& b) {
  for (const KeySpec& key : key_table().keys())
    if (key.get(a) != key.get(b)) return false;
  return true;
}

std::string ConfigError::to_string() const {
  return yaml_reading::located_message(file, line, key_path, reason,
                                       yaml_reading::EmptyReason::separator_kept);
}

ConfigResult parse_config(const std::string& yaml_text, const std::string& file_name,
                          const AloftConfig& base) {
  return key_table().parse<ConfigResult>(yaml_text, file_name, base);
}

ConfigResult load_config_file(const std::string& path) {
  return key_table().load_file<ConfigResult>(path, AloftConfig{});
}

std::optional<std::string> resolve_config_key(std::string_view name,
                                              const std::vector<std::string>& candidates,
                                              std::string& reason) {
  return keyed_config::resolve_key(name, candidates, reason);
}

ConfigResult apply_overrides(const AloftConfig& base, const std::vector<std::string>& overrides) {
  return key_table().apply_overrides<ConfigResult>(base, overrides);
}

std::vector<ConfigError> validate_config(const AloftConfig& config) {
  std::vector<ConfigError> errors;
  for (const KeySpec& key : key_table().keys())
    if (Reason bad = key.check(config)) errors.push_back({"", 0, key.path, printable(*bad)});
  return errors;
}

std::vector<ConfigEntry> list_config(const AloftConfig& config) {
  std::vector<ConfigEntry> entries;
  for (const KeySpec& key : key_table().keys()) entries.push_back({key.path, key.get(config)});
  return entries;
}

std::vector<ConfigKeyInfo> config_keys() {
  std::vector<ConfigKeyInfo> keys;
  for (const KeySpec& key : key_table().keys())
    keys.push_back({key.path, key.type, key.constraint});
  return keys;
}

std::string config_to_yaml(const AloftConfig& config) {
  std::string out;
  std::vector<std::string> open;  // the group components currently open
  for (const KeySpec& key : key_table().keys()) {
    std::vector<std::string> parts;
    for (std::size_t start = 0;;) {
      const std::size_t dot = key.path.find('.', start);
      parts.push_back(key.path.substr(start, dot - start));
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    const std::size_t groups = parts.size() - 1;
    std::size_t common = 0;
    while (common < open.size() && common < groups && open[common] == parts[common]) ++common;
    open.resize(common);
    for (std::size_t level = common; level < groups; ++level) {
      out += std::string(2 * level, ' ') + parts[level] + ":\n";
      open.push_back(parts[level]);
    }
    const std::string value = key.get(config);
    out += std::string(2 * groups, ' ') + parts.back() + ": " +
           (key.is_string ? yaml_quoted(value) : value) + "\n";
  }
  return out;
}

ExecutorOptions executor_options(const AloftConfig& config) {
  ExecutorOptions options = ExecutorOptions::from(config.planner);
  options.arrival_tolerance_m = config.execution.arrival_tolerance_m;
  options.camera_candidates = config.execution.camera_directions;
  options.continue_sequence = config.execution.continue_sequence;
  return options;
}

}  // namespace aloft
