// The one LCM codec (bus/lcm_codec.hpp): what it encodes decodes back to the same bytes; bytes
// decode only when they are exactly one encoding — a trailing byte, a cut, another type's
// fingerprint, garbage and a hostile count are refused, each with its reason, and nothing throws.
#include "lcm_codec.hpp"

#include "aloft/command_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

namespace aloft::bus {
namespace {

using Kind = DecodeProblem::Kind;

vehicle_state_t a_vehicle_state() {
  vehicle_state_t state{};
  state.utime = 42;
  state.sim_time_s = 3.5;
  state.x_m = 12.25;
  state.y_m = -7.5;
  state.mode = vehicle_state_t::MODE_FLYING;
  return state;
}

mission_t a_mission(int obstacles) {
  mission_t mission{};
  mission.utime = 7;
  mission.format_version = 1;
  mission.name = "harbour";
  mission.duration_s = 300.0;
  mission.bounds_max_x_m = 100.0;
  mission.bounds_max_y_m = 80.0;
  mission.num_obstacles = obstacles;
  mission.obstacles.resize(static_cast<std::size_t>(obstacles));  // each without vertices
  return mission;
}

command_t a_command() {
  command_t command{};
  command.utime = 9;
  command.sequence = 17;
  command.action = command_t::ACTION_FLY;
  command.num_waypoints = 2;
  command.waypoints.resize(2);
  command.waypoints[0].x_m = 1.0;
  command.waypoints[0].y_m = 3.0;
  command.waypoints[1].x_m = 2.0;
  command.waypoints[1].y_m = 4.0;
  return command;
}

template <typename Message>
void expect_round_trip(const Message& message) {
  const std::vector<std::uint8_t> bytes = encode(message);
  ASSERT_EQ(bytes.size(), static_cast<std::size_t>(message.getEncodedSize()));
  const DecodeResult<Message> decoded = decode<Message>(bytes);
  ASSERT_TRUE(decoded) << decoded.reason();
  EXPECT_EQ(decoded.problem.kind, Kind::none);
  EXPECT_EQ(decoded.reason(), "");
  EXPECT_EQ(encode(*decoded.message), bytes);  // nothing lost on the way
}

TEST(BusLcmCodec, WhatItEncodesDecodesToTheSameBytes) {
  expect_round_trip(a_vehicle_state());
  expect_round_trip(a_mission(3));
  expect_round_trip(a_command());
  score_t score{};
  score.value = 41.75;
  score.finished = true;
  expect_round_trip(score);
  const DecodeResult<vehicle_state_t> state = decode<vehicle_state_t>(encode(a_vehicle_state()));
  ASSERT_TRUE(state);
  EXPECT_EQ(state.message->x_m, 12.25);
  EXPECT_EQ(state.message->y_m, -7.5);
  EXPECT_EQ(state.message->mode, vehicle_state_t::MODE_FLYING);
}

TEST(BusLcmCodec, TrailingBytesAreRefusedWithTheirCount) {
  std::vector<std::uint8_t> bytes = encode(a_vehicle_state());
  const std::size_t exact = bytes.size();
  bytes.push_back(0);
  const DecodeResult<vehicle_state_t> one = decode<vehicle_state_t>(bytes);
  EXPECT_FALSE(one);
  EXPECT_EQ(one.problem.kind, Kind::trailing_bytes);
  EXPECT_EQ(one.problem.used_bytes, exact);
  EXPECT_EQ(one.reason(), "1 trailing byte after a vehicle_state_t");

  std::vector<std::uint8_t> mission = encode(a_mission(1));
  mission.insert(mission.end(), 12, 0xAB);
  EXPECT_EQ(decode<mission_t>(mission).reason(), "12 trailing bytes after a mission_t");
}

TEST(BusLcmCodec, EveryCutIsRefused) {
  const std::vector<std::uint8_t> bytes = encode(a_mission(2));
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    const DecodeResult<mission_t> cut = decode<mission_t>(bytes.data(), length);
    ASSERT_FALSE(cut) << length;
    const Kind expected = length == 0                   ? Kind::no_bytes
                          : length < kFingerprint_bytes ? Kind::too_short
                                                        : Kind::malformed;
    EXPECT_EQ(cut.problem.kind, expected) << length << ": " << cut.reason();
  }
  EXPECT_EQ(decode<mission_t>(bytes.data(), 0).reason(), "no bytes where a mission_t belongs");
  EXPECT_EQ(decode<mission_t>(nullptr, 0).reason(), "no bytes where a mission_t belongs");
  EXPECT_EQ(decode<mission_t>(bytes.data(), 3).reason(),
            "3 bytes, too few for a mission_t's fingerprint");
  EXPECT_EQ(decode<mission_t>(bytes.data(), 20).reason(),
            "not a mission_t of 20 bytes: cut short, or a count or length past its end");
}

TEST(BusLcmCodec, AnotherTypesEncodingIsRefusedByItsFingerprint) {
  const DecodeResult<mission_t> other = decode<mission_t>(encode(a_vehicle_state()));
  EXPECT_FALSE(other);
  EXPECT_EQ(other.problem.kind, Kind::wrong_fingerprint);
  EXPECT_EQ(other.problem.fingerprint, static_cast<std::uint64_t>(vehicle_state_t::getHash()));
  EXPECT_EQ(other.reason().rfind("not a mission_t: fingerprint 0x", 0), 0u) << other.reason();
  EXPECT_EQ(other.reason().size(), std::string("not a mission_t: fingerprint 0x").size() + 16 +
                                       std::string(" (another type, or garbage)").size());
}

// A count read off the wire that asks for far more than the bytes hold (lcmtypes/harden_cpp.cmake
// stops the allocation; the codec reports the refusal, and nothing escapes either way).
TEST(BusLcmCodec, AHostileCountIsRefusedWithoutThrowing) {
  // Where num_obstacles sits: the first byte that differs between 0 and 1 obstacles is its last.
  const std::vector<std::uint8_t> none = encode(a_mission(0));
  const std::vector<std::uint8_t> one = encode(a_mission(1));
  std::size_t differs = 0;
  while (differs < none.size() && none[differs] == one[differs]) ++differs;
  ASSERT_GE(differs, 3u + kFingerprint_bytes);
  ASSERT_LT(differs, none.size());
  const std::size_t count_at = differs - 3;
  for (const std::int32_t count : {std::numeric_limits<std::int32_t>::max(), -1, 1 << 24}) {
    std::vector<std::uint8_t> forged = none;
    const auto value = static_cast<std::uint32_t>(count);
    for (int i = 0; i < 4; ++i)
      forged[count_at + i] = static_cast<std::uint8_t>(value >> (24 - 8 * i));
    DecodeResult<mission_t> decoded;
    EXPECT_NO_THROW(decoded = decode<mission_t>(forged));
    EXPECT_FALSE(decoded) << count;
    EXPECT_EQ(decoded.problem.kind, Kind::malformed) << count << ": " << decoded.reason();
  }
}

// A decoder that throws, as one would from a resize the hardening had missed.
struct throwing_t {
  static std::int64_t getHash() { return 0x0102030405060708; }
  static const char* getTypeName() { return "throwing_t"; }
  int decode(const void*, int, int) { throw std::bad_alloc(); }
};

// A decoder that says it read more than it was given.
struct overreading_t {
  static std::int64_t getHash() { return 0x0102030405060708; }
  static const char* getTypeName() { return "overreading_t"; }
  int decode(const void*, int, int maxlen) { return maxlen + 1; }
};

TEST(BusLcmCodec, ADecoderThatThrowsOrOverreadsIsARefusal) {
  const std::vector<std::uint8_t> bytes = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  DecodeResult<throwing_t> thrown;
  EXPECT_NO_THROW(thrown = decode<throwing_t>(bytes));
  EXPECT_FALSE(thrown);
  EXPECT_EQ(thrown.problem.kind, Kind::out_of_memory);
  EXPECT_EQ(thrown.reason(), "a throwing_t whose counts ask for more memory than there is");
  const DecodeResult<overreading_t> over = decode<overreading_t>(bytes);
  EXPECT_FALSE(over);
  EXPECT_EQ(over.problem.kind, Kind::malformed);
}

TEST(BusLcmCodec, GarbageIsRefused) {
  std::mt19937 engine(16);
  std::uniform_int_distribution<int> size(0, 400), byte(0, 255);
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<std::uint8_t> garbage(static_cast<std::size_t>(size(engine)));
    for (std::uint8_t& b : garbage) b = static_cast<std::uint8_t>(byte(engine));
    EXPECT_FALSE(decode<mission_t>(garbage)) << trial;
    EXPECT_FALSE(decode<command_t>(garbage)) << trial;
  }
}

TEST(BusLcmCodec, ASizeBeyondWhatLcmDecodesIsRefusedBeforeAByteIsRead) {
  const std::uint8_t byte = 0;
  const DecodeResult<mission_t> large = decode<mission_t>(&byte, kMaxDecodable_bytes);
  EXPECT_FALSE(large);
  EXPECT_EQ(large.problem.kind, Kind::too_large);
  EXPECT_EQ(large.reason(),
            "268435456 bytes, too many for a mission_t (LCM takes fewer than 268435456 bytes)");
}

}  // namespace
}  // namespace aloft::bus
