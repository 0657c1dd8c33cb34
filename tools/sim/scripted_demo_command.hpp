// `aloft-sim --scripted-demo FILE`: flies one episode of a scenario with the scripted pilot (no
// belief, no planner) and prints its score as one JSON line. The stand-in `tools/aloft demo` runs
// until the daemon flies for real.
#pragma once

#include <ostream>
#include <string>

namespace aloft::sim_tool {

// Exit status: 0 after a flown episode, 2 when the scenario is invalid (errors on `err`).
int run_scripted_demo(const std::string& scenario_file, std::ostream& out, std::ostream& err);

}  // namespace aloft::sim_tool
