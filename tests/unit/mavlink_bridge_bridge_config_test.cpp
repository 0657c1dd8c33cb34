// Tests of tools/mavlink/bridge_config.hpp: config/aloft-mavlink.yaml against the defaults (every
// key set and commented), the loader's refusals with their located messages (unknown keys, bad
// types, numbers not finite or out of range, bad link specs, relations), --set overrides, and
// files that do not open.
#include "bridge_config.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace aloft::mavlink_bridge {
namespace {

const std::string kShippedFile = std::string(ALOFT_SOURCE_DIR) + "/config/aloft-mavlink.yaml";

std::vector<std::string> messages(const BridgeConfigResult& result) {
  std::vector<std::string> out;
  for (const BridgeConfigError& error : result.errors) out.push_back(error.to_string());
  return out;
}

// The one message of parsing `text`, which must fail with exactly one.
std::string only_error(const std::string& text) {
  const BridgeConfigResult result = parse_bridge_config(text, "t.yaml");
  EXPECT_FALSE(result.config.has_value()) << text;
  EXPECT_EQ(result.errors.size(), 1u) << ::testing::PrintToString(messages(result));
  return result.errors.empty() ? std::string() : result.errors.front().to_string();
}

std::string override_error(const std::vector<std::string>& sets) {
  const BridgeConfigResult result = apply_bridge_overrides(BridgeConfig{}, sets);
  EXPECT_FALSE(result.config.has_value());
  EXPECT_EQ(result.errors.size(), 1u) << ::testing::PrintToString(messages(result));
  return result.errors.empty() ? std::string() : result.errors.front().to_string();
}

std::vector<std::pair<std::string, std::string>> values(const BridgeConfig& config) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const BridgeConfigEntry& entry : list_bridge_config(config))
    out.emplace_back(entry.key, entry.value);
  return out;
}

// Every key away from its default.
BridgeConfig everything_changed() {
  const BridgeConfigResult changed =
      apply_bridge_overrides(BridgeConfig{}, {"mavlink.link=udpout:10.0.0.2:14555",
                                              "system_id=9",
                                              "component_id=190",
                                              "target_system=3",
                                              "target_component=0",
                                              "heartbeat_rate_hz=2",
                                              "autopilot=ardupilot",
                                              "setpoint_rate_hz=30",
                                              "altitude_m=35",
                                              "acceptance_radius_m=2.5",
                                              "request_offboard=true",
                                              "arm=true",
                                              "stream_before_offboard_s=2",
                                              "command_timeout_s=0.8",
                                              "handback_after_s=20",
                                              "telemetry_timeout_s=1.5",
                                              "handback_on_exit=false",
                                              "origin=local",
                                              "local_origin_x_m=-12.5",
                                              "local_origin_y_m=40",
                                              "x_axis_bearing_deg=0"});
  EXPECT_TRUE(changed.config.has_value()) << ::testing::PrintToString(messages(changed));
  return changed.config.value_or(BridgeConfig{});
}

TEST(BridgeConfigShipped, TheFileReadsBackToTheDefaultsAndSetsEveryKey) {
  const BridgeConfig changed = everything_changed();
  const auto defaults = values(BridgeConfig{});
  const auto different = values(changed);
  ASSERT_EQ(defaults.size(), different.size());
  ASSERT_EQ(defaults.size(), 21u);
  for (std::size_t i = 0; i < defaults.size(); ++i)
    EXPECT_NE(defaults[i].second, different[i].second) << defaults[i].first;
  // Read over a config with every key changed, the file must put every one back.
  const BridgeConfigResult loaded = load_bridge_config_file(kShippedFile, changed);
  ASSERT_TRUE(loaded.config.has_value()) << ::testing::PrintToString(messages(loaded));
  EXPECT_EQ(values(*loaded.config), defaults);
}

TEST(BridgeConfigShipped, EveryKeyLineHasAComment) {
  std::ifstream in(kShippedFile);
  std::set<std::string> commented;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  ", 0) != 0) continue;  // keys sit under their group
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string name = line.substr(2, colon - 2);
    if (line.find('#') != std::string::npos) commented.insert(name);
  }
  for (const BridgeConfigEntry& entry : list_bridge_config(BridgeConfig{})) {
    const std::string name = entry.key.substr(entry.key.find('.') + 1);
    EXPECT_TRUE(commented.count(name)) << entry.key << " has no commented line";
  }
}

