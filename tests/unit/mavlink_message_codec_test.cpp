// mavlink/message_codec: the table holds common.xml's ids, CRC_EXTRA and sizes (for the ten
// aloft decodes recomputed here from the field definitions, as mavgen does; for others spot
// checks), the fields sit where MAVLink 2 puts them (offsets as the mavlink-mappings package
// lists them, and two layouts worked out by hand), every message survives a round trip, short
// payloads read as zero-extended and long ones with the extra bytes ignored.
#include "message_codec.hpp"
#include "message_layout.hpp"

#include "support/mavlink_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace aloft::mavlink {
namespace {

using test::sample_messages;

struct Expected {
  std::uint32_t id;
  const char* name;
  std::uint8_t crc_extra;
  std::uint8_t base_size_bytes;
  std::uint8_t size_bytes;
};

// common.xml's values (mavlink-mappings 1.0.21's MAGIC_NUMBERS and PAYLOAD_LENGTH), in the order
// of Message's alternatives.
const std::vector<Expected> kExpected = {
    {0, "HEARTBEAT", 50, 9, 9},
    {30, "ATTITUDE", 39, 28, 28},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53},
    {85, "POSITION_TARGET_LOCAL_NED", 140, 51, 51},
    {242, "HOME_POSITION", 104, 52, 60},
    {245, "EXTENDED_SYS_STATE", 130, 2, 2},
    {253, "STATUSTEXT", 83, 51, 54},
};

// Each field's offset as mavlink-mappings lists it (its generator's wire order).
const std::map<std::uint32_t, std::vector<std::pair<std::string, std::size_t>>> kOffsets = {
    {0,
     {{"custom_mode", 0},
      {"type", 4},
      {"autopilot", 5},
      {"base_mode", 6},
      {"system_status", 7},
      {"mavlink_version", 8}}},
    {30,
     {{"time_boot_ms", 0},
      {"roll", 4},
      {"pitch", 8},
      {"yaw", 12},
      {"rollspeed", 16},
      {"pitchspeed", 20},
      {"yawspeed", 24}}},
    {32, {{"time_boot_ms", 0}, {"x", 4}, {"y", 8}, {"z", 12}, {"vx", 16}, {"vy", 20}, {"vz", 24}}},
    {76,
     {{"param1", 0},
      {"param2", 4},
      {"param3", 8},
      {"param4", 12},
      {"param5", 16},
      {"param6", 20},
      {"param7", 24},
      {"command", 28},
      {"target_system", 30},
      {"target_component", 31},
      {"confirmation", 32}}},
    {77,
     {{"command", 0},
      {"result", 2},
      {"progress", 3},
      {"result_param2", 4},
      {"target_system", 8},
      {"target_component", 9}}},
    {84,
     {{"time_boot_ms", 0},
      {"x", 4},
      {"y", 8},
      {"z", 12},
      {"vx", 16},
      {"vy", 20},
      {"vz", 24},
      {"afx", 28},
      {"afy", 32},
      {"afz", 36},
      {"yaw", 40},
      {"yaw_rate", 44},
      {"type_mask", 48},
      {"target_system", 50},
      {"target_component", 51},
      {"coordinate_frame", 52}}},
    {85,
     {{"time_boot_ms", 0},
      {"x", 4},
      {"y", 8},
      {"z", 12},
      {"vx", 16},
      {"vy", 20},
      {"vz", 24},
      {"afx", 28},
      {"afy", 32},
      {"afz", 36},
      {"yaw", 40},
      {"yaw_rate", 44},
      {"type_mask", 48},
      {"coordinate_frame", 50}}},
    {242,
     {{"latitude", 0},
      {"longitude", 4},
      {"altitude", 8},
      {"x", 12},
      {"y", 16},
      {"z", 20},
      {"q", 24},
      {"approach_x", 40},
      {"approach_y", 44},
      {"approach_z", 48},
      {"time_usec", 52}}},
    {245, {{"vtol_state", 0}, {"landed_state", 1}}},
    {253, {{"severity", 0}, {"text", 1}, {"id", 51}, {"chunk_seq", 53}}},
};

