// bus/signature: the trailer signs the channel, the payload, the link id and the timestamp; the
// replay rule takes only what is newer than its stream, and a new stream only when recent.
#include "signature.hpp"

#include "support/bus_keys.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

namespace aloft::bus {
namespace {

using test::key_of;

std::vector<std::uint8_t> payload_of(std::size_t size, unsigned seed) {
  std::mt19937 engine(seed);
  std::vector<std::uint8_t> bytes(size);
  for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
  return bytes;
}

std::vector<std::uint8_t> signed_message(const std::vector<std::uint8_t>& payload,
                                         const std::string& channel, const BusKey& key,
                                         SignatureFields fields) {
  std::vector<std::uint8_t> message = payload;
  append_signature(message, channel, key, fields);
  return message;
}

const std::string kChannel = "ALOFT_VEHICLE_STATE";

TEST(Signature, ASignedMessageVerifiesAndGivesItsPayloadAndFields) {
  const BusKey key = key_of(1);
  const std::vector<std::uint8_t> payload = payload_of(300, 1);
  const std::vector<std::uint8_t> message =
      signed_message(payload, kChannel, key, {7, 0x123456789abcULL});
  ASSERT_EQ(message.size(), payload.size() + kTrailerSize_bytes);
  EXPECT_TRUE(std::equal(payload.begin(), payload.end(), message.begin()));
  const Verified verified = verify(message, kChannel, key);
  EXPECT_EQ(verified.check, Check::valid);
  EXPECT_EQ(verified.payload_size_bytes, payload.size());
  EXPECT_EQ(verified.fields.link_id, 7);
  EXPECT_EQ(verified.fields.timestamp, 0x123456789abcULL);
}

TEST(Signature, AnEmptyPayloadIsSignedToo) {
  const BusKey key = key_of(1);
  const Verified verified = verify(signed_message({}, kChannel, key, {1, 5}), kChannel, key);
  EXPECT_EQ(verified.check, Check::valid);
  EXPECT_EQ(verified.payload_size_bytes, 0u);
}

TEST(Signature, AnyFlippedBitMakesABadSignature) {
  // Every bit of payload and trailer but the marker's (a flipped marker makes it unsigned).
  const BusKey key = key_of(1);
  const std::vector<std::uint8_t> message =
      signed_message(payload_of(40, 2), kChannel, key, {3, 1'000'000});
  const std::size_t marker_at = message.size() - kTrailerSize_bytes;
  for (std::size_t byte = 0; byte < message.size(); ++byte) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> flipped = message;
      flipped[byte] ^= static_cast<std::uint8_t>(1 << bit);
      const Check check = verify(flipped, kChannel, key).check;
      if (byte >= marker_at && byte < marker_at + kTrailerMarker.size()) {
        EXPECT_EQ(check, Check::unsigned_message) << byte << ':' << bit;
      } else {
        EXPECT_EQ(check, Check::bad_signature) << byte << ':' << bit;
      }
    }
  }
}

TEST(Signature, AnotherKeyOrAnotherChannelMakesABadSignature) {
  const BusKey key = key_of(1);
  const std::vector<std::uint8_t> message =
      signed_message(payload_of(64, 3), kChannel, key, {1, 99});
  EXPECT_EQ(verify(message, kChannel, key_of(2)).check, Check::bad_signature);
  EXPECT_EQ(verify(message, "ALOFT_COMMAND", key).check, Check::bad_signature);
  // The channel's length is signed too: moving a byte between channel and payload is caught.
  EXPECT_EQ(verify(message, kChannel + "X", key).check, Check::bad_signature);
}

TEST(Signature, AnUnsignedMessageIsToldFromAWronglySignedOne) {
  const BusKey key = key_of(1);
  const std::vector<std::uint8_t> payload = payload_of(100, 4);
  const Verified verified = verify(payload, kChannel, key);
  EXPECT_EQ(verified.check, Check::unsigned_message);
  EXPECT_EQ(verified.payload_size_bytes, payload.size());
  EXPECT_EQ(verify(std::vector<std::uint8_t>(3, 0), kChannel, key).check, Check::unsigned_message);
}

TEST(Signature, WithoutAKeyTheTrailerIsCutOffAndAnUnsignedMessageLeftWhole) {
  const std::vector<std::uint8_t> payload = payload_of(100, 5);
  EXPECT_EQ(payload_size_bytes(signed_message(payload, kChannel, key_of(9), {1, 1})), 100u);
  EXPECT_EQ(payload_size_bytes(payload), 100u);
}

