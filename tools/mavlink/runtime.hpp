// aloft-mavlink's runtime: one thread that polls the LCM instance's file descriptor and the
// MAVLink link's, feeds what arrives to the pure parts (mission and command intakes, telemetry,
// setpoint follower, offboard handshake) and sends what they decide: setpoints, heartbeats and
// COMMAND_LONGs on the link, ALOFT_VEHICLE_STATE and ALOFT_MAVLINK_STATUS on the bus. The
// bridge's clock is steady_clock times time_scale ("bridge seconds"); every period and timeout is
// on it. SIGTERM and SIGINT stop it (handing the vehicle back first with
// vehicle.handback_on_exit), SIGUSR1 asks for OFFBOARD.
#pragma once

#include "bridge_config.hpp"
#include "bus_key.hpp"
#include "signed_bus.hpp"

#include <spdlog/logger.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace aloft::mavlink_bridge {

struct BridgeOptions {
  BridgeConfig config;
  std::string lcm_url;  // resolved: never empty
  // --bus-key: sign what it publishes, take only validly signed fresh messages; none: open bus.
  std::optional<bus::BusKey> bus_key;
  std::uint8_t bus_link_id = bus::kLinkAloftMavlink;  // unless --bus-link-id
  // --mavlink-key: sign every frame and take only frames validly signed with it.
  std::optional<bus::BusKey> mavlink_key;
  double time_scale = 1.0;
};

// The MAVLink signing link id of the bridge's frames (the streams are told apart by system and
// component ids as well).
inline constexpr std::uint8_t kMavlinkSigningLinkId = 0;

// Runs until SIGTERM or SIGINT; returns 0 then, 1 when LCM or the link cannot open (or the link
// fails for good, a serial device unplugged).
int run_bridge(const BridgeOptions& options, const std::shared_ptr<spdlog::logger>& log);

}  // namespace aloft::mavlink_bridge
