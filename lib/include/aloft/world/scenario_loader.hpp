// Loading and validating scenario files (docs/model.md §11). Every problem of a file is reported,
// one per line, as `FILE:LINE: key.path: reason`; a file with any problem yields no scenario.
#pragma once

#include "aloft/world/scenario.hpp"

#include <string>
#include <variant>
#include <vector>

namespace aloft {

struct ScenarioError {
  std::string file;
  int line = 0;          // 1-based; 0 when the problem has no line (a missing file)
  std::string key_path;  // e.g. "agents[1].prior.sigma"; empty for the whole file
  std::string reason;

  std::string to_string() const;  // FILE:LINE: key.path: reason
};

struct ScenarioLoadResult {
  std::optional<Scenario> scenario;  // set exactly when errors is empty
  std::vector<ScenarioError> errors;
};

// Reads and validates the file at `path`.
ScenarioLoadResult load_scenario_file(const std::string& path);
// What the tools' SCENARIO arguments name: "random:SEED" (make_random_world(SEED)), else a file
// as load_scenario_file reads it. A SEED that is not a number is one error on the whole text.
ScenarioLoadResult load_scenario_source(const std::string& source);
// Parses and validates YAML text; `file_name` is used in error messages.
ScenarioLoadResult parse_scenario(const std::string& yaml_text, const std::string& file_name);

// Checks of a scenario built in code (the random generator's output, say) that do not depend on
// its YAML: geometry, references, ranges. Returns the problems with key paths but no lines.
std::vector<ScenarioError> validate_scenario(const Scenario& scenario);
// The same checks of a mission without its truth (what aloftd receives on ALOFT_MISSION).
std::vector<ScenarioError> validate_mission(const Mission& mission);

}  // namespace aloft
