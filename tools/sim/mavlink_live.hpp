// aloft-sim --mavlink: the live mode whose vehicle speaks MAVLink 2 as PX4 in offboard mode does
// (px4_emulation.hpp), for aloft-mavlink (or any offboard computer) on the other end of a UDP or
// serial link, while the world stays on LCM as in the LCM live mode: ALOFT_MISSION,
// ALOFT_DETECTIONS, ALOFT_CLASSIFICATION and ALOFT_SCORE, but no ALOFT_VEHICLE_STATE (the bridge
// publishes it), and ALOFT_COMMAND read only as the payload does (its classify intent). Owns its
// LCM instance, link, simulator and emulation; one thread.
#pragma once

#include "live_command.hpp"

#include "bus_key.hpp"

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace aloft::sim_tool {

struct MavlinkOptions {
  std::string
      link;  // mavlink::open_link's spec: udp:HOST:PORT, udpout:HOST:PORT, serial:DEV[:BAUD]
  // --mavlink-key: sign every frame sent (link id 1) and take only frames validly signed with it.
  std::optional<bus::BusKey> key;
  double offboard_loss_timeout_s = 1.0;  // PX4's COM_OF_LOSS_T, sim seconds
  std::uint8_t system_id = 1;            // PX4's MAV_SYS_ID; the component is the autopilot, 1
};

// Flies the episode as run_live does, the vehicle on MAVLink; at its end (or on SIGINT or SIGTERM)
// prints the score as one JSON line on `out` and returns 0. Returns 2 for a scenario that does not
// load, 1 when LCM cannot start, the link cannot open, or the link (or poll) fails mid-flight
// (then after the score line).
int run_mavlink_live(const LiveOptions& live, const MavlinkOptions& mavlink, std::ostream& out,
                     std::ostream& err);

}  // namespace aloft::sim_tool