TEST(Signature, TimestampsAreTensOfMicrosecondsSince2015) {
  EXPECT_EQ(timestamp_of_unix_us(kEpoch_unix_us), 0u);
  EXPECT_EQ(timestamp_of_unix_us(kEpoch_unix_us + 1'000'000), 100'000u);
  EXPECT_EQ(timestamp_of_unix_us(0), 0u);  // before the epoch: clamped
  EXPECT_EQ(timestamp_of_unix_us(INT64_MAX), kMaxTimestamp);
}

constexpr std::uint64_t kNow = 300'000'000'000;  // about 2024, in 10 µs

TEST(ReplayGuard, ANewerMessageOfAStreamIsTakenTheSameOrAnOlderOneRefused) {
  ReplayGuard guard;
  EXPECT_TRUE(guard.accept({1, kNow}, kChannel, kNow));
  EXPECT_FALSE(guard.accept({1, kNow}, kChannel, kNow));      // replayed
  EXPECT_FALSE(guard.accept({1, kNow - 1}, kChannel, kNow));  // reordered, older
  EXPECT_TRUE(guard.accept({1, kNow + 1}, kChannel, kNow));
  EXPECT_FALSE(guard.accept({1, kNow}, kChannel, kNow + 10));  // older than the last taken
}

TEST(ReplayGuard, StreamsAreByLinkIdAndChannel) {
  ReplayGuard guard;
  EXPECT_TRUE(guard.accept({1, kNow}, kChannel, kNow));
  EXPECT_TRUE(guard.accept({2, kNow}, kChannel, kNow));
  EXPECT_TRUE(guard.accept({1, kNow}, "ALOFT_MISSION", kNow));
  EXPECT_EQ(guard.streams(), 3u);
}

TEST(ReplayGuard, ANewStreamMoreThanAMinuteOlderThanTheClockIsRefused) {
  ReplayGuard guard;
  EXPECT_FALSE(guard.accept({1, kNow - kNewStreamWindow - 1}, kChannel, kNow));
  EXPECT_TRUE(guard.accept({1, kNow - kNewStreamWindow}, kChannel, kNow));
}

TEST(ReplayGuard, ANewStreamMoreThanAMinuteOlderThanTheNewestTakenIsRefused) {
  // The receiver's clock may lag the senders'; the newest timestamp it took then counts.
  ReplayGuard guard;
  const std::uint64_t ahead = kNow + 10 * kNewStreamWindow;
  EXPECT_TRUE(guard.accept({1, ahead}, kChannel, kNow));
  EXPECT_FALSE(guard.accept({2, ahead - kNewStreamWindow - 1}, kChannel, kNow));
  EXPECT_TRUE(guard.accept({2, ahead - kNewStreamWindow}, kChannel, kNow));
}

TEST(Signature, AMessageSignedByAnotherHmacImplementationVerifies) {
  // tests/fuzz/corpus/bus_signature/ was signed by Python's hmac with the fuzz target's key
  // (0, 1, ..., 31): the format here is the documented one, not only self-consistent.
  const auto read = [](const std::string& name) {
    std::ifstream in(std::string(ALOFT_SOURCE_DIR) + "/tests/fuzz/corpus/bus_signature/" + name,
                     std::ios::binary);
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
  };
  const BusKey key = key_of(0);
  const std::vector<std::uint8_t> good = read("signed_vehicle_state");
  ASSERT_GT(good.size(), 1 + kTrailerSize_bytes);
  const Verified verified = verify(std::span(good).subspan(1), kChannel, key);
  EXPECT_EQ(verified.check, Check::valid);
  EXPECT_EQ(verified.fields.link_id, 2);
  const std::vector<std::uint8_t> wrong = read("wrong_key_vehicle_state");
  EXPECT_EQ(verify(std::span(wrong).subspan(1), kChannel, key).check, Check::bad_signature);
}

TEST(SenderClock, TimestampsStrictlyIncreaseEvenWhenTheClockStandsOrStepsBack) {
  SenderClock clock;
  EXPECT_EQ(clock.next(100), 100u);
  EXPECT_EQ(clock.next(100), 101u);
  EXPECT_EQ(clock.next(50), 102u);
  EXPECT_EQ(clock.next(500), 500u);
}

}  // namespace
}  // namespace aloft::bus
