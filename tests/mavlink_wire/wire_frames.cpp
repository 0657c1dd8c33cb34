// mavlink_wire_frames: aloft's half of the wire test against node-mavlink (check_wire.mjs runs it).
//   write  prints, for each of the ten messages, frames made by aloft's FrameWriter (unsigned with
//          distinctive values, signed with the given key, link id and timestamp, and unsigned with
//          the message's default values so trailing zeros are cut), one JSON object a line: the
//          frame as hex and every field's value as aloft holds it, plus the table's CRC_EXTRA
//          and sizes, for node-mavlink to decode and compare.
//   read   takes JSON lines {"hex": FRAMES, "keyed": BOOL} (frames node-mavlink encoded), feeds
//          each to a fresh FrameParser (with the key when keyed, at the receiver time --now) and
//          prints what it took and what it refused, one JSON object a line.
// Field values go out as JSON numbers that are exactly the float's or integer's value (a float
// widened to double; a 64-bit integer as a decimal string, past JSON's 2^53).
#include "frame.hpp"
#include "message_codec.hpp"

#include "support/mavlink_samples.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace {

using namespace aloft::mavlink;
using nlohmann::json;
using Bytes = std::vector<std::uint8_t>;

constexpr std::uint8_t kSystemId = 42;
constexpr std::uint8_t kComponentId = 191;

std::string hex_of(const Bytes& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t byte : bytes) {
    text.push_back(digits[byte >> 4]);
    text.push_back(digits[byte & 0xF]);
  }
  return text;
}

std::optional<Bytes> bytes_of_hex(const std::string& text) {
  if (text.size() % 2 != 0) return std::nullopt;
  Bytes bytes;
  for (std::size_t i = 0; i < text.size(); i += 2) {
    unsigned value = 0;
    if (std::sscanf(text.c_str() + i, "%2x", &value) != 1) return std::nullopt;
    bytes.push_back(static_cast<std::uint8_t>(value));
  }
  return bytes;
}

double exact(float value) { return static_cast<double>(value); }

