#include "scripted_demo_command.hpp"

#include "aloft/sim/scripted_pilot.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <exception>

namespace aloft::sim_tool {

int run_scripted_demo(const std::string& scenario_file, std::ostream& out, std::ostream& err) {
  const ScenarioLoadResult loaded = load_scenario_file(scenario_file);
  if (!loaded.scenario) {
    for (const ScenarioError& error : loaded.errors) err << error.to_string() << '\n';
    return 2;
  }
  try {
    const EpisodeSummary summary = run_scripted_episode(*loaded.scenario);
    err << "aloft-sim: flew '" << loaded.scenario->mission.name << "' with the scripted pilot for "
        << summary.sim_time_s << " s" << (summary.finished ? ", finished" : ", not finished")
        << '\n';
    write_summary_json(summary, out);
  } catch (const std::exception& error) {
    err << scenario_file << ": cannot simulate: " << error.what() << '\n';
    return 2;
  }
  return 0;
}

}  // namespace aloft::sim_tool
