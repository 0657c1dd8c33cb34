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
  for (std::size_t at = 0; at < text.size(); at += 2) {
    unsigned value = 0;
    if (std::sscanf(text.c_str() + at, "%2x", &value) != 1) return std::nullopt;
    bytes.push_back(static_cast<std::uint8_t>(value));
  }
  return bytes;
}

double exact(float value) { return static_cast<double>(value); }

// Each message's fields by their common.xml names, written out from the structs themselves (not
// through the codec's definitions), so a field the codec misplaces shows.
json fields_of(const Heartbeat& message) {
  return {{"type", message.type},
          {"autopilot", message.autopilot},
          {"base_mode", message.base_mode},
          {"custom_mode", message.custom_mode},
          {"system_status", message.system_status},
          {"mavlink_version", message.mavlink_version}};
}
json fields_of(const Attitude& message) {
  return {{"time_boot_ms", message.time_boot_ms},  {"roll", exact(message.roll)},
          {"pitch", exact(message.pitch)},         {"yaw", exact(message.yaw)},
          {"rollspeed", exact(message.rollspeed)}, {"pitchspeed", exact(message.pitchspeed)},
          {"yawspeed", exact(message.yawspeed)}};
}
json fields_of(const LocalPositionNed& message) {
  return {{"time_boot_ms", message.time_boot_ms},
          {"x", exact(message.x)},
          {"y", exact(message.y)},
          {"z", exact(message.z)},
          {"vx", exact(message.vx)},
          {"vy", exact(message.vy)},
          {"vz", exact(message.vz)}};
}
json fields_of(const CommandLong& message) {
  return {{"target_system", message.target_system},
          {"target_component", message.target_component},
          {"command", message.command},
          {"confirmation", message.confirmation},
          {"param1", exact(message.param1)},
          {"param2", exact(message.param2)},
          {"param3", exact(message.param3)},
          {"param4", exact(message.param4)},
          {"param5", exact(message.param5)},
          {"param6", exact(message.param6)},
          {"param7", exact(message.param7)}};
}
json fields_of(const CommandAck& message) {
  return {{"command", message.command},
          {"result", message.result},
          {"progress", message.progress},
          {"result_param2", message.result_param2},
          {"target_system", message.target_system},
          {"target_component", message.target_component}};
}
template <typename Setpoint>
json setpoint_fields(const Setpoint& message) {
  return {{"time_boot_ms", message.time_boot_ms},
          {"coordinate_frame", message.coordinate_frame},
          {"type_mask", message.type_mask},
          {"x", exact(message.x)},
          {"y", exact(message.y)},
          {"z", exact(message.z)},
          {"vx", exact(message.vx)},
          {"vy", exact(message.vy)},
          {"vz", exact(message.vz)},
          {"afx", exact(message.afx)},
          {"afy", exact(message.afy)},
          {"afz", exact(message.afz)},
          {"yaw", exact(message.yaw)},
          {"yaw_rate", exact(message.yaw_rate)}};
}
json fields_of(const SetPositionTargetLocalNed& message) {
  json fields = setpoint_fields(message);
  fields["target_system"] = message.target_system;
  fields["target_component"] = message.target_component;
  return fields;
}
json fields_of(const PositionTargetLocalNed& message) { return setpoint_fields(message); }
json fields_of(const HomePosition& message) {
  return {
      {"latitude", message.latitude},
      {"longitude", message.longitude},
      {"altitude", message.altitude},
      {"x", exact(message.x)},
      {"y", exact(message.y)},
      {"z", exact(message.z)},
      {"q", {exact(message.q[0]), exact(message.q[1]), exact(message.q[2]), exact(message.q[3])}},
      {"approach_x", exact(message.approach_x)},
      {"approach_y", exact(message.approach_y)},
      {"approach_z", exact(message.approach_z)},
      {"time_usec", std::to_string(message.time_usec)}};
}
json fields_of(const ExtendedSysState& message) {
  return {{"vtol_state", message.vtol_state}, {"landed_state", message.landed_state}};
}
json fields_of(const StatusText& message) {
  return {{"severity", message.severity},
          {"text", message.text},
          {"id", message.id},
          {"chunk_seq", message.chunk_seq}};
}

json fields_of(const Message& message) {
  return std::visit([](const auto& alternative) { return fields_of(alternative); }, message);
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
    const Message defaults = std::visit(
        [](const auto& alternative) -> Message { return std::decay_t<decltype(alternative)>{}; },
        sample);
    std::cout << frame_line(defaults, plain.write(defaults), "defaults").dump() << '\n';
  }
  return 0;
}

json counts_of(const ParserCounts& counts) {
  json fields = json::object();
  for (const ParserCountField& field : kParserCountFields) fields[field.name] = counts.*field.count;
  return fields;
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
    parser.end_datagram();  // each line is one datagram's worth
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
