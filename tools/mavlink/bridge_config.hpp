// BridgeConfig: every setting of aloft-mavlink (config/aloft-mavlink.yaml documents each key),
// with its YAML reader and the `--set KEY=VALUE` overrides, by aloftd's machinery
// (aloft/core/keyed_config.hpp, which aloft/config/config.hpp uses too): every problem reported as
// `FILE:LINE: key.path: reason` (an override's as `--set KEY=VALUE: key.path: reason`), unknown
// keys with a suggestion, numbers that are not finite or out of range refused, and a result with
// any error carries no config. Pure functions of their arguments (load_bridge_config_file reads
// the one file it is given); any thread.
#pragma once

#include "autopilot_modes.hpp"
#include "local_frame.hpp"
#include "offboard_handshake.hpp"
#include "setpoint_follower.hpp"

#include <optional>
#include <string>
#include <vector>

namespace aloft::mavlink_bridge {

struct MavlinkSettings {
  // The link to the autopilot (mavlink/link.hpp): where PX4 SITL's offboard API sends.
  std::string link = "udp:0.0.0.0:14540";
  int system_id = 1;       // the bridge's own ids: a companion computer beside the autopilot
  int component_id = 191;  // MAV_COMP_ID_ONBOARD_COMPUTER
  int target_system = 1;   // the autopilot's
  int target_component = 1;
  double heartbeat_rate_hz = 1.0;
};

struct VehicleSettings {
  Autopilot autopilot = Autopilot::px4;
  double setpoint_rate_hz = 20.0;
  double altitude_m = 20.0;  // above the home (origin home) or the local origin
  double acceptance_radius_m = 1.0;
  bool request_offboard = false;
  bool arm = false;
  double stream_before_offboard_s = 1.0;
  double command_timeout_s = 0.5;
  double handback_after_s = 10.0;
  double telemetry_timeout_s = 1.0;
  bool handback_on_exit = true;
};

struct BridgeConfig {
  MavlinkSettings mavlink;
  VehicleSettings vehicle;
  FrameSettings frame;
};

struct BridgeConfigError {
  std::string file;  // the file name, or `--set KEY=VALUE` for an override
  int line = 0;      // 1-based; 0 when there is none
  std::string key_path;
  std::string reason;

  // FILE:LINE: key.path: reason, each part left out when empty (LINE when 0).
  std::string to_string() const;
};

struct BridgeConfigResult {
  std::optional<BridgeConfig> config;     // set exactly when errors is empty
  std::vector<BridgeConfigError> errors;  // in file order
};

// Reads the file at `path`; every key is optional and a missing one keeps its value in `base`.
BridgeConfigResult load_bridge_config_file(const std::string& path,
                                           const BridgeConfig& base = BridgeConfig{});
BridgeConfigResult parse_bridge_config(const std::string& yaml_text, const std::string& file_name,
                                       const BridgeConfig& base = BridgeConfig{});
// KEY is a full path ("vehicle.altitude_m") or an unambiguous dotted tail ("altitude_m").
BridgeConfigResult apply_bridge_overrides(const BridgeConfig& base,
                                          const std::vector<std::string>& overrides);

struct BridgeConfigEntry {
  std::string key;    // full path
  std::string type;   // "integer", "number", "boolean", "string" or "px4 | ardupilot"
  std::string value;  // canonical text
};
// Every key with its type and value, in the order of config/aloft-mavlink.yaml.
std::vector<BridgeConfigEntry> list_bridge_config(const BridgeConfig& config);

// What is wrong with a link spec's form ("udp:HOST:PORT", "udpout:HOST:PORT",
// "serial:DEVICE[:BAUD]"), or empty. Whether it opens is mavlink::open_link's to say.
std::string link_spec_problem(const std::string& spec);

HandshakeSettings handshake_settings(const BridgeConfig& config);
FollowerSettings follower_settings(const BridgeConfig& config);

}  // namespace aloft::mavlink_bridge