TEST(BridgeConfigDefaults, AsDesigned) {
  const BridgeConfig c;
  EXPECT_EQ(c.mavlink.link, "udp:0.0.0.0:14540");
  EXPECT_EQ(c.mavlink.system_id, 1);
  EXPECT_EQ(c.mavlink.component_id, 191);
  EXPECT_EQ(c.mavlink.target_system, 1);
  EXPECT_EQ(c.mavlink.target_component, 1);
  EXPECT_EQ(c.mavlink.heartbeat_rate_hz, 1.0);
  EXPECT_EQ(c.vehicle.autopilot, Autopilot::px4);
  EXPECT_EQ(c.vehicle.setpoint_rate_hz, 20.0);
  EXPECT_EQ(c.vehicle.altitude_m, 20.0);
  EXPECT_EQ(c.vehicle.acceptance_radius_m, 1.0);
  EXPECT_FALSE(c.vehicle.request_offboard);
  EXPECT_FALSE(c.vehicle.arm);
  EXPECT_EQ(c.vehicle.stream_before_offboard_s, 1.0);
  EXPECT_EQ(c.vehicle.command_timeout_s, 0.5);
  EXPECT_EQ(c.vehicle.handback_after_s, 10.0);
  EXPECT_EQ(c.vehicle.telemetry_timeout_s, 1.0);
  EXPECT_TRUE(c.vehicle.handback_on_exit);
  EXPECT_EQ(c.frame.origin, FrameOrigin::home);
  EXPECT_EQ(c.frame.x_axis_bearing_deg, 90.0);
  const HandshakeSettings h = handshake_settings(everything_changed());
  EXPECT_EQ(h.autopilot, Autopilot::ardupilot);
  EXPECT_EQ(h.target_system, 3);
  EXPECT_EQ(h.target_component, 0);
  EXPECT_TRUE(h.request_offboard);
  EXPECT_TRUE(h.arm);
  EXPECT_EQ(h.handback_after_s, 20.0);
  const FollowerSettings f = follower_settings(everything_changed());
  EXPECT_EQ(f.acceptance_radius_m, 2.5);
  EXPECT_EQ(f.command_timeout_s, 0.8);
}

TEST(BridgeConfigParse, EmptyFilesKeepTheBase) {
  for (const std::string text : {"", "# nothing\n", "\n"}) {
    const BridgeConfigResult result = parse_bridge_config(text, "e.yaml");
    ASSERT_TRUE(result.config.has_value()) << text;
    EXPECT_EQ(values(*result.config), values(BridgeConfig{}));
  }
  const BridgeConfigResult some =
      parse_bridge_config("vehicle:\n  altitude_m: 35.5\nframe:\n  origin: local\n", "s.yaml");
  ASSERT_TRUE(some.config.has_value());
  EXPECT_EQ(some.config->vehicle.altitude_m, 35.5);
  EXPECT_EQ(some.config->frame.origin, FrameOrigin::local);
}

TEST(BridgeConfigRefusals, UnknownKeysWithSuggestions) {
  EXPECT_EQ(only_error("vehicle:\n  altitude_mm: 5\n"),
            "t.yaml:2: vehicle.altitude_mm: unknown key 'altitude_mm' (did you mean "
            "'altitude_m'?)");
  EXPECT_EQ(only_error("mavlink:\n  altitude_m: 5\n"),
            "t.yaml:2: mavlink.altitude_m: unknown key 'altitude_m' in 'mavlink' (did you mean "
            "'vehicle.altitude_m'?)");
  EXPECT_EQ(only_error("frame:\n  bogus: 1\n"),
            "t.yaml:2: frame.bogus: unknown key 'bogus'; known here: origin, local_origin_x_m, "
            "local_origin_y_m, x_axis_bearing_deg");
  EXPECT_EQ(only_error("vehical:\n  arm: true\n"),
            "t.yaml:1: vehical: unknown key 'vehical' (did you mean 'vehicle'?)");
}

TEST(BridgeConfigRefusals, BadTypes) {
  EXPECT_EQ(only_error("vehicle:\n  arm: yes\n"),
            "t.yaml:2: vehicle.arm: expected true or false, got 'yes'");
  EXPECT_EQ(only_error("vehicle:\n  altitude_m: \"20\"\n"),
            "t.yaml:2: vehicle.altitude_m: expected a number, got the string '20'");
  EXPECT_EQ(only_error("vehicle:\n  altitude_m: twenty\n"),
            "t.yaml:2: vehicle.altitude_m: expected a number, got 'twenty'");
  EXPECT_EQ(only_error("vehicle:\n  altitude_m: [1, 2]\n"),
            "t.yaml:2: vehicle.altitude_m: expected a number, got a list");
  EXPECT_EQ(only_error("mavlink:\n  system_id: 1.5\n"),
            "t.yaml:2: mavlink.system_id: expected an integer, got '1.5'");
  EXPECT_EQ(only_error("vehicle:\n  autopilot: apm\n"),
            "t.yaml:2: vehicle.autopilot: expected one of px4 | ardupilot, got 'apm'");
  EXPECT_EQ(only_error("vehicle:\n  arm:\n"),
            "t.yaml:2: vehicle.arm: has no value; leave the key out to keep its default");
  EXPECT_EQ(only_error("vehicle: 5\n"),
            "t.yaml:1: vehicle: expected a map of keys (autopilot, setpoint_rate_hz, altitude_m, "
            "acceptance_radius_m, request_offboard, arm, stream_before_offboard_s, "
            "command_timeout_s, handback_after_s, telemetry_timeout_s, handback_on_exit), got '5'");
  EXPECT_EQ(only_error("- 1\n- 2\n"),
            "t.yaml:1: the top level must be a map of groups (mavlink:, vehicle:, frame:)");
}

