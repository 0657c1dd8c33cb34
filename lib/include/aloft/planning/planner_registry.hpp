// The planners a driver can fly, by name: the one list of them (lib/planning/planner_registry.cpp)
// that the config's `planner.kind`, aloft-bench's --planner and --sweep planner=..., and both
// drivers read. Adding a planner is writing its class (planner_interface.hpp) and adding one
// entry to that list. Pure: a constant table and a factory; any thread.
#pragma once

#include "aloft/planning/parameters.hpp"
#include "aloft/planning/planner_interface.hpp"

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace aloft {

// What a planner is made from: both drivers have these before the first mission.
struct PlannerOptions {
  PlannerParameters parameters;      // the config's planner group
  double arrival_tolerance_m = 1.0;  // the executor's (ExecutorOptions::arrival_tolerance_m)
};

struct PlannerEntry {
  std::string_view name;     // as written in `planner.kind`: a plain lower-case word
  std::string_view summary;  // one line for --help and docs
  std::unique_ptr<Planner> (*make)(const PlannerOptions& options);
};

// Every planner, in the order help texts list them.
std::span<const PlannerEntry> planner_registry();

// Their names, in registry order.
std::vector<std::string> planner_names();
bool is_planner_name(std::string_view name);
// "unknown planner 'NAME'; known: aloft, greedy, oracle" (NAME as given).
std::string unknown_planner_reason(std::string_view name);

// The planner named `name`. Throws std::invalid_argument with unknown_planner_reason for a name
// not in the registry.
std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options);

}  // namespace aloft
