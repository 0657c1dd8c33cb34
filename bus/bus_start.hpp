// How aloftd and aloft-mavlink come onto the bus: LCM started, and the SignedBus over it opened
// with a log line saying whether it is signed (docs/bus-signing.md), so that the two say it in the
// same words. Header-only over spdlog (what includes it links spdlog::spdlog); main's thread.
#pragma once

#include "bus_key.hpp"
#include "signed_bus.hpp"

#include <spdlog/spdlog.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace aloft::bus {

// LCM on `url`; nothing when it does not start, logged as critical: the caller exits 1.
inline std::unique_ptr<lcm::LCM> start_lcm(const std::string& url, spdlog::logger& log) {
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) {
    log.critical("cannot start LCM on '{}'", url);
    return nullptr;
  }
  return lcm;
}

// The SignedBus over `lcm` (which must outlive it), logged: signed at info, open as a warning that
// names what anyone on it can do (`anyone_can`, e.g. "steer or end the mission").
inline std::unique_ptr<SignedBus> open_signed_bus(lcm::LCM& lcm, std::optional<BusKey> key,
                                                  std::uint8_t link_id, spdlog::logger& log,
                                                  std::string_view anyone_can) {
  auto bus = std::make_unique<SignedBus>(lcm, std::move(key), link_id);
  if (bus->signing()) {
    log.info(
        "bus signed (link id {}): unsigned, wrongly signed and replayed messages are "
        "dropped and counted",
        link_id);
  } else {
    log.warn(
        "NO --bus-key: the LCM bus is OPEN, anyone on it can {} (give --bus-key FILE to sign "
        "and verify; docs/bus-signing.md)",
        anyone_can);
  }
  return bus;
}

}  // namespace aloft::bus