TEST(MavlinkMessageCodec, TheTableHoldsCommonXmlsIdsNamesCrcExtrasAndSizes) {
  const std::vector<Message> samples = sample_messages();
  ASSERT_EQ(samples.size(), kExpected.size());
  for (std::size_t index = 0; index < samples.size(); ++index) {
    const Expected& expected = kExpected[index];
    const MessageInfo* info = find_message(expected.id);
    ASSERT_NE(info, nullptr) << expected.name;
    EXPECT_TRUE(decodes(expected.id)) << expected.name;
    EXPECT_EQ(&info_of(samples[index]), info) << expected.name;
    EXPECT_EQ(info->id, expected.id);
    EXPECT_STREQ(info->name, expected.name);
    EXPECT_EQ(info->crc_extra, expected.crc_extra) << expected.name;
    EXPECT_EQ(info->base_size_bytes, expected.base_size_bytes) << expected.name;
    EXPECT_EQ(info->size_bytes, expected.size_bytes) << expected.name;
  }
}

TEST(MavlinkMessageCodec, CrcExtraAndSizesFollowFromTheFieldDefinitions) {
  for (const Expected& expected : kExpected) {
    const MessageLayout* layout = layout_of(expected.id);
    ASSERT_NE(layout, nullptr) << expected.name;
    EXPECT_EQ(crc_extra_of(expected.name, *layout), expected.crc_extra) << expected.name;
    EXPECT_EQ(layout->base_size_bytes, expected.base_size_bytes) << expected.name;
    EXPECT_EQ(layout->size_bytes, expected.size_bytes) << expected.name;
  }
}

TEST(MavlinkMessageCodec, FieldsSitAtTheOffsetsOfTheWireOrder) {
  for (const auto& [id, offsets] : kOffsets) {
    const MessageLayout* layout = layout_of(id);
    ASSERT_NE(layout, nullptr) << id;
    ASSERT_EQ(layout->fields.size(), offsets.size()) << id;
    for (std::size_t index = 0; index < offsets.size(); ++index) {
      const auto& [name, offset_bytes] = offsets[index];
      EXPECT_EQ(layout->fields[index].name, name) << id;
      EXPECT_EQ(layout->fields[index].offset_bytes, offset_bytes) << id << ' ' << name;
    }
  }
}

TEST(MavlinkMessageCodec, TheCommonTableHoldsEveryCommonXmlMessageOnceByIncreasingId) {
  const std::span<const MessageInfo> table = common_messages();
  EXPECT_EQ(table.size(), 216u);  // minimal.xml 1, standard.xml 1, common.xml 214
  for (std::size_t index = 1; index < table.size(); ++index) {
    EXPECT_LT(table[index - 1].id, table[index].id) << table[index].name;
  }
  for (const MessageInfo& info : table) {
    EXPECT_EQ(find_message(info.id), &info) << info.name;
    EXPECT_LE(info.base_size_bytes, info.size_bytes) << info.name;
    EXPECT_GT(info.base_size_bytes, 0) << info.name;
  }
  // Spot checks against pymavlink's generated tables (independent of mavlink-mappings).
  const std::vector<Expected> others = {
      {1, "SYS_STATUS", 124, 31, 43},          {22, "PARAM_VALUE", 220, 25, 25},
      {24, "GPS_RAW_INT", 24, 30, 52},         {33, "GLOBAL_POSITION_INT", 104, 28, 28},
      {75, "COMMAND_INT", 158, 35, 35},        {147, "BATTERY_STATUS", 154, 36, 54},
      {148, "AUTOPILOT_VERSION", 178, 60, 78}, {256, "SETUP_SIGNING", 71, 42, 42},
  };
  for (const Expected& expected : others) {
    const MessageInfo* info = find_message(expected.id);
    ASSERT_NE(info, nullptr) << expected.name;
    EXPECT_STREQ(info->name, expected.name);
    EXPECT_EQ(info->crc_extra, expected.crc_extra) << expected.name;
    EXPECT_EQ(info->base_size_bytes, expected.base_size_bytes) << expected.name;
    EXPECT_EQ(info->size_bytes, expected.size_bytes) << expected.name;
  }
}

TEST(MavlinkMessageCodec, CommonMessagesAloftDoesNotDecodeHaveARowButNoDecoder) {
  for (const std::uint32_t id : {1u, 31u, 33u, 75u, 86u, 241u, 254u}) {
    EXPECT_NE(find_message(id), nullptr) << id;
    EXPECT_FALSE(decodes(id)) << id;
    EXPECT_EQ(layout_of(id), nullptr) << id;
    EXPECT_FALSE(decode_payload(id, std::vector<std::uint8_t>(4, 1)).has_value()) << id;
  }
}