// Each message's fields by their common.xml names, written out from the structs themselves (not
// through the codec's definitions), so a field the codec misplaces shows.
json fields_of(const Heartbeat& m) {
  return {{"type", m.type},
          {"autopilot", m.autopilot},
          {"base_mode", m.base_mode},
          {"custom_mode", m.custom_mode},
          {"system_status", m.system_status},
          {"mavlink_version", m.mavlink_version}};
}
json fields_of(const Attitude& m) {
  return {{"time_boot_ms", m.time_boot_ms},  {"roll", exact(m.roll)},
          {"pitch", exact(m.pitch)},         {"yaw", exact(m.yaw)},
          {"rollspeed", exact(m.rollspeed)}, {"pitchspeed", exact(m.pitchspeed)},
          {"yawspeed", exact(m.yawspeed)}};
}
json fields_of(const LocalPositionNed& m) {
  return {{"time_boot_ms", m.time_boot_ms},
          {"x", exact(m.x)},
          {"y", exact(m.y)},
          {"z", exact(m.z)},
          {"vx", exact(m.vx)},
          {"vy", exact(m.vy)},
          {"vz", exact(m.vz)}};
}
json fields_of(const CommandLong& m) {
  return {{"target_system", m.target_system},
          {"target_component", m.target_component},
          {"command", m.command},
          {"confirmation", m.confirmation},
          {"param1", exact(m.param1)},
          {"param2", exact(m.param2)},
          {"param3", exact(m.param3)},
          {"param4", exact(m.param4)},
          {"param5", exact(m.param5)},
          {"param6", exact(m.param6)},
          {"param7", exact(m.param7)}};
}
json fields_of(const CommandAck& m) {
  return {{"command", m.command},
          {"result", m.result},
          {"progress", m.progress},
          {"result_param2", m.result_param2},
          {"target_system", m.target_system},
          {"target_component", m.target_component}};
}
template <typename Setpoint>
json setpoint_fields(const Setpoint& m) {
  return {{"time_boot_ms", m.time_boot_ms},
          {"coordinate_frame", m.coordinate_frame},
          {"type_mask", m.type_mask},
          {"x", exact(m.x)},
          {"y", exact(m.y)},
          {"z", exact(m.z)},
          {"vx", exact(m.vx)},
          {"vy", exact(m.vy)},
          {"vz", exact(m.vz)},
          {"afx", exact(m.afx)},
          {"afy", exact(m.afy)},
          {"afz", exact(m.afz)},
          {"yaw", exact(m.yaw)},
          {"yaw_rate", exact(m.yaw_rate)}};
}
json fields_of(const SetPositionTargetLocalNed& m) {
  json fields = setpoint_fields(m);
  fields["target_system"] = m.target_system;
  fields["target_component"] = m.target_component;
  return fields;
}
json fields_of(const PositionTargetLocalNed& m) { return setpoint_fields(m); }
json fields_of(const HomePosition& m) {
  return {{"latitude", m.latitude},
          {"longitude", m.longitude},
          {"altitude", m.altitude},
          {"x", exact(m.x)},
          {"y", exact(m.y)},
          {"z", exact(m.z)},
          {"q", {exact(m.q[0]), exact(m.q[1]), exact(m.q[2]), exact(m.q[3])}},
          {"approach_x", exact(m.approach_x)},
          {"approach_y", exact(m.approach_y)},
          {"approach_z", exact(m.approach_z)},
          {"time_usec", std::to_string(m.time_usec)}};
}
json fields_of(const ExtendedSysState& m) {
  return {{"vtol_state", m.vtol_state}, {"landed_state", m.landed_state}};
}
json fields_of(const StatusText& m) {
  return {{"severity", m.severity}, {"text", m.text}, {"id", m.id}, {"chunk_seq", m.chunk_seq}};
}

json fields_of(const Message& message) {
  return std::visit([](const auto& m) { return fields_of(m); }, message);
}

json frame_line(const Message& message, const Bytes& frame, const char* variant) {
  const MessageInfo& info = info_of(message);
  return {{"variant", variant},
          {"name", info.name},
          {"id", info.id},
          {"crc_extra", info.crc_extra},
          {"base_size_bytes", info.base_size_bytes},
          {"size_bytes", info.size_bytes},
          {"system_id", kSystemId},
          {"component_id", kComponentId},
          {"sequence", frame[4]},
          {"payload_length", frame[1]},
          {"hex", hex_of(frame)},
          {"fields", fields_of(message)}};
}

std::optional<aloft::bus::BusKey> key_of_hex(const std::string& hex) {
  const std::optional<Bytes> bytes = bytes_of_hex(hex);
  if (!bytes || bytes->size() != aloft::bus::kKeySize_bytes) return std::nullopt;
  std::array<std::uint8_t, aloft::bus::kKeySize_bytes> key{};
  std::copy(bytes->begin(), bytes->end(), key.begin());
  return aloft::bus::BusKey(key);
}

int write_frames(const aloft::bus::BusKey& key, std::uint8_t link_id, std::uint64_t timestamp) {
  FrameWriter plain(kSystemId, kComponentId);
  FrameWriter signing(kSystemId, kComponentId, SigningIdentity{key, link_id});
  const std::vector<Message> samples = aloft::mavlink::test::sample_messages();
  std::uint64_t expected_timestamp = timestamp;
  for (const Message& message : samples) {
    std::cout << frame_line(message, plain.write(message), "unsigned").dump() << '\n';
    json line = frame_line(message, signing.write(message, timestamp), "signed");
    line["link_id"] = link_id;
    line["timestamp"] = expected_timestamp++;  // SenderClock: strictly increasing
    std::cout << line.dump() << '\n';
  }
  // Each message at its defaults: mostly zeros, so the payload is cut.
  for (const Message& sample : samples) {
    const Message defaults =
        std::visit([](const auto& m) -> Message { return std::decay_t<decltype(m)>{}; }, sample);
    std::cout << frame_line(defaults, plain.write(defaults), "defaults").dump() << '\n';
  }
  return 0;
}

