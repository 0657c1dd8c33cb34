#include "check_command.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <algorithm>
#include <ostream>

namespace aloft::sim_tool {
namespace {

std::string counted(std::size_t count, const std::string& singular, const std::string& plural) {
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

std::string summary(const Scenario& scenario) {
  const Mission& mission = scenario.mission;
  const auto dangers = static_cast<std::size_t>(
      std::count_if(mission.agents.begin(), mission.agents.end(),
                    [](const AgentSpec& agent) { return agent.kind == AgentKind::danger; }));
  const std::size_t targets = mission.agents.size() - dangers;
  return "name '" + mission.name + "', " + counted(dangers, "danger", "dangers") + ", " +
         counted(targets, "target", "targets") + ", " +
         counted(mission.finish_areas.size(), "finish area", "finish areas") + ", " +
         counted(mission.obstacles.size(), "obstacle", "obstacles") + ", " +
         counted(mission.roads.node_count(), "road node", "road nodes");
}

}  // namespace

int run_check(const std::vector<std::string>& files, std::ostream& out, std::ostream& err) {
  bool all_valid = true;
  for (const std::string& file : files) {
    const ScenarioLoadResult result = load_scenario_file(file);
    if (result.scenario) {
      out << file << ": ok: " << summary(*result.scenario) << '\n';
      continue;
    }
    all_valid = false;
    for (const ScenarioError& error : result.errors) err << error.to_string() << '\n';
  }
  return all_valid ? 0 : kExitInvalidScenario;
}

}  // namespace aloft::sim_tool
