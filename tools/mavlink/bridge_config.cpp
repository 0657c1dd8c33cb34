// The bridge's keys in one table (key_table, a keyed_config::KeyTable, as aloftd's): each names its
// path, type, constraint and field once, and the reader, the overrides and the listing are walks
// of it.
#include "bridge_config.hpp"

#include "aloft/core/keyed_config.hpp"
#include "aloft/core/yaml_reading.hpp"
#include "aloft/world/limits.hpp"

#include <charconv>
#include <cstdint>
#include <string_view>
#include <utility>

namespace aloft::mavlink_bridge {
namespace {

using keyed_config::above_to;
using keyed_config::between;
using keyed_config::quote;
using keyed_config::real_text;
using keyed_config::Reason;
using keyed_config::ScalarText;
using KeyTable = keyed_config::KeyTable<BridgeConfig>;
using KeySpec = KeyTable::Key;

// The link spec: printable ASCII without spaces, of a form open_link knows.
KeySpec link_key(std::string path) {
  KeySpec key;
  key.path = std::move(path);
  key.type = "string";
  key.constraint = "udp:HOST:PORT | udpout:HOST:PORT | serial:DEVICE[:BAUD]";
  key.set = [](BridgeConfig& config, const ScalarText& value) -> Reason {
    const std::string spec(value.text);
    if (std::string why = link_spec_problem(spec); !why.empty()) return why;
    config.mavlink.link = spec;
    return std::nullopt;
  };
  key.get = [](const BridgeConfig& config) { return config.mavlink.link; };
  return key;
}

// Limits far beyond any useful value (docs/limits.md's spirit): a typo or a hostile --set must
// not make the bridge spin (a rate of 1e9) or wait for ever.
constexpr double kMaxRate_hz = 100.0;
constexpr double kMaxPeriod_s = 3600.0;
constexpr double kMaxAltitude_m = 1e4;
constexpr double kMaxDistance_m = limits::kMaxWorldSpan_m;
constexpr double kMaxCoordinate_m = limits::kMaxCoordinate_m;

KeyTable build_key_table() {
  KeyTable keys("mavlink:, vehicle:, frame:");
#define ALOFT_FIELD(expr) \
  [](auto& c) -> auto& { return c.expr; }
  keys.add(link_key("mavlink.link"));
  keys.integer("mavlink.system_id", ALOFT_FIELD(mavlink.system_id), 1, 255);
  keys.integer("mavlink.component_id", ALOFT_FIELD(mavlink.component_id), 1, 255);
  keys.integer("mavlink.target_system", ALOFT_FIELD(mavlink.target_system), 1, 255);
  keys.integer("mavlink.target_component", ALOFT_FIELD(mavlink.target_component), 0, 255);
  keys.real("mavlink.heartbeat_rate_hz", ALOFT_FIELD(mavlink.heartbeat_rate_hz),
            between(0.1, kMaxRate_hz));
  keys.choice<Autopilot>("vehicle.autopilot", ALOFT_FIELD(vehicle.autopilot),
                         {{Autopilot::px4, "px4"}, {Autopilot::ardupilot, "ardupilot"}});
  keys.real("vehicle.setpoint_rate_hz", ALOFT_FIELD(vehicle.setpoint_rate_hz),
            between(2.0, kMaxRate_hz));
  keys.real("vehicle.altitude_m", ALOFT_FIELD(vehicle.altitude_m), above_to(0.0, kMaxAltitude_m));
  keys.real("vehicle.acceptance_radius_m", ALOFT_FIELD(vehicle.acceptance_radius_m),
            above_to(0.0, kMaxDistance_m));
  keys.boolean("vehicle.request_offboard", ALOFT_FIELD(vehicle.request_offboard));
  keys.boolean("vehicle.arm", ALOFT_FIELD(vehicle.arm));
  keys.real("vehicle.stream_before_offboard_s", ALOFT_FIELD(vehicle.stream_before_offboard_s),
            between(0.0, 60.0));
  keys.real("vehicle.command_timeout_s", ALOFT_FIELD(vehicle.command_timeout_s),
            above_to(0.0, kMaxPeriod_s));
  keys.real("vehicle.handback_after_s", ALOFT_FIELD(vehicle.handback_after_s),
            above_to(0.0, kMaxPeriod_s));
  keys.real("vehicle.telemetry_timeout_s", ALOFT_FIELD(vehicle.telemetry_timeout_s),
            above_to(0.0, kMaxPeriod_s));
  keys.boolean("vehicle.handback_on_exit", ALOFT_FIELD(vehicle.handback_on_exit));
  keys.choice<FrameOrigin>("frame.origin", ALOFT_FIELD(frame.origin),
                           {{FrameOrigin::home, "home"}, {FrameOrigin::local, "local"}});
  keys.real(
      "frame.local_origin_x_m", [](auto& c) -> auto& { return c.frame.local_origin.x(); },
      between(-kMaxCoordinate_m, kMaxCoordinate_m));
  keys.real(
      "frame.local_origin_y_m", [](auto& c) -> auto& { return c.frame.local_origin.y(); },
      between(-kMaxCoordinate_m, kMaxCoordinate_m));
  keys.real("frame.x_axis_bearing_deg", ALOFT_FIELD(frame.x_axis_bearing_deg),
            between(-360.0, 360.0));
#undef ALOFT_FIELD
  // The bridge holds after command_timeout_s and hands back after handback_after_s, so the
  // hand-back cannot come first.
  keys.relate("vehicle.handback_after_s", [](const BridgeConfig& config) -> Reason {
    if (config.vehicle.handback_after_s < config.vehicle.command_timeout_s)
      return "must be >= vehicle.command_timeout_s (" +
             real_text(config.vehicle.command_timeout_s) + "), got " +
             real_text(config.vehicle.handback_after_s);
    return std::nullopt;
  });
  return keys;
}

const KeyTable& key_table() {
  static const KeyTable table = build_key_table();
  return table;
}

}  // namespace

std::string BridgeConfigError::to_string() const {
  return yaml_reading::located_message(file, line, key_path, reason,
                                       yaml_reading::EmptyReason::separator_kept);
}

BridgeConfigResult parse_bridge_config(const std::string& yaml_text, const std::string& file_name,
                                       const BridgeConfig& base) {
  return key_table().parse<BridgeConfigResult>(yaml_text, file_name, base);
}

BridgeConfigResult load_bridge_config_file(const std::string& path, const BridgeConfig& base) {
  return key_table().load_file<BridgeConfigResult>(path, base);
}

BridgeConfigResult apply_bridge_overrides(const BridgeConfig& base,
                                          const std::vector<std::string>& overrides) {
  return key_table().apply_overrides<BridgeConfigResult>(base, overrides);
}

std::vector<BridgeConfigEntry> list_bridge_config(const BridgeConfig& config) {
  std::vector<BridgeConfigEntry> entries;
  for (const KeySpec& key : key_table().keys())
    entries.push_back({key.path, key.type, key.get(config)});
  return entries;
}

std::string link_spec_problem(const std::string& spec) {
  for (const char c : spec) {
    if (c <= 0x20 || c >= 0x7f)
      return "a link spec is printable ASCII without spaces, got " + quote(spec);
  }
  const std::size_t colon = spec.find(':');
  const std::string scheme = spec.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto number = [](std::string_view text, long low, long high) {
    long value = 0;
    const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), value);
    return status == std::errc() && end == text.data() + text.size() && value >= low &&
           value <= high;
  };
  if (scheme == "udp" || scheme == "udpout") {
    const std::size_t last = rest.rfind(':');
    if (last == std::string::npos || last == 0)
      return "expected " + scheme + ":HOST:PORT, got " + quote(spec);
    if (!number(std::string_view(rest).substr(last + 1), 1, 65535))
      return "the port of " + quote(spec) + " is not a number from 1 to 65535";
    return "";
  }
  if (scheme == "serial") {
    if (rest.empty() || rest.front() == ':')
      return "expected serial:DEVICE[:BAUD], got " + quote(spec);
    const std::size_t last = rest.rfind(':');
    if (last != std::string::npos &&
        !number(std::string_view(rest).substr(last + 1), 1, 100'000'000))
      return "the baud rate of " + quote(spec) + " is not a positive number";
    return "";
  }
  return "expected udp:HOST:PORT, udpout:HOST:PORT or serial:DEVICE[:BAUD], got " + quote(spec);
}

HandshakeSettings handshake_settings(const BridgeConfig& config) {
  HandshakeSettings settings;
  settings.autopilot = config.vehicle.autopilot;
  settings.target_system = static_cast<std::uint8_t>(config.mavlink.target_system);
  settings.target_component = static_cast<std::uint8_t>(config.mavlink.target_component);
  settings.request_offboard = config.vehicle.request_offboard;
  settings.arm = config.vehicle.arm;
  settings.stream_before_offboard_s = config.vehicle.stream_before_offboard_s;
  settings.command_timeout_s = config.vehicle.command_timeout_s;
  settings.handback_after_s = config.vehicle.handback_after_s;
  settings.telemetry_timeout_s = config.vehicle.telemetry_timeout_s;
  return settings;
}

FollowerSettings follower_settings(const BridgeConfig& config) {
  return FollowerSettings{config.vehicle.acceptance_radius_m, config.vehicle.command_timeout_s};
}

}  // namespace aloft::mavlink_bridge