json counts_of(const ParserCounts& counts) {
  return {{"frames_taken", counts.frames_taken},
          {"garbage_bytes", counts.garbage_bytes},
          {"bad_checksum", counts.bad_checksum},
          {"unknown_message", counts.unknown_message},
          {"bad_length", counts.bad_length},
          {"mavlink1", counts.mavlink1},
          {"unsupported_flags", counts.unsupported_flags},
          {"unsigned_refused", counts.unsigned_refused},
          {"bad_signature", counts.bad_signature},
          {"replayed", counts.replayed}};
}

int read_frames(const aloft::bus::BusKey& key, std::uint64_t now_timestamp) {
  std::string text;
  int line_number = 0;
  while (std::getline(std::cin, text)) {
    ++line_number;
    if (text.empty()) continue;
    const json input = json::parse(text, nullptr, false);
    const std::optional<Bytes> bytes =
        input.is_object() && input.contains("hex") && input["hex"].is_string()
            ? bytes_of_hex(input["hex"].get<std::string>())
            : std::nullopt;
    if (!bytes) {
      std::cerr << "mavlink_wire_frames read: line " << line_number
                << ": expected {\"hex\": HEX, \"keyed\": BOOL}\n";
      return 2;
    }
    const bool keyed = input.value("keyed", false);
    FrameParser parser(keyed ? std::optional(key) : std::nullopt);
    json frames = json::array();
    parser.feed(*bytes, now_timestamp, [&](const ReceivedFrame& frame) {
      frames.push_back({{"name", info_of(frame.message).name},
                        {"id", frame.header.message_id},
                        {"system_id", frame.header.system_id},
                        {"component_id", frame.header.component_id},
                        {"sequence", frame.header.sequence},
                        {"incompat_flags", frame.header.incompat_flags},
                        {"signature_verified", frame.signature_verified},
                        {"fields", fields_of(frame.message)}});
    });
    std::cout << json{{"frames", frames},
                      {"counts", counts_of(parser.counts())},
                      {"last_refusal", parser.last_refusal()}}
                     .dump()
              << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft's side of the MAVLink wire test against node-mavlink (tests/mavlink_wire/"
      "check_wire.mjs runs it): `write` prints aloft's frames of every message as JSON lines, "
      "`read` decodes frames given as JSON lines on stdin."};
  app.require_subcommand(1);
  std::string key_hex;
  int link_id = 0;
  std::uint64_t timestamp = 0;
  std::uint64_t now_timestamp = 0;
  CLI::App* write = app.add_subcommand("write", "Print aloft's frames, unsigned and signed");
  write->add_option("--key", key_hex, "Signing key, 64 hex digits")->required();
  write->add_option("--link-id", link_id, "Signature link id")->check(CLI::Range(0, 255));
  write->add_option("--timestamp", timestamp, "First signature timestamp (10 us since 2015)")
      ->required();
  CLI::App* read = app.add_subcommand("read", "Decode frames given as JSON lines on stdin");
  read->add_option("--key", key_hex, "Key of the keyed lines, 64 hex digits")->required();
  read->add_option("--now", now_timestamp, "Receiver time for the replay rule (signature units)")
      ->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }
  const std::optional<aloft::bus::BusKey> key = key_of_hex(key_hex);
  if (!key) {
    std::cerr << "mavlink_wire_frames: --key: '" << key_hex << "' is not 64 hex digits\n";
    return 2;
  }
  if (write->parsed()) return write_frames(*key, static_cast<std::uint8_t>(link_id), timestamp);
  return read_frames(*key, now_timestamp);
}
