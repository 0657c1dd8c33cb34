#include "aloft/planning/planner_registry.hpp"

#include "aloft/planning/aloft_planner.hpp"
#include "aloft/planning/greedy_planner.hpp"

#include <stdexcept>

namespace aloft {
namespace {

// THE list of planners: a new one is one more entry here (and its class).
constexpr PlannerEntry kPlanners[] = {
    {"aloft", "the belief-space planner on the estimator's belief (compute-aware per the config)",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<AloftPlanner>(o.parameters);
     }},
    {"greedy", "no belief: fly to the best reachable finish area and finish",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<GreedyPlanner>(o.arrival_tolerance_m);
     }},
    {"oracle", "the aloft planner on the true state of the world (simulation only)",
     [](const PlannerOptions& o) -> std::unique_ptr<Planner> {
       return std::make_unique<OraclePlanner>(o.parameters);
     }},
};

const PlannerEntry* find_planner(std::string_view name) {
  for (const PlannerEntry& entry : kPlanners)
    if (entry.name == name) return &entry;
  return nullptr;
}

}  // namespace

std::span<const PlannerEntry> planner_registry() { return kPlanners; }

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerEntry& entry : kPlanners) names.emplace_back(entry.name);
  return names;
}

bool is_planner_name(std::string_view name) { return find_planner(name) != nullptr; }

std::string unknown_planner_reason(std::string_view name) {
  std::string reason = "unknown planner '" + std::string(name) + "'; known: ";
  for (std::size_t i = 0; i < std::size(kPlanners); ++i)
    reason += (i == 0 ? "" : ", ") + std::string(kPlanners[i].name);
  return reason;
}

std::unique_ptr<Planner> make_planner(std::string_view name, const PlannerOptions& options) {
  const PlannerEntry* entry = find_planner(name);
  if (entry == nullptr) throw std::invalid_argument(unknown_planner_reason(name));
  return entry->make(options);
}

}  // namespace aloft
