// aloftd's runtime (daemon/README.md, Threads): the lcm-io thread (the only caller of
// handleTimeout), the estimator loop at a fixed rate, the anytime planner loop, the executor loop
// at a fixed rate, and the calling thread as the supervisor (systemd readiness and watchdog). The
// logic is libaloft's and the loops' (loops/*: each a class with its state and one cycle(now));
// this adds threads, clocks and I/O. Threads share only DaemonInputs, the loops' handoffs
// (Latest<T> snapshots and atomics); the loops publish through bus::MessageBus, here a
// bus::SignedBus, whose mutex serialises signing and sending (LCM publishing is not thread-safe).
//
// The daemon's clock is steady_clock scaled by time_scale (--time-scale R: R daemon seconds per
// wall second, to fly with a sim running R x real time); rates, deadlines and staleness are in
// daemon seconds. Episode time comes from the vehicle: its latest state's sim time plus the
// daemon time since it arrived.
#pragma once

#include "aloft/config/config.hpp"
#include "aloft/world/scenario.hpp"
#include "bus_key.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace aloft::daemon {

struct DaemonOptions {
  AloftConfig config;
  std::optional<Mission> mission;  // --mission FILE; else ALOFT_MISSION
  double time_scale = 1.0;
  std::uint64_t seed = 0;  // the estimator's and the planner's engines derive from it
  std::string lcm_url;     // resolved: never empty
  // --bus-key: sign what it publishes, take only what is validly signed and fresh
  // (docs/bus-signing.md); none: the bus is open, which aloftd says loudly.
  std::optional<bus::BusKey> bus_key;
  std::uint8_t bus_link_id = 1;  // bus::kLinkAloftd unless --bus-link-id
};

// Runs until SIGINT or SIGTERM (or `max_runtime_s` of daemon time, for tests; infinite: none).
// Returns 0 after a clean stop, 1 when LCM cannot start, 2 when planner.kind names a planner
// aloftd cannot fly (the oracle, which needs the truth).
int run_daemon(const DaemonOptions& options, const std::shared_ptr<spdlog::logger>& log,
               double max_runtime_s);

}  // namespace aloft::daemon