TEST(BridgeConfigRefusals, NumbersNotFiniteOrOutOfRange) {
  EXPECT_EQ(only_error("vehicle:\n  setpoint_rate_hz: .nan\n"),
            "t.yaml:2: vehicle.setpoint_rate_hz: must be finite, got .nan");
  EXPECT_EQ(only_error("vehicle:\n  command_timeout_s: .inf\n"),
            "t.yaml:2: vehicle.command_timeout_s: must be finite, got .inf");
  EXPECT_EQ(only_error("vehicle:\n  altitude_m: 1e999\n"),
            "t.yaml:2: vehicle.altitude_m: out of the range of a double, got '1e999'");
  EXPECT_EQ(only_error("vehicle:\n  setpoint_rate_hz: 1\n"),
            "t.yaml:2: vehicle.setpoint_rate_hz: must be >= 2 and <= 100, got 1");
  EXPECT_EQ(only_error("vehicle:\n  altitude_m: 0\n"),
            "t.yaml:2: vehicle.altitude_m: must be > 0 and <= 10000, got 0");
  EXPECT_EQ(only_error("mavlink:\n  heartbeat_rate_hz: 1e9\n"),
            "t.yaml:2: mavlink.heartbeat_rate_hz: must be >= 0.1 and <= 100, got 1e+09");
  EXPECT_EQ(only_error("mavlink:\n  system_id: 0\n"),
            "t.yaml:2: mavlink.system_id: must be 1 to 255, got 0");
  EXPECT_EQ(only_error("mavlink:\n  target_component: 256\n"),
            "t.yaml:2: mavlink.target_component: must be 0 to 255, got 256");
  EXPECT_EQ(only_error("frame:\n  x_axis_bearing_deg: 400\n"),
            "t.yaml:2: frame.x_axis_bearing_deg: must be >= -360 and <= 360, got 400");
}

TEST(BridgeConfigRefusals, LinkSpecs) {
  EXPECT_EQ(only_error("mavlink:\n  link: tcp:1.2.3.4:5\n"),
            "t.yaml:2: mavlink.link: expected udp:HOST:PORT, udpout:HOST:PORT or "
            "serial:DEVICE[:BAUD], got 'tcp:1.2.3.4:5'");
  EXPECT_EQ(link_spec_problem("udp:0.0.0.0:14540"), "");
  EXPECT_EQ(link_spec_problem("udpout:127.0.0.1:14580"), "");
  EXPECT_EQ(link_spec_problem("udp:[::1]:14540"), "");  // whether it opens is open_link's
  EXPECT_EQ(link_spec_problem("serial:/dev/ttyACM0"), "");
  EXPECT_EQ(link_spec_problem("serial:/dev/ttyUSB0:921600"), "");
  EXPECT_EQ(link_spec_problem("udp:14540"), "expected udp:HOST:PORT, got 'udp:14540'");
  EXPECT_EQ(link_spec_problem("udp:host:0"),
            "the port of 'udp:host:0' is not a number from 1 to 65535");
  EXPECT_EQ(link_spec_problem("udpout:host:port"),
            "the port of 'udpout:host:port' is not a number from 1 to 65535");
  EXPECT_EQ(link_spec_problem("serial:"), "expected serial:DEVICE[:BAUD], got 'serial:'");
  EXPECT_EQ(link_spec_problem("serial:/dev/tty:fast"),
            "the baud rate of 'serial:/dev/tty:fast' is not a positive number");
  EXPECT_EQ(link_spec_problem("udp:a b:1"),
            "a link spec is printable ASCII without spaces, got 'udp:a b:1'");
  EXPECT_NE(link_spec_problem(""), "");
}

