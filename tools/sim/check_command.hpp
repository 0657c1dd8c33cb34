// `aloft-sim --check FILE...`: validates scenario files and reports, without running anything.
// A plain function of its arguments and streams, so tests and other modes can call it; main
// thread only.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace aloft::sim_tool {

// Exit status of --check when some file has a problem (1 is CLI11's for bad usage).
inline constexpr int kExitInvalidScenario = 2;

// Checks every file: a one-line summary per valid file on `out`, the located errors of the others
// on `err`. Returns 0 when all are valid, kExitInvalidScenario otherwise.
int run_check(const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

}  // namespace aloft::sim_tool
