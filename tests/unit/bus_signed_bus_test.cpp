// bus/signed_bus over LCM's in-process transport (memq://): what a signing bus sends, what its
// subscribers get, and what it drops and counts, by channel.
#include "signed_bus.hpp"

#include "aloft/vehicle_state_t.hpp"

#include "support/bus_keys.hpp"

#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <string>
#include <vector>

namespace aloft::bus {
namespace {

using test::key_of;

constexpr std::int64_t kNow_us = 1'700'000'000'000'000;  // 2023-11-14
const std::string kChannel = "ALOFT_VEHICLE_STATE";

std::vector<std::uint8_t> bytes_of(const vehicle_state_t& message) { return encode(message); }

// One memq:// LCM: what is published on it comes back to its own subscriptions.
struct Loop {
  lcm::LCM lcm{"memq://"};
  std::int64_t clock_us = kNow_us;
  std::vector<std::vector<std::uint8_t>> wire;      // every message as sent
  std::vector<std::vector<std::uint8_t>> payloads;  // what SignedBus's subscriber got

  // A plain function (subscribeFunction), as SignedBus's own, for UBSan (signed_bus.hpp).
  static void on_raw(const lcm::ReceiveBuffer* buffer, const std::string&, Loop* self) {
    const auto* data = static_cast<const std::uint8_t*>(buffer->data);
    self->wire.emplace_back(data, data + buffer->data_size);
  }
  void deliver() {
    while (lcm.handleTimeout(0) > 0) {
    }
  }
};

SignedBus bus_on(Loop& loop, std::optional<BusKey> key, std::uint8_t link) {
  return SignedBus(loop.lcm, std::move(key), link, [&loop] { return loop.clock_us; });
}

vehicle_state_t finished_at_zero() {
  vehicle_state_t state{};
  state.mode = vehicle_state_t::MODE_FINISHED;
  state.sim_time_s = 0.0;
  return state;
}

TEST(SignedBus, WithAKeyWhatIsPublishedIsSignedAndItsSubscribersGetThePayload) {
  Loop loop;
  ASSERT_TRUE(loop.lcm.good());
  SignedBus bus = bus_on(loop, key_of(1), 5);
  loop.lcm.subscribeFunction(kChannel, &Loop::on_raw, &loop);
  bus.subscribe(kChannel, [&](const std::string&, const std::uint8_t* data, std::size_t size) {
    loop.payloads.emplace_back(data, data + size);
  });
  const vehicle_state_t state = finished_at_zero();
  ASSERT_EQ(bus.publish(kChannel, state), 0);
  loop.deliver();
  ASSERT_EQ(loop.wire.size(), 1u);
  ASSERT_EQ(loop.payloads.size(), 1u);
  EXPECT_EQ(loop.payloads[0], bytes_of(state));
  EXPECT_EQ(loop.wire[0].size(), bytes_of(state).size() + kTrailerSize_bytes);
  const Verified verified = verify(loop.wire[0], kChannel, key_of(1));
  EXPECT_EQ(verified.check, Check::valid);
  EXPECT_EQ(verified.fields.link_id, 5);
  EXPECT_EQ(verified.fields.timestamp, timestamp_of_unix_us(kNow_us));
  EXPECT_EQ(bus.counts().by_channel.at(kChannel).accepted, 1);
}

TEST(SignedBus, UnsignedWronglySignedAndReplayedMessagesAreDroppedAndCountedByChannel) {
  Loop loop;
  SignedBus daemon = bus_on(loop, key_of(1), kLinkAloftd);
  int delivered = 0;
  daemon.subscribe(kChannel,
                   [&](const std::string&, const std::uint8_t*, std::size_t) { ++delivered; });
  daemon.subscribe("ALOFT_MISSION",
                   [&](const std::string&, const std::uint8_t*, std::size_t) { ++delivered; });
  const std::vector<std::uint8_t> forged = bytes_of(finished_at_zero());
  // Unsigned, twice on one channel and once on another.
  loop.lcm.publish(kChannel, forged.data(), static_cast<unsigned>(forged.size()));
  loop.lcm.publish(kChannel, forged.data(), static_cast<unsigned>(forged.size()));
  loop.lcm.publish("ALOFT_MISSION", forged.data(), static_cast<unsigned>(forged.size()));
  // Signed with another key.
  std::vector<std::uint8_t> wrong = forged;
  append_signature(wrong, kChannel, key_of(2), {kLinkTestProbe, timestamp_of_unix_us(kNow_us)});
  loop.lcm.publish(kChannel, wrong.data(), static_cast<unsigned>(wrong.size()));
  // Validly signed, then the same bytes again.
  std::vector<std::uint8_t> good = forged;
  append_signature(good, kChannel, key_of(1), {kLinkAloftSim, timestamp_of_unix_us(kNow_us)});
  loop.lcm.publish(kChannel, good.data(), static_cast<unsigned>(good.size()));
  loop.lcm.publish(kChannel, good.data(), static_cast<unsigned>(good.size()));
  loop.deliver();
  EXPECT_EQ(delivered, 1);
  const BusCounts counts = daemon.counts();
  const ChannelCounts& state = counts.by_channel.at(kChannel);
  EXPECT_EQ(state.unsigned_messages, 2);
  EXPECT_EQ(state.bad_signature, 1);
  EXPECT_EQ(state.replayed, 1);
  EXPECT_EQ(state.accepted, 1);
  EXPECT_EQ(counts.by_channel.at("ALOFT_MISSION").unsigned_messages, 1);
  EXPECT_EQ(counts.total.dropped(), 5);
}

TEST(SignedBus, ASendersTimestampsIncreaseWithinOneTickOfItsClock) {
  // Two messages in one 10 µs of the clock still both pass a receiver's replay rule.
  Loop loop;
  SignedBus sender = bus_on(loop, key_of(1), kLinkAloftSim);
  SignedBus receiver = bus_on(loop, key_of(1), kLinkAloftd);
  int delivered = 0;
  receiver.subscribe(kChannel,
                     [&](const std::string&, const std::uint8_t*, std::size_t) { ++delivered; });
  for (int i = 0; i < 3; ++i) sender.publish(kChannel, finished_at_zero());
  loop.deliver();
  EXPECT_EQ(delivered, 3);
  EXPECT_EQ(receiver.counts().total.replayed, 0);
}

TEST(SignedBus, ACaptureReplayedToAFreshReceiverAMinuteLaterIsRefused) {
  Loop loop;
  std::vector<std::uint8_t> captured = bytes_of(finished_at_zero());
  append_signature(captured, kChannel, key_of(1),
                   {kLinkAloftSim, timestamp_of_unix_us(kNow_us - 61'000'000)});
  SignedBus receiver = bus_on(loop, key_of(1), kLinkAloftd);
  int delivered = 0;
  receiver.subscribe(kChannel,
                     [&](const std::string&, const std::uint8_t*, std::size_t) { ++delivered; });
  loop.lcm.publish(kChannel, captured.data(), static_cast<unsigned>(captured.size()));
  loop.deliver();
  EXPECT_EQ(delivered, 0);
  EXPECT_EQ(receiver.counts().total.replayed, 1);
}

TEST(SignedBus, WithoutAKeyItPublishesUnsignedAndStillReadsASignedBus) {
  Loop loop;
  SignedBus open_bus = bus_on(loop, std::nullopt, kLinkAloftView);
  EXPECT_FALSE(open_bus.signing());
  loop.lcm.subscribeFunction(kChannel, &Loop::on_raw, &loop);
  std::vector<vehicle_state_t> decoded;
  open_bus.subscribe_decoded<vehicle_state_t>(
      kChannel,
      [&](const std::string&, const vehicle_state_t& message) { decoded.push_back(message); });
  vehicle_state_t state = finished_at_zero();
  state.x_m = 12.5;
  open_bus.publish(kChannel, state);  // unsigned: the encoding as it is
  std::vector<std::uint8_t> signed_bytes = bytes_of(state);
  append_signature(signed_bytes, kChannel, key_of(1), {kLinkAloftSim, 1});
  loop.lcm.publish(kChannel, signed_bytes.data(), static_cast<unsigned>(signed_bytes.size()));
  loop.deliver();
  ASSERT_EQ(loop.wire.size(), 2u);
  EXPECT_EQ(loop.wire[0], bytes_of(state));
  ASSERT_EQ(decoded.size(), 2u);  // the signed one decodes exactly too, its trailer cut off
  EXPECT_EQ(decoded[1].x_m, 12.5);
  EXPECT_EQ(open_bus.counts().total.accepted, 2);
  EXPECT_EQ(open_bus.counts().total.dropped(), 0);
}

TEST(SignedBus, ADecodedSubscriptionReportsWhatDoesNotDecode) {
  Loop loop;
  SignedBus bus = bus_on(loop, key_of(1), kLinkAloftd);
  int good = 0;
  std::vector<std::string> invalid;
  bus.subscribe_decoded<vehicle_state_t>(
      kChannel, [&](const std::string&, const vehicle_state_t&) { ++good; },
      [&](const std::string& channel) { invalid.push_back(channel); });
  const std::vector<std::uint8_t> garbage = {1, 2, 3};
  bus.publish_bytes(kChannel, garbage.data(), garbage.size());  // validly signed garbage
  // A state and one byte more, validly signed: not exactly one encoding (bus/lcm_codec.hpp).
  std::vector<std::uint8_t> longer = bytes_of(finished_at_zero());
  longer.push_back(0);
  bus.publish_bytes(kChannel, longer.data(), longer.size());
  bus.publish(kChannel, finished_at_zero());
  loop.deliver();
  EXPECT_EQ(good, 1);
  EXPECT_EQ(invalid, (std::vector<std::string>{kChannel, kChannel}));
}

TEST(SignedBus, DropsAreDescribedByChannelSinceTheLastCounts) {
  BusCounts before, after;
  before.by_channel["ALOFT_COMMAND"].replayed = 1;
  after.by_channel["ALOFT_COMMAND"].replayed = 3;
  after.by_channel["ALOFT_MISSION"].accepted = 9;
  after.by_channel["ALOFT_VEHICLE_STATE"].unsigned_messages = 3;
  after.by_channel["ALOFT_VEHICLE_STATE"].bad_signature = 1;
  EXPECT_EQ(describe_drops(before, after),
            "ALOFT_COMMAND: 2 replayed; ALOFT_VEHICLE_STATE: 3 unsigned, 1 bad signature");
}

}  // namespace
}  // namespace aloft::bus