TEST(MavlinkMessageCodec, IdsOutsideCommonXmlHaveNoRow) {
  for (const std::uint32_t id : {3u, 8u, 0xABCDu, 0xFFFFFFu, 0x1000000u}) {
    EXPECT_EQ(find_message(id), nullptr) << id;
    EXPECT_FALSE(decodes(id)) << id;
    EXPECT_EQ(layout_of(id), nullptr) << id;
    EXPECT_FALSE(decode_payload(id, std::vector<std::uint8_t>(4, 1)).has_value()) << id;
  }
}

TEST(MavlinkMessageCodec, EveryMessageRoundTrips) {
  for (const Message& message : sample_messages()) {
    const MessageInfo& info = info_of(message);
    const std::vector<std::uint8_t> payload = encode_payload(message);
    EXPECT_EQ(payload.size(), info.size_bytes) << info.name;
    const std::optional<Message> back = decode_payload(info.id, payload);
    ASSERT_TRUE(back.has_value()) << info.name;
    EXPECT_EQ(back->index(), message.index()) << info.name;
    EXPECT_TRUE(*back == message) << info.name;
  }
}

TEST(MavlinkMessageCodec, DefaultMessagesRoundTripToo) {
  // Defaults are not all zero (HEARTBEAT's mavlink_version 3, HOME_POSITION's unit q).
  const std::vector<Message> defaults = {Heartbeat{},
                                         Attitude{},
                                         LocalPositionNed{},
                                         CommandLong{},
                                         CommandAck{},
                                         SetPositionTargetLocalNed{},
                                         PositionTargetLocalNed{},
                                         HomePosition{},
                                         ExtendedSysState{},
                                         StatusText{}};
  for (const Message& message : defaults) {
    const MessageInfo& info = info_of(message);
    const std::optional<Message> back = decode_payload(info.id, encode_payload(message));
    ASSERT_TRUE(back.has_value()) << info.name;
    EXPECT_TRUE(*back == message) << info.name;
  }
}

TEST(MavlinkMessageCodec, HeartbeatBytesByHand) {
  Heartbeat heartbeat;
  heartbeat.custom_mode = 0x04030201;
  heartbeat.type = kTypeOnboardController;
  heartbeat.autopilot = kAutopilotInvalid;
  heartbeat.base_mode = 0x81;
  heartbeat.system_status = kStateStandby;
  heartbeat.mavlink_version = 3;
  const std::vector<std::uint8_t> expected = {0x01, 0x02, 0x03, 0x04, 18, 8, 0x81, 3, 3};
  EXPECT_EQ(encode_payload(heartbeat), expected);
}

TEST(MavlinkMessageCodec, SetPositionTargetLocalNedBytesByHand) {
  SetPositionTargetLocalNed setpoint;
  setpoint.time_boot_ms = 0x11223344;
  setpoint.x = 1.0f;                     // 0x3F800000
  setpoint.y = -2.0f;                    // 0xC0000000
  setpoint.z = 0.5f;                     // 0x3F000000
  setpoint.yaw = 1.5f;                   // 0x3FC00000
  setpoint.yaw_rate = -0.25f;            // 0xBE800000
  setpoint.type_mask = kPositionAndYaw;  // 0x09F8
  setpoint.target_system = 1;
  setpoint.target_component = 0xBF;
  setpoint.coordinate_frame = kFrameLocalNed;
  std::vector<std::uint8_t> expected = {0x44, 0x33, 0x22, 0x11,    // time_boot_ms
                                        0x00, 0x00, 0x80, 0x3F,    // x
                                        0x00, 0x00, 0x00, 0xC0,    // y
                                        0x00, 0x00, 0x00, 0x3F};   // z
  expected.insert(expected.end(), 24, 0x00);                       // vx vy vz afx afy afz
  const std::vector<std::uint8_t> tail = {0x00, 0x00, 0xC0, 0x3F,  // yaw
                                          0x00, 0x00, 0x80, 0xBE,  // yaw_rate
                                          0xF8, 0x09,              // type_mask
                                          0x01, 0xBF, 0x01};  // target system, component; frame
  expected.insert(expected.end(), tail.begin(), tail.end());
  ASSERT_EQ(expected.size(), 53u);
  EXPECT_EQ(encode_payload(setpoint), expected);
}

