// The configuration's keys, their YAML reader, the `--set` overrides and the writers. One table
// (key_table) names every key once, with its type, its constraint and where it lives in
// AloftConfig; the reader, the overrides, the listing, the YAML writer and validate_config are
// all walks of that table, so a key cannot be known to one and missing from another.
#include "aloft/config/config.hpp"

#include "aloft/core/yaml_reading.hpp"
#include "aloft/planning/planner_registry.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <utility>

namespace aloft {
namespace {

using yaml_reading::line_of;

// A value as the user wrote it. `plain` is false for a quoted YAML scalar, which is a string
// and never a number, boolean or name (the scenario files' rule too).
struct ScalarText {
  std::string_view text;
  bool plain = true;
};

using Reason = std::optional<std::string>;  // set: what is wrong

struct KeySpec {
  std::string path;
  std::string type;
  std::string constraint;
  bool is_string = false;  // written quoted by config_to_yaml
  // Reads `value` into the config; on a problem returns it and leaves the config as it was.
  std::function<Reason(AloftConfig&, const ScalarText&)> set;
  std::function<std::string(const AloftConfig&)> get;
  std::function<Reason(const AloftConfig&)> check;  // the constraint, on the current value
};

// A value in quotes, its first 40 characters and "..." when longer.
std::string quote(std::string_view text) {
  return yaml_reading::quoted(text, yaml_reading::Excerpt::first_40);
}

std::string got(const ScalarText& value) {
  return std::string(value.plain ? "" : "the string ") + quote(value.text);
}

// ---- numbers ----

// A YAML core-schema float or int: [+-] digits [. digits] [e [+-] digits], or .inf / .nan.
// Anything else (hex, "1_000", "inf", "+-1") is not a number here; a number beyond a double is
// reported as such rather than read as infinity.
std::optional<double> parse_real(std::string_view text, Reason& reason) {
  const auto number = yaml_reading::parse_real(text, yaml_reading::SignRule::plus_or_minus);
  if (!number) return std::nullopt;
  if (number->out_of_range) {
    reason = "out of the range of a double, got " + quote(text);
    return std::nullopt;
  }
  return number->value;
}

// A '+' is skipped first (so "+-3" reads as -3, as it always has).
std::optional<std::int64_t> parse_integer(std::string_view text) {
  return yaml_reading::parse_integer<std::int64_t>(text, yaml_reading::SignRule::plus_then_minus);
}

// Shortest text that reads back to the same double.
std::string real_text(double value) {
  char buffer[64];
  const auto [end, status] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  return std::string(buffer, status == std::errc() ? end : buffer);
}

struct Bound {
  double value;
  bool inclusive;
};
struct Range {
  std::optional<Bound> low, high;
  std::string text() const {
    std::string out;
    if (low) out = (low->inclusive ? ">= " : "> ") + real_text(low->value);
    if (high)
      out += (out.empty() ? "" : " and ") + std::string(high->inclusive ? "<= " : "< ") +
             real_text(high->value);
    return out;
  }
  bool contains(double x) const {
    if (low && (low->inclusive ? x < low->value : x <= low->value)) return false;
    if (high && (high->inclusive ? x > high->value : x >= high->value)) return false;
    return true;
  }
};
Range above_to(double low, double high) { return {Bound{low, false}, Bound{high, true}}; }
Range between(double low, double high) { return {Bound{low, true}, Bound{high, true}}; }

Reason check_real(double value, const Range& range) {
  if (!std::isfinite(value)) return "must be finite, got " + real_text(value);
  if (!range.contains(value)) return "must be " + range.text() + ", got " + real_text(value);
  return std::nullopt;
}

// ---- key builders: `access` is a generic lambda giving the field of a (const or not) config ----

template <typename Access>
KeySpec real_key(std::string path, Access access, Range range) {
  KeySpec key{std::move(path), "number", range.text(), false, {}, {}, {}};
  key.set = [access, range](AloftConfig& config, const ScalarText& value) -> Reason {
    if (!value.plain) return "expected a number, got " + got(value);
    Reason reason;
    const auto number = parse_real(value.text, reason);
    if (!number) return reason ? *reason : "expected a number, got " + got(value);
    if (Reason bad = check_real(*number, range)) return bad;
    access(config) = *number;
    return std::nullopt;
  };
  key.get = [access](const AloftConfig& config) { return real_text(access(config)); };
  key.check = [access, range](const AloftConfig& config) {
    return check_real(access(config), range);
  };
  return key;
}

template <typename Access>
KeySpec integer_key(std::string path, Access access, std::int64_t low, std::int64_t high) {
  const std::string constraint = std::to_string(low) + " to " + std::to_string(high);
  KeySpec key{std::move(path), "integer", constraint, false, {}, {}, {}};
  const auto in_range = [low, high](std::int64_t value) -> Reason {
    if (value < low || value > high)
      return "must be " + std::to_string(low) + " to " + std::to_string(high) + ", got " +
             std::to_string(value);
    return std::nullopt;
  };
  key.set = [access, in_range](AloftConfig& config, const ScalarText& value) -> Reason {
    const auto number = value.plain ? parse_integer(value.text) : std::nullopt;
    if (!number) return "expected an integer, got " + got(value);
    if (Reason bad = in_range(*number)) return bad;
    using Field = std::remove_reference_t<decltype(access(config))>;
    access(config) = static_cast<Field>(*number);
    return std::nullopt;
  };
  key.get = [access](const AloftConfig& config) { return std::to_string(access(config)); };
  key.check = [access, low, high](const AloftConfig& config) -> Reason {
    const auto value = access(config);
    // Compared without conversion, so a size_t beyond int64 is not wrapped into range.
    if (std::cmp_less(value, low) || std::cmp_greater(value, high))
      return "must be " + std::to_string(low) + " to " + std::to_string(high) + ", got " +
             std::to_string(value);
    return std::nullopt;
  };
  return key;
}

template <typename Access>
KeySpec bool_key(std::string path, Access access) {
  KeySpec key{std::move(path), "boolean", "", false, {}, {}, {}};
  key.set = [access](AloftConfig& config, const ScalarText& value) -> Reason {
    const std::string_view t = value.text;
    if (value.plain && (t == "true" || t == "True" || t == "TRUE"))
      access(config) = true;
    else if (value.plain && (t == "false" || t == "False" || t == "FALSE"))
      access(config) = false;
    else
      return "expected true or false, got " + got(value);
    return std::nullopt;
  };
  key.get = [access](const AloftConfig& config) {
    return std::string(access(config) ? "true" : "false");
  };
  key.check = [](const AloftConfig&) -> Reason { return std::nullopt; };
  return key;
}

template <typename Enum>
using Names = std::vector<std::pair<Enum, std::string>>;

template <typename Enum, typename Access>
KeySpec choice_key(std::string path, Access access, Names<Enum> names) {
  std::string listed;
  for (const auto& [value, name] : names) listed += (listed.empty() ? "" : " | ") + name;
  KeySpec key{std::move(path), listed, "", false, {}, {}, {}};
  key.set = [access, names, listed](AloftConfig& config, const ScalarText& value) -> Reason {
    for (const auto& [choice, name] : names) {
      if (value.plain && value.text == name) {
        access(config) = choice;
        return std::nullopt;
      }
    }
    return "expected one of " + listed + ", got " + got(value);
  };
  key.get = [access, names](const AloftConfig& config) {
    for (const auto& [choice, name] : names)
      if (access(config) == choice) return name;
    return std::to_string(static_cast<int>(access(config)));  // a value cast in from outside
  };
  key.check = [access, names](const AloftConfig& config) -> Reason {
    for (const auto& [choice, name] : names)
      if (access(config) == choice) return std::nullopt;
    return "not one of the named values (" + std::to_string(static_cast<int>(access(config))) + ")";
  };
  return key;
}

// A name from a list given at run time (the planner registry's): the value must be one of them.
template <typename Access>
KeySpec name_key(std::string path, Access access, std::vector<std::string> names) {
  std::string listed;
  for (const std::string& name : names) listed += (listed.empty() ? "" : " | ") + name;
  KeySpec key{std::move(path), listed, "", false, {}, {}, {}};
  key.set = [access, names, listed](AloftConfig& config, const ScalarText& value) -> Reason {
    if (value.plain && std::find(names.begin(), names.end(), value.text) != names.end()) {
      access(config) = std::string(value.text);
      return std::nullopt;
    }
    return "expected one of " + listed + ", got " + got(value);
  };
  key.get = [access](const AloftConfig& config) { return access(config); };
  key.check = [access, names, listed](const AloftConfig& config) -> Reason {
    if (std::find(names.begin(), names.end(), access(config)) != names.end()) return std::nullopt;
    return "expected one of " + listed + ", got " + quote(access(config));
  };
  return key;
}

// Channel names and URLs go into LCM and onto terminals: printable ASCII without spaces keeps
// both safe, and lets config_to_yaml quote them by escaping only '"' and '\'.
Reason check_token(std::string_view text, bool may_be_empty) {
  if (text.empty() && !may_be_empty) return std::string("must not be empty");
  for (const char c : text) {
    if (c <= 0x20 || c >= 0x7f) return "must be printable ASCII without spaces, got " + quote(text);
  }
  return std::nullopt;
}

template <typename Access>
KeySpec token_key(std::string path, Access access, bool may_be_empty) {
  KeySpec key{std::move(path),
              "string",
              may_be_empty ? "printable ASCII, no spaces" : "non-empty printable ASCII, no spaces",
              true,
              {},
              {},
              {}};
  key.set = [access, may_be_empty](AloftConfig& config, const ScalarText& value) -> Reason {
    if (Reason bad = check_token(value.text, may_be_empty)) return bad;
    access(config) = std::string(value.text);
    return std::nullopt;
  };
  key.get = [access](const AloftConfig& config) { return access(config); };
  key.check = [access, may_be_empty](const AloftConfig& config) {
    return check_token(access(config), may_be_empty);
  };
  return key;
}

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

std::vector<KeySpec> build_key_table() {
  std::vector<KeySpec> keys;
#define ALOFT_FIELD(expr) \
  [](auto& c) -> auto& { return c.expr; }
  // planner: which planner flies (AloftConfig::planner_kind, the planner registry's names), then
  // PlannerParameters (docs/model.md §5–7, §10; Table 1).
  keys.push_back(name_key("planner.kind", ALOFT_FIELD(planner_kind), planner_names()));
  keys.push_back(integer_key("planner.n_pg", ALOFT_FIELD(planner.n_pg), 1, 1000));
  keys.push_back(integer_key("planner.depth", ALOFT_FIELD(planner.depth), 1, 20));
  keys.push_back(integer_key("planner.n_obs", ALOFT_FIELD(planner.n_obs), 1, 10000));
  keys.push_back(real_key("planner.replan_period_s", ALOFT_FIELD(planner.replan_period_s),
                          above_to(0, kMaxPeriod_s)));
  keys.push_back(integer_key("planner.n_pfs", ALOFT_FIELD(planner.n_pfs), 1, kMaxPlannerParticles));
  keys.push_back(integer_key("planner.n_pps", ALOFT_FIELD(planner.n_pps), 1, kMaxPlannerParticles));
  keys.push_back(
      real_key("planner.tau_plan_s", ALOFT_FIELD(planner.tau_plan_s), above_to(0, kMaxPeriod_s)));
  keys.push_back(integer_key("planner.hill_climb_restarts",
                             ALOFT_FIELD(planner.hill_climb_restarts), 1, 10000));
  keys.push_back(real_key("planner.diversity_penalty", ALOFT_FIELD(planner.diversity_penalty),
                          between(0, kMaxFactor)));
  keys.push_back(real_key("planner.diversity_radius_m", ALOFT_FIELD(planner.diversity_radius_m),
                          above_to(0, kMaxDistance_m)));
  keys.push_back(
      real_key("planner.prune_alpha", ALOFT_FIELD(planner.prune_alpha), between(0, kMaxFactor)));
  keys.push_back(choice_key<PruneRule>(
      "planner.prune_rule", ALOFT_FIELD(planner.prune_rule),
      {{PruneRule::shorter_detours, "shorter_detours"}, {PruneRule::literal, "literal"}}));
  keys.push_back(real_key("planner.safety_margin_m", ALOFT_FIELD(planner.safety_margin_m),
                          between(0, kMaxDistance_m)));
  keys.push_back(real_key("planner.classify_duration_s", ALOFT_FIELD(planner.classify_duration_s),
                          above_to(0, kMaxPeriod_s)));
  keys.push_back(
      bool_key("planner.anticipate_deliberation", ALOFT_FIELD(planner.anticipate_deliberation)));
  keys.push_back(bool_key("planner.compute_aware", ALOFT_FIELD(planner.compute_aware)));
  keys.push_back(integer_key("planner.max_depth", ALOFT_FIELD(planner.max_depth), 1, 20));
  keys.push_back(integer_key("planner.max_n_obs", ALOFT_FIELD(planner.max_n_obs), 1, 10000));
  keys.push_back(
      integer_key("planner.max_n_pfs", ALOFT_FIELD(planner.max_n_pfs), 1, kMaxPlannerParticles));
  keys.push_back(integer_key("planner.min_n_pg", ALOFT_FIELD(planner.min_n_pg), 1, 1000));
  keys.push_back(real_key("planner.deliberation_budget_s",
                          ALOFT_FIELD(planner.deliberation_budget_s), above_to(0, kMaxPeriod_s)));
  keys.push_back(real_key("planner.hover_price_per_s", ALOFT_FIELD(planner.hover_price_per_s),
                          between(0, kMaxFactor)));
  keys.push_back(real_key("planner.flying_price_per_s", ALOFT_FIELD(planner.flying_price_per_s),
                          between(0, kMaxFactor)));
  keys.push_back(real_key("planner.value_change_prior", ALOFT_FIELD(planner.value_change_prior),
                          between(0, kMaxFactor)));
  keys.push_back(
      real_key("planner.replan_worth", ALOFT_FIELD(planner.replan_worth), above_to(0, kMaxFactor)));
  keys.push_back(integer_key("planner.max_skipped_replans",
                             ALOFT_FIELD(planner.max_skipped_replans), 0, 1000));
  keys.push_back(bool_key("planner.reuse_plan", ALOFT_FIELD(planner.reuse_plan)));
  keys.push_back(bool_key("planner.one_point_per_finish_area",
                          ALOFT_FIELD(planner.one_point_per_finish_area)));
  // filter: FilterOptions (docs/model.md §4).
  keys.push_back(integer_key("filter.particles", ALOFT_FIELD(filter.particles), 1, kMaxParticles));
  keys.push_back(real_key("filter.resample_fraction", ALOFT_FIELD(filter.resample_fraction),
                          Range{Bound{0, false}, Bound{1, true}}));
  keys.push_back(
      integer_key("filter.max_prior_redraws", ALOFT_FIELD(filter.max_prior_redraws), 0, 10000));
  keys.push_back(bool_key("filter.regularise", ALOFT_FIELD(filter.regularise)));
  // simulated_dynamics (docs/model.md §9).
  keys.push_back(
      choice_key<SimulatedDynamicsMode>("simulated_dynamics.sd", ALOFT_FIELD(simulated_dynamics.sd),
                                        {{SimulatedDynamicsMode::off, "off"},
                                         {SimulatedDynamicsMode::counted, "counted"},
                                         {SimulatedDynamicsMode::measured, "measured"}}));
  keys.push_back(real_key("simulated_dynamics.utility_evaluation_cost_s",
                          ALOFT_FIELD(simulated_dynamics.utility_evaluation_cost_s),
                          between(0, kMaxUnitCost_s)));
  keys.push_back(real_key("simulated_dynamics.utility_particle_cost_s",
                          ALOFT_FIELD(simulated_dynamics.utility_particle_cost_s),
                          between(0, kMaxUnitCost_s)));
  keys.push_back(real_key("simulated_dynamics.simulation_step_cost_s",
                          ALOFT_FIELD(simulated_dynamics.simulation_step_cost_s),
                          between(0, kMaxUnitCost_s)));
  keys.push_back(real_key("simulated_dynamics.simulation_particle_cost_s",
                          ALOFT_FIELD(simulated_dynamics.simulation_particle_cost_s),
                          between(0, kMaxUnitCost_s)));
  keys.push_back(real_key("simulated_dynamics.cost_scale",
                          ALOFT_FIELD(simulated_dynamics.cost_scale), between(0, kMaxFactor)));
  keys.push_back(bool_key("simulated_dynamics.plan_while_flying",
                          ALOFT_FIELD(simulated_dynamics.plan_while_flying)));
  // execution (docs/model.md §8).
  keys.push_back(real_key("execution.arrival_tolerance_m",
                          ALOFT_FIELD(execution.arrival_tolerance_m), above_to(0, kMaxDistance_m)));
  keys.push_back(integer_key("execution.camera_directions",
                             ALOFT_FIELD(execution.camera_directions), 1, 3600));
  keys.push_back(bool_key("execution.continue_sequence", ALOFT_FIELD(execution.continue_sequence)));
  // daemon (daemon/README.md, Threads).
  keys.push_back(real_key("daemon.estimator_rate_hz", ALOFT_FIELD(daemon.estimator_rate_hz),
                          between(kMinLoopRate_hz, kMaxLoopRate_hz)));
  keys.push_back(real_key("daemon.executor_rate_hz", ALOFT_FIELD(daemon.executor_rate_hz),
                          between(kMinLoopRate_hz, kMaxExecutorRate_hz)));
  keys.push_back(real_key("daemon.planner_deadline_s", ALOFT_FIELD(daemon.planner_deadline_s),
                          above_to(0, kMaxPlannerDeadline_s)));
  keys.push_back(real_key("daemon.vehicle_stale_s", ALOFT_FIELD(daemon.vehicle_stale_s),
                          above_to(0, kMaxPeriod_s)));
  keys.push_back(
      real_key("daemon.plan_stale_s", ALOFT_FIELD(daemon.plan_stale_s), above_to(0, kMaxPeriod_s)));
  keys.push_back(bool_key("daemon.hover_while_planning", ALOFT_FIELD(daemon.hover_while_planning)));
  keys.push_back(token_key("daemon.lcm_url", ALOFT_FIELD(daemon.lcm_url), true));
  keys.push_back(token_key("daemon.channels.mission", ALOFT_FIELD(daemon.channels.mission), false));
  keys.push_back(token_key("daemon.channels.vehicle_state",
                           ALOFT_FIELD(daemon.channels.vehicle_state), false));
  keys.push_back(
      token_key("daemon.channels.detections", ALOFT_FIELD(daemon.channels.detections), false));
  keys.push_back(token_key("daemon.channels.classification",
                           ALOFT_FIELD(daemon.channels.classification), false));
  keys.push_back(token_key("daemon.channels.command", ALOFT_FIELD(daemon.channels.command), false));
  keys.push_back(token_key("daemon.channels.belief", ALOFT_FIELD(daemon.channels.belief), false));
  keys.push_back(token_key("daemon.channels.plan", ALOFT_FIELD(daemon.channels.plan), false));
  keys.push_back(token_key("daemon.channels.status", ALOFT_FIELD(daemon.channels.status), false));
  keys.push_back(token_key("daemon.channels.score", ALOFT_FIELD(daemon.channels.score), false));
  keys.push_back(token_key("daemon.channels.mavlink_status",
                           ALOFT_FIELD(daemon.channels.mavlink_status), false));
#undef ALOFT_FIELD
  return keys;
}

// The table is a constant; built once, never changed.
const std::vector<KeySpec>& key_table() {
  static const std::vector<KeySpec> table = build_key_table();
  return table;
}

const KeySpec* find_key(std::string_view path) {
  for (const KeySpec& key : key_table())
    if (key.path == path) return &key;
  return nullptr;
}

std::vector<std::string> key_paths() {
  std::vector<std::string> paths;
  for (const KeySpec& key : key_table()) paths.push_back(key.path);
  return paths;
}

// The immediate children (keys or groups) of a group path ("" is the top level), in table order.
std::vector<std::string> children_of(std::string_view group) {
  std::vector<std::string> names;
  const std::string prefix = group.empty() ? "" : std::string(group) + ".";
  for (const KeySpec& key : key_table()) {
    if (key.path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key.path.substr(prefix.size());
    const std::string name = rest.substr(0, rest.find('.'));
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

bool is_group(std::string_view path) {
  const std::string prefix = std::string(path) + ".";
  for (const KeySpec& key : key_table())
    if (key.path.compare(0, prefix.size(), prefix) == 0) return true;
  return false;
}

// ---- messages ----

// The candidate within two edits of `name` (the first of the closest), if any.
std::optional<std::string> closest(std::string_view name,
                                   const std::vector<std::string>& candidates) {
  return yaml_reading::nearest_key(name, candidates);
}

// Error text comes from files and command lines: control bytes and non-ASCII become \xNN so
// that a binary file cannot garble a terminal.
std::string printable(std::string_view text) {
  return yaml_reading::printable(text, yaml_reading::NonAscii::escape);
}

// ---- the YAML reader ----

class ConfigReader {
 public:
  ConfigReader(std::string file, const AloftConfig& base) : file_(std::move(file)), config_(base) {}

  ConfigResult read(const std::string& text) {
    try {
      read_text(text);
    } catch (const std::exception& exception) {
      // yaml-cpp throws only while parsing, caught in read_text; this net is for bad_alloc and
      // the unforeseen, so that a bad file never takes the daemon down.
      error(0, "", std::string("internal error while reading: ") + exception.what());
    }
    std::stable_sort(errors_.begin(), errors_.end(),
                     [](const ConfigError& a, const ConfigError& b) { return a.line < b.line; });
    ConfigResult result;
    result.errors = std::move(errors_);
    if (result.errors.empty()) result.config = config_;
    return result;
  }

 private:
  void error(int line, const std::string& path, const std::string& reason) {
    errors_.push_back({file_, line, printable(path), printable(reason)});
  }

  void read_text(const std::string& text) {
    YAML::Node root;
    try {
      // Two documents at most are looked for: yaml-cpp 0.7 can start endless empty documents at
      // a stray ',' (its issue 1040), and either way the second is the one to report.
      if (const int line = yaml_reading::scan_documents(text, 2).second_line()) {
        error(line, "",
              "a config file holds one YAML document, and a second starts here (or a ',' "
              "outside [ ] or { } stops the parser)");
        return;
      }
      root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& exception) {
      error(line_of(exception.mark), "", "invalid YAML: nested too deeply");
      return;
    } catch (const YAML::Exception& exception) {
      error(line_of(exception.mark), "", "invalid YAML: " + exception.msg);
      return;
    }
    if (root.IsNull()) return;  // empty, or comments only: every key keeps its default
    if (!root.IsMap()) {
      error(line_of(root), "", "the top level must be a map of groups (planner:, filter:, ...)");
      return;
    }
    read_group(root, "", line_of(root));
  }

  // A map of the group at `group` ("" is the top level): each entry a key of the table or a
  // subgroup.
  void read_group(const YAML::Node& map, const std::string& group, int line) {
    if (!map.IsMap()) {
      error(line, group,
            "expected a map of keys (" + listed(children_of(group)) + "), got " + describe(map));
      return;
    }
    std::map<std::string, int> seen;  // name → its line
    for (auto it = map.begin(); it != map.end(); ++it) {
      const YAML::Node key = it->first;
      const YAML::Node value = it->second;
      const int key_line = line_of(key) > 0 ? line_of(key) : line;
      if (!key.IsScalar()) {
        error(key_line, group, "a key must be a plain name, got " + describe(key));
        continue;
      }
      const std::string name = key.Scalar();
      const std::string path = yaml_reading::child_path(group, name);
      if (const auto first = seen.find(name); first != seen.end()) {
        error(key_line, path,
              "duplicate key '" + name + "' (first at line " + std::to_string(first->second) + ")");
        continue;
      }
      seen.emplace(name, key_line);
      const int value_line = value.IsNull() || line_of(value) == 0 ? key_line : line_of(value);
      if (const KeySpec* spec = find_key(path)) {
        read_value(*spec, value, value_line);
      } else if (is_group(path)) {
        read_group(value, path, value_line);
      } else {
        error(key_line, path, unknown_reason(name, group));
      }
    }
  }

  void read_value(const KeySpec& spec, const YAML::Node& value, int line) {
    if (value.IsNull()) {
      error(line, spec.path, "has no value; leave the key out to keep its default");
      return;
    }
    if (!value.IsScalar()) {
      error(line, spec.path, "expected " + article(spec.type) + ", got " + describe(value));
      return;
    }
    const ScalarText text{value.Scalar(), !yaml_reading::is_quoted(value)};
    if (Reason reason = spec.set(config_, text)) error(line, spec.path, *reason);
  }

  static std::string unknown_reason(const std::string& name, const std::string& group) {
    std::string reason = "unknown key '" + name + "'";
    if (const auto near = closest(name, children_of(group))) {
      return reason + " (did you mean '" + *near + "'?)";
    }
    // A key written in the wrong group: name where it belongs.
    for (const KeySpec& key : key_table()) {
      const std::size_t dot = key.path.find_last_of('.');
      if (key.path.substr(dot + 1) == name)
        return reason + " in " + (group.empty() ? "the top level" : "'" + group + "'") +
               " (did you mean '" + key.path + "'?)";
    }
    return reason + "; known here: " + listed(children_of(group));
  }

  static std::string listed(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
    return out;
  }

  static std::string article(const std::string& type) {
    if (type == "integer") return "an integer";
    if (type == "number" || type == "boolean" || type == "string") return "a " + type;
    return "one of " + type;
  }

  static std::string describe(const YAML::Node& node) {
    return yaml_reading::describe(node, yaml_reading::Excerpt::first_40);
  }

  std::string file_;
  AloftConfig config_;
  std::vector<ConfigError> errors_;
};

// Every dotted tail of every candidate ("a.b.c" → "a.b.c", "b.c", "c"), for suggestions.
std::vector<std::string> tails(const std::vector<std::string>& candidates) {
  std::vector<std::string> out;
  for (const std::string& candidate : candidates) {
    for (std::size_t start = 0;;) {
      out.push_back(candidate.substr(start));
      const std::size_t dot = candidate.find('.', start);
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
  }
  return out;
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
  for (const KeySpec& key : key_table())
    if (key.get(a) != key.get(b)) return false;
  return true;
}

std::string ConfigError::to_string() const {
  return yaml_reading::located_message(file, line, key_path, reason,
                                       yaml_reading::EmptyReason::separator_kept);
}

ConfigResult parse_config(const std::string& yaml_text, const std::string& file_name,
                          const AloftConfig& base) {
  return ConfigReader(file_name, base).read(yaml_text);
}

ConfigResult load_config_file(const std::string& path) {
  yaml_reading::FileText file = yaml_reading::read_capped_file(path, "a config file");
  if (!file.problem.empty()) {
    ConfigResult result;
    result.errors.push_back({printable(path), 0, "", std::move(file.problem)});
    return result;
  }
  return parse_config(file.text, path);
}

std::optional<std::string> resolve_config_key(std::string_view name,
                                              const std::vector<std::string>& candidates,
                                              std::string& reason) {
  std::vector<std::string> matches;
  for (const std::string& candidate : candidates) {
    if (candidate == name) return candidate;  // a full path is never ambiguous
    if (candidate.size() > name.size() && candidate.ends_with(name) &&
        candidate[candidate.size() - name.size() - 1] == '.')
      matches.push_back(candidate);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.size() > 1) {
    reason = "ambiguous key '" + std::string(name) + "': give one of ";
    for (std::size_t i = 0; i < matches.size(); ++i) reason += (i ? ", " : "") + matches[i];
    return std::nullopt;
  }
  reason = "unknown key '" + std::string(name) + "'";
  if (const auto near = closest(name, tails(candidates)))
    reason += " (did you mean '" + *near + "'?)";
  return std::nullopt;
}

ConfigResult apply_overrides(const AloftConfig& base, const std::vector<std::string>& overrides) {
  ConfigResult result;
  AloftConfig config = base;
  const std::vector<std::string> paths = key_paths();
  for (const std::string& item : overrides) {
    const std::string where = printable("--set " + item);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos || equals == 0) {
      result.errors.push_back({where, 0, "", "expected KEY=VALUE"});
      continue;
    }
    const std::string name = item.substr(0, equals);
    std::string reason;
    const auto path = resolve_config_key(name, paths, reason);
    if (!path) {
      // A group is not a key; say which keys it has.
      if (is_group(name) || std::any_of(paths.begin(), paths.end(), [&](const std::string& p) {
            return p.find("." + name + ".") != std::string::npos;
          }))
        reason = "'" + name + "' is a group of keys, not a key; give one of its keys";
      result.errors.push_back({where, 0, "", printable(reason)});
      continue;
    }
    const KeySpec& spec = *find_key(*path);
    if (Reason bad = spec.set(config, ScalarText{std::string_view(item).substr(equals + 1), true}))
      result.errors.push_back({where, 0, spec.path, printable(*bad)});
  }
  if (result.errors.empty()) result.config = std::move(config);
  return result;
}

std::vector<ConfigError> validate_config(const AloftConfig& config) {
  std::vector<ConfigError> errors;
  for (const KeySpec& key : key_table())
    if (Reason bad = key.check(config)) errors.push_back({"", 0, key.path, printable(*bad)});
  return errors;
}

std::vector<ConfigEntry> list_config(const AloftConfig& config) {
  std::vector<ConfigEntry> entries;
  for (const KeySpec& key : key_table()) entries.push_back({key.path, key.get(config)});
  return entries;
}

std::vector<ConfigKeyInfo> config_keys() {
  std::vector<ConfigKeyInfo> keys;
  for (const KeySpec& key : key_table()) keys.push_back({key.path, key.type, key.constraint});
  return keys;
}

std::string config_to_yaml(const AloftConfig& config) {
  std::string out;
  std::vector<std::string> open;  // the group components currently open
  for (const KeySpec& key : key_table()) {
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