TEST(BridgeConfigRefusals, StructureDuplicatesRelationsAndAllErrorsInOrder) {
  EXPECT_EQ(only_error("vehicle:\n  arm: true\n  arm: false\n"),
            "t.yaml:3: vehicle.arm: duplicate key 'arm' (first at line 2)");
  EXPECT_EQ(only_error("vehicle:\n  handback_after_s: 0.2\n"),
            "t.yaml:2: vehicle.handback_after_s: must be >= vehicle.command_timeout_s (0.5), got "
            "0.2");
  EXPECT_EQ(only_error("vehicle:\n  arm: true\n---\nvehicle:\n  arm: false\n"),
            "t.yaml:3: a config file holds one YAML document, and a second starts here (or a ',' "
            "outside [ ] or { } stops the parser)");
  EXPECT_NE(only_error("vehicle: [1,\n").find("invalid YAML"), std::string::npos);
  const BridgeConfigResult many = parse_bridge_config(
      "mavlink:\n  system_id: 0\nvehicle:\n  arm: 2\n  altitude_m: -1\nframe:\n  origin: up\n",
      "m.yaml");
  EXPECT_FALSE(many.config.has_value());
  EXPECT_EQ(messages(many), (std::vector<std::string>{
                                "m.yaml:2: mavlink.system_id: must be 1 to 255, got 0",
                                "m.yaml:4: vehicle.arm: expected true or false, got '2'",
                                "m.yaml:5: vehicle.altitude_m: must be > 0 and <= 10000, got -1",
                                "m.yaml:7: frame.origin: expected one of home | local, got 'up'"}));
}

TEST(BridgeConfigOverrides, FullKeysTailsAndTheirRefusals) {
  const BridgeConfigResult set = apply_bridge_overrides(
      BridgeConfig{}, {"vehicle.altitude_m=30", "request_offboard=true", "origin=local",
                       "frame.local_origin_x_m=-7.5", "link=udpout:127.0.0.1:14580"});
  ASSERT_TRUE(set.config.has_value()) << ::testing::PrintToString(messages(set));
  EXPECT_EQ(set.config->vehicle.altitude_m, 30.0);
  EXPECT_TRUE(set.config->vehicle.request_offboard);
  EXPECT_EQ(set.config->frame.origin, FrameOrigin::local);
  EXPECT_EQ(set.config->frame.local_origin.x(), -7.5);
  EXPECT_EQ(set.config->mavlink.link, "udpout:127.0.0.1:14580");
  EXPECT_EQ(override_error({"vehicle.altitude_m=-5"}),
            "--set vehicle.altitude_m=-5: vehicle.altitude_m: must be > 0 and <= 10000, got -5");
  EXPECT_EQ(override_error({"altitude=5"}),
            "--set altitude=5: unknown key 'altitude' (did you mean 'altitude_m'?)");
  EXPECT_EQ(override_error({"vehicle=5"}),
            "--set vehicle=5: 'vehicle' is a group of keys, not a key; give one of its keys");
  EXPECT_EQ(override_error({"altitude_m"}), "--set altitude_m: expected KEY=VALUE");
  EXPECT_EQ(override_error({"setpoint_rate_hz=nan"}),
            "--set setpoint_rate_hz=nan: vehicle.setpoint_rate_hz: expected a number, got 'nan'");
  EXPECT_EQ(override_error({"setpoint_rate_hz=.nan"}),
            "--set setpoint_rate_hz=.nan: vehicle.setpoint_rate_hz: must be finite, got .nan");
  EXPECT_EQ(override_error({"handback_after_s=0.1"}),
            "--set: vehicle.handback_after_s: must be >= vehicle.command_timeout_s (0.5), got 0.1");
  // A later override wins.
  const BridgeConfigResult twice =
      apply_bridge_overrides(BridgeConfig{}, {"altitude_m=10", "altitude_m=12"});
  ASSERT_TRUE(twice.config.has_value());
  EXPECT_EQ(twice.config->vehicle.altitude_m, 12.0);
}

TEST(BridgeConfigFiles, FilesThatDoNotOpenAreNamed) {
  const BridgeConfigResult missing = load_bridge_config_file("/nonexistent/none.yaml");
  EXPECT_FALSE(missing.config.has_value());
  EXPECT_EQ(messages(missing),
            (std::vector<std::string>{"/nonexistent/none.yaml: cannot open: no such file"}));
  const BridgeConfigResult directory = load_bridge_config_file(ALOFT_SOURCE_DIR);
  ASSERT_EQ(directory.errors.size(), 1u);
  EXPECT_NE(directory.errors[0].to_string().find("cannot read: is a directory"), std::string::npos);
}

}  // namespace
}  // namespace aloft::mavlink_bridge