TEST(MavlinkMessageCodec, CommandAckExtensionsFollowTheBaseFields) {
  CommandAck ack;
  ack.command = 0x0190;  // 400
  ack.result = 4;
  ack.progress = 0x11;
  ack.result_param2 = -2;  // 0xFFFFFFFE
  ack.target_system = 0x22;
  ack.target_component = 0x33;
  const std::vector<std::uint8_t> expected = {0x90, 0x01, 4,    0x11, 0xFE,
                                              0xFF, 0xFF, 0xFF, 0x22, 0x33};
  EXPECT_EQ(encode_payload(ack), expected);
}

TEST(MavlinkMessageCodec, ShortPayloadsReadAsZeroExtended) {
  for (const Message& message : sample_messages()) {
    const MessageInfo& info = info_of(message);
    const std::vector<std::uint8_t> full = encode_payload(message);
    for (std::size_t length = 0; length <= full.size(); ++length) {
      const std::vector<std::uint8_t> cut(full.begin(), full.begin() + length);
      const std::optional<Message> decoded = decode_payload(info.id, cut);
      ASSERT_TRUE(decoded.has_value()) << info.name << ' ' << length;
      std::vector<std::uint8_t> extended = cut;
      extended.resize(full.size(), 0);
      EXPECT_EQ(encode_payload(*decoded), extended) << info.name << ' ' << length;
    }
  }
}

TEST(MavlinkMessageCodec, AMavlink1PayloadLeavesTheExtensionsZero) {
  CommandAck ack;
  ack.command = kCommandNavLand;
  ack.result = kResultAccepted;
  const std::vector<std::uint8_t> base = {kCommandNavLand, 0, kResultAccepted};
  const std::optional<Message> decoded = decode_payload(77, base);
  ASSERT_TRUE(decoded.has_value());
  EXPECT_TRUE(*decoded == Message{ack});
}

TEST(MavlinkMessageCodec, LongerPayloadsAreReadWithTheExtraBytesIgnored) {
  // Extension fields of a newer definition than aloft's: MAVLink 2 says a receiver ignores them.
  for (const Message& message : sample_messages()) {
    const MessageInfo& info = info_of(message);
    std::vector<std::uint8_t> payload = encode_payload(message);
    for (const std::size_t length : {payload.size() + 1, std::size_t{255}}) {
      std::vector<std::uint8_t> longer = payload;
      longer.resize(length, 0xA5);
      const std::optional<Message> decoded = decode_payload(info.id, longer);
      ASSERT_TRUE(decoded.has_value()) << info.name << ' ' << length;
      EXPECT_TRUE(*decoded == message) << info.name << ' ' << length;
    }
  }
}

TEST(MavlinkMessageCodec, StatusTextIsCutAtFiftyBytesAndNeedsNoTerminatorWhenFull) {
  StatusText text;
  text.text = std::string(50, 'a');
  std::vector<std::uint8_t> payload = encode_payload(text);
  EXPECT_EQ(payload[50], 'a');  // the 50th character, no NUL after it
  EXPECT_EQ(std::get<StatusText>(*decode_payload(253, payload)).text, text.text);

  text.text = std::string(60, 'b');
  payload = encode_payload(text);
  EXPECT_EQ(payload.size(), 54u);
  EXPECT_EQ(std::get<StatusText>(*decode_payload(253, payload)).text, std::string(50, 'b'));

  text.text = "short";
  const StatusText back = std::get<StatusText>(*decode_payload(253, encode_payload(text)));
  EXPECT_EQ(back.text, "short");
}

TEST(MavlinkMessageCodec, NonFiniteFloatsPassThroughBitForBit) {
  // The codec carries what it is given; deciding what a NaN setpoint means is its reader's job.
  SetPositionTargetLocalNed setpoint;
  setpoint.x = std::numeric_limits<float>::quiet_NaN();
  setpoint.y = std::numeric_limits<float>::infinity();
  const auto back =
      std::get<SetPositionTargetLocalNed>(*decode_payload(84, encode_payload(setpoint)));
  EXPECT_TRUE(std::isnan(back.x));
  EXPECT_EQ(back.y, std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace aloft::mavlink
