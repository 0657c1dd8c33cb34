// AloftConfig: every tunable of aloft's core and daemon in one plain value, with the YAML parser
// for config/default.yaml and the `--set key=value` overrides (config/README.md is the reference).
// Pure functions of their arguments (load_config_file reads the one file it is given); any thread
// may call them. The caller owns every result; nothing here keeps state between calls.
//
// Errors: every problem is reported, one per ConfigError, as `FILE:LINE: key.path: reason` (the
// format of world/scenario_loader.hpp); an override's problem as `--set KEY=VALUE: key.path:
// reason`. A result with any error carries no config, so a half-read file is never flown.
#pragma once

#include "aloft/belief/particle_filter.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/execution/simulated_dynamics.hpp"
#include "aloft/planning/parameters.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aloft {

// The executor's knobs (docs/model.md §8), mapped onto ExecutorOptions (execution/executor.hpp) by
// `executor_options`; T_r and the classify duration come from the planner group.
struct ExecutionSettings {
  // A waypoint is passed, and a fly action complete, within this distance: a real vehicle needs
  // slack, and a 1 m corner cut stays inside the planner's 2 m safety margin.
  double arrival_tolerance_m = 1.0;
  int camera_directions = 36;      // candidate camera headings, evenly spaced (§6.3)
  bool continue_sequence = false;  // go on with the plan's next action while a replan is asked for
};

// LCM channel names (docs/architecture.md, LCM channels).
struct ChannelNames {
  std::string mission = "ALOFT_MISSION";
  std::string vehicle_state = "ALOFT_VEHICLE_STATE";
  std::string detections = "ALOFT_DETECTIONS";
  std::string classification = "ALOFT_CLASSIFICATION";
  std::string command = "ALOFT_COMMAND";
  std::string belief = "ALOFT_BELIEF";
  std::string plan = "ALOFT_PLAN";
  std::string status = "ALOFT_STATUS";
  std::string score = "ALOFT_SCORE";
  std::string mavlink_status = "ALOFT_MAVLINK_STATUS";  // aloft-mavlink's health (tools/mavlink)
};

// The executor sends one command per tick, and a vehicle refuses more than twice this many a
// second as a flood (aloft-sim's command intake, daemon/bridge/command_intake.hpp): the bound of
// daemon.executor_rate_hz, half the flood's, leaves room for jitter at a window's edge.
inline constexpr double kMaxExecutorRate_hz = 50.0;

// aloftd's threads and I/O (daemon/README.md, Threads).
struct DaemonSettings {
  double estimator_rate_hz = 10.0;  // the sensor's rate (docs/model.md §3)
  double executor_rate_hz = 20.0;
  // The anytime planner's budget per replanning, from snapshot to plan; well inside T_r so the
  // plan is fresh when it lands.
  double planner_deadline_s = 0.5;
  double vehicle_stale_s = 0.5;  // no vehicle state for this long: failsafe
  double plan_stale_s = 5.0;     // no new plan for this long (2.5 × the default T_r): failsafe
  // false: keep flying the last plan while the planner thinks; true: hover from snapshot to plan,
  // as the paper's agent does.
  bool hover_while_planning = false;
  std::string lcm_url;  // empty: LCM's default (LCM_DEFAULT_URL or its built-in)
  ChannelNames channels;
};

// The defaults are what users fly: the compute-aware planner (config/default.yaml). paper_config()
// is the paper's fixed planner of Table 1 (config/paper.yaml), for reproducing the paper.
struct AloftConfig {
  // planner.kind: which planner flies, a name of planning/planner_registry.hpp (aloft, greedy,
  // oracle; aloftd refuses the oracle, which needs the truth only a simulation has).
  std::string planner_kind = "aloft";
  PlannerParameters planner = compute_aware_planner();
  FilterOptions filter;
  SimulatedDynamics simulated_dynamics;
  ExecutionSettings execution;
  DaemonSettings daemon;
};

// AloftConfig{} with the paper's fixed planner, PlannerParameters{} (config/paper.yaml).
AloftConfig paper_config();

// Equal when every key has the same value (see list_config).
bool operator==(const AloftConfig& a, const AloftConfig& b);

struct ConfigError {
  std::string file;      // the file name, or `--set KEY=VALUE` for an override
  int line = 0;          // 1-based; 0 when there is none (a missing file, an override)
  std::string key_path;  // e.g. "planner.n_obs"; empty for the whole file
  std::string reason;

  // FILE:LINE: key.path: reason, each part left out when it is empty (LINE when 0).
  std::string to_string() const;
};

struct ConfigResult {
  std::optional<AloftConfig> config;  // set exactly when errors is empty
  std::vector<ConfigError> errors;    // in file order
};

// Reads the file at `path`; every key is optional and a missing one keeps its default.
ConfigResult load_config_file(const std::string& path);
// Parses YAML text; `file_name` is used in error messages. Keys not given keep their values in
// `base` (the defaults unless told otherwise).
ConfigResult parse_config(const std::string& yaml_text, const std::string& file_name,
                          const AloftConfig& base = AloftConfig{});

// Applies `KEY=VALUE` overrides in order (a later one wins). KEY is a full path
// ("planner.n_obs") or any unambiguous dotted tail of one ("n_obs", "channels.plan"). VALUE is
// the text after the first '=', read as the key's type (strings verbatim, no quotes).
ConfigResult apply_overrides(const AloftConfig& base, const std::vector<std::string>& overrides);

// The range and type checks of the parser, for a config built in code. Errors carry key paths
// but no file or line.
std::vector<ConfigError> validate_config(const AloftConfig& config);

struct ConfigEntry {
  std::string key;    // full path, e.g. "simulated_dynamics.sd"
  std::string value;  // canonical text: shortest round-trip numbers, enum names, raw strings
};
// Every key with its value, in the order of config/default.yaml (stable: the bench's CSV columns).
std::vector<ConfigEntry> list_config(const AloftConfig& config);

struct ConfigKeyInfo {
  std::string key;         // full path
  std::string type;        // "integer", "number", "boolean", "string" or "off | counted | ..."
  std::string constraint;  // e.g. ">= 1", "> 0 and <= 1"; empty when any value of the type goes
};
// Every key's type and constraint, in list_config's order (for --help and the README's check).
std::vector<ConfigKeyInfo> config_keys();

// YAML that parse_config reads back to exactly `config` (all keys, grouped, no comments).
std::string config_to_yaml(const AloftConfig& config);

// The executor's options of a configuration: the execution group, with T_r and the classify
// duration from the planner group.
ExecutorOptions executor_options(const AloftConfig& config);

// Resolves a key as overrides do: `name` matches a candidate equal to it or ending in "." + name.
// Returns the one match; otherwise nothing, with `reason` saying why (unknown, with a suggestion
// within two edits; ambiguous, with the matches). Exposed for drivers' own keys and for tests.
std::optional<std::string> resolve_config_key(std::string_view name,
                                              const std::vector<std::string>& candidates,
                                              std::string& reason);

}  // namespace aloft
