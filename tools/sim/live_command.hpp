// aloft-sim's live mode: the Simulator in (scaled) real time on an LCM bus, as the vehicle and the
// ground station for aloftd (docs/architecture.md, LCM channels). Owns its LCM instance and
// simulator; one thread.
#pragma once

#include "bus_key.hpp"

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace aloft::sim_tool {

struct LiveOptions {
  std::string scenario;  // a scenario file, or "random:SEED"
  double rate = 1.0;     // sim seconds per wall second
  std::string lcm_url;   // empty: LCM's default (LCM_DEFAULT_URL, else its built-in)
  // Sim seconds without a valid command after which the vehicle hovers on its own (PX4's offboard
  // loss), until commands come again.
  double command_timeout_s = 0.5;
  // --bus-key: sign what it publishes, obey only validly signed fresh commands
  // (docs/bus-signing.md); none: an open bus.
  std::optional<bus::BusKey> bus_key;
  std::uint8_t bus_link_id = 2;  // bus::kLinkAloftSim unless --bus-link-id
};

// Flies the episode to its end, then prints the score as one JSON line on `out` (the scripted
// demo's format) and returns 0; SIGINT or SIGTERM end it early the same way. Returns 2 for a
// scenario that does not load, 1 when LCM cannot start or poll(2) fails mid-flight (then after
// the score line).
int run_live(const LiveOptions& options, std::ostream& out, std::ostream& err);

}  // namespace aloft::sim_tool
