// mavlink/frame: frames as MAVLink 2 writes them (header, cut payload, checksum with CRC_EXTRA,
// sequence numbers, signature), and a parser that takes them in any split, skips and counts
// garbage, bad checksums, unknown ids, long payloads, MAVLink 1 frames and unsupported flags,
// and with a key refuses unsigned, wrongly signed and replayed frames.
#include "frame.hpp"

#include "checksum.hpp"
#include "support/bus_keys.hpp"
#include "support/mavlink_samples.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace aloft::mavlink {
namespace {

using bus::test::key_of;
using test::sample_messages;

using Bytes = std::vector<std::uint8_t>;

// 2023-11-14T22:13:20Z in signature units; the receivers' clock in these tests.
const std::uint64_t kNow = bus::timestamp_of_unix_us(1'700'000'000'000'000);

struct Collected {
  std::vector<ReceivedFrame> frames;
  std::function<void(const ReceivedFrame&)> sink() {
    return [this](const ReceivedFrame& frame) { frames.push_back(frame); };
  }
};

std::vector<ReceivedFrame> parse(FrameParser& parser, const Bytes& bytes,
                                 std::uint64_t now = kNow) {
  Collected collected;
  parser.feed(bytes, now, collected.sink());
  return collected.frames;
}

void append(Bytes& to, const Bytes& bytes) { to.insert(to.end(), bytes.begin(), bytes.end()); }

// A MAVLink 2 frame built by hand, its checksum computed with `crc_extra`.
Bytes raw_v2(std::uint32_t message_id, const Bytes& payload, std::uint8_t crc_extra,
             std::uint8_t incompat_flags = 0, std::uint8_t sequence = 9) {
  Bytes frame = {kMagicV2,
                 static_cast<std::uint8_t>(payload.size()),
                 incompat_flags,
                 0,
                 sequence,
                 1,
                 1,
                 static_cast<std::uint8_t>(message_id),
                 static_cast<std::uint8_t>(message_id >> 8),
                 static_cast<std::uint8_t>(message_id >> 16)};
  frame.reserve(kMaxFrameSize_bytes);  // GCC 12 warns falsely of bounds on a full vector's insert
  append(frame, payload);
  const std::uint16_t checksum = checksum_add(checksum_of(std::span(frame).subspan(1)), crc_extra);
  frame.push_back(static_cast<std::uint8_t>(checksum));
  frame.push_back(static_cast<std::uint8_t>(checksum >> 8));
  return frame;
}

// A MAVLink 1 frame: 0xFE, len, seq, sysid, compid, msgid, payload, checksum.
Bytes raw_v1(std::uint8_t message_id, const Bytes& payload, std::uint8_t crc_extra) {
  Bytes frame = {kMagicV1, static_cast<std::uint8_t>(payload.size()), 3, 1, 1, message_id};
  frame.reserve(kMaxFrameSize_bytes);
  append(frame, payload);
  const std::uint16_t checksum = checksum_add(checksum_of(std::span(frame).subspan(1)), crc_extra);
  frame.push_back(static_cast<std::uint8_t>(checksum));
  frame.push_back(static_cast<std::uint8_t>(checksum >> 8));
  return frame;
}

// Bytes that hold no start marker of either version.
Bytes garbage(std::size_t size, unsigned seed) {
  std::mt19937 engine(seed);
  Bytes bytes;
  while (bytes.size() < size) {
    const auto byte = static_cast<std::uint8_t>(engine());
    if (byte != kMagicV2 && byte != kMagicV1) bytes.push_back(byte);
  }
  return bytes;
}

Bytes all_samples(FrameWriter& writer, std::uint64_t now = kNow) {
  Bytes stream;
  for (const Message& message : sample_messages()) append(stream, writer.write(message, now));
  return stream;
}

SigningIdentity identity(std::uint8_t fill, std::uint8_t link_id) {
  return SigningIdentity{key_of(fill), link_id};
}

TEST(MavlinkFrame, AFrameIsLaidOutAsMavlink2Says) {
  FrameWriter writer(42, 191);
  ExtendedSysState state;
  state.vtol_state = 1;
  state.landed_state = 2;
  const Bytes frame = writer.write(state);
  ASSERT_EQ(frame.size(), kHeaderSize_bytes + 2 + kChecksumSize_bytes);
  const Bytes header = {kMagicV2, 2, 0, 0, 0, 42, 191, 245, 0, 0};
  EXPECT_EQ(Bytes(frame.begin(), frame.begin() + 10), header);
  EXPECT_EQ(frame[10], 1);
  EXPECT_EQ(frame[11], 2);
  const std::uint16_t checksum =
      checksum_add(checksum_of(std::span(frame).subspan(1, 11)), 130);  // CRC_EXTRA of 245
  EXPECT_EQ(frame[12], checksum & 0xFF);
  EXPECT_EQ(frame[13], checksum >> 8);
  EXPECT_FALSE(writer.signing());
  EXPECT_EQ(writer.system_id(), 42);
  EXPECT_EQ(writer.component_id(), 191);
}

TEST(MavlinkFrame, EveryMessageRoundTripsWithItsHeader) {
  FrameWriter writer(1, 191);
  FrameParser parser;
  const std::vector<Message> samples = sample_messages();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::vector<ReceivedFrame> frames = parse(parser, writer.write(samples[i]));
    ASSERT_EQ(frames.size(), 1u) << info_of(samples[i]).name;
    EXPECT_TRUE(frames[0].message == samples[i]) << info_of(samples[i]).name;
    EXPECT_EQ(frames[0].header.message_id, info_of(samples[i]).id);
    EXPECT_EQ(frames[0].header.system_id, 1);
    EXPECT_EQ(frames[0].header.component_id, 191);
    EXPECT_EQ(frames[0].header.sequence, i);
    EXPECT_EQ(frames[0].header.incompat_flags, 0);
    EXPECT_FALSE(frames[0].signature_verified);
  }
  EXPECT_EQ(parser.counts().frames_taken, static_cast<long>(samples.size()));
  EXPECT_EQ(parser.counts().refused(), 0);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_TRUE(parser.last_refusal().empty());
}

TEST(MavlinkFrame, TrailingZerosAreCutButOnePayloadByteStays) {
  FrameWriter writer(1, 1);
  // All zero: one byte kept.
  EXPECT_EQ(writer.write(ExtendedSysState{})[1], 1);
  EXPECT_EQ(writer.write(ExtendedSysState{})[10], 0);
  // HEARTBEAT with its last two fields zero: 9 - 2 bytes.
  Heartbeat heartbeat;
  heartbeat.type = 2;
  heartbeat.system_status = 0;
  heartbeat.mavlink_version = 0;
  const Bytes frame = writer.write(heartbeat);
  EXPECT_EQ(frame[1], 5);
  EXPECT_EQ(frame.size(), kHeaderSize_bytes + 5 + kChecksumSize_bytes);
  // COMMAND_ACK without extensions set goes as its 3 base bytes, as MAVLink 1 would send it.
  CommandAck ack;
  ack.command = kCommandNavLand;
  ack.result = kResultDenied;
  EXPECT_EQ(writer.write(ack)[1], 3);
  // A zero in the middle is kept.
  ack.result = 0;
  ack.target_component = 1;
  EXPECT_EQ(writer.write(ack)[1], 10);

  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, frame);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].message == Message{heartbeat});
}

TEST(MavlinkFrame, AnEmptyPayloadReadsAsAllZero) {
  // node-mavlink, for one, cuts an all-zero payload to nothing.
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, raw_v2(245, {}, 130));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].message == Message{ExtendedSysState{}});
}

TEST(MavlinkFrame, SequenceNumbersCountUpAndWrapAt256) {
  FrameWriter writer(1, 1);
  for (int i = 0; i < 600; ++i) {
    EXPECT_EQ(writer.write(Heartbeat{})[4], static_cast<std::uint8_t>(i % 256)) << i;
  }
}

TEST(MavlinkFrame, AnySplitOfTheStreamGivesTheSameFrames) {
  for (const bool signing : {false, true}) {
    FrameWriter writer(1, 1,
                       signing ? std::optional(identity(3, 2)) : std::optional<SigningIdentity>());
    const Bytes stream = all_samples(writer);
    const std::size_t count = sample_messages().size();
    for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
      FrameParser parser(signing ? std::optional(key_of(3)) : std::nullopt);
      Collected collected;
      parser.feed(std::span(stream).first(cut), kNow, collected.sink());
      parser.feed(std::span(stream).subspan(cut), kNow, collected.sink());
      ASSERT_EQ(collected.frames.size(), count) << "cut at " << cut;
      EXPECT_EQ(parser.counts().refused(), 0) << cut;
      EXPECT_EQ(parser.counts().garbage_bytes, 0) << cut;
      for (std::size_t i = 0; i < count; ++i) {
        EXPECT_TRUE(collected.frames[i].message == sample_messages()[i]) << cut << ' ' << i;
        EXPECT_EQ(collected.frames[i].signature_verified, signing);
      }
    }
    // And byte by byte.
    FrameParser parser(signing ? std::optional(key_of(3)) : std::nullopt);
    Collected collected;
    for (const std::uint8_t byte : stream) parser.feed(Bytes{byte}, kNow, collected.sink());
    EXPECT_EQ(collected.frames.size(), count);
  }
}

TEST(MavlinkFrame, GarbageBetweenFramesIsCountedExactly) {
  FrameWriter writer(1, 1);
  Bytes stream;
  std::size_t garbage_total = 0;
  const std::vector<Message> samples = sample_messages();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Bytes noise = garbage(i * 7 + 1, static_cast<unsigned>(i));
    garbage_total += noise.size();
    append(stream, noise);
    append(stream, writer.write(samples[i]));
  }
  const Bytes tail = garbage(33, 99);
  append(stream, tail);
  garbage_total += tail.size();

  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) EXPECT_TRUE(frames[i].message == samples[i]);
  EXPECT_EQ(parser.counts().garbage_bytes, static_cast<long>(garbage_total));
  EXPECT_EQ(parser.counts().refused(), 0);
}

TEST(MavlinkFrame, ABadChecksumSkipsOnlyTheMarker) {
  FrameWriter writer(1, 1);
  Bytes corrupted = writer.write(Attitude{1, 0.5f, 0.25f, 0.125f, 1, 2, 3});
  corrupted[12] ^= 0x40;  // a payload byte
  bool marker_inside = false;
  for (std::size_t i = 1; i < corrupted.size(); ++i) {
    marker_inside = marker_inside || corrupted[i] == kMagicV2 || corrupted[i] == kMagicV1;
  }
  ASSERT_FALSE(marker_inside) << "the test's frame must hold no marker after its first byte";
  Bytes stream = corrupted;
  append(stream, writer.write(Heartbeat{}));

  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_TRUE(frames[0].message == Message{Heartbeat{}});
  EXPECT_EQ(parser.counts().bad_checksum, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, static_cast<long>(corrupted.size() - 1));
  EXPECT_NE(parser.last_refusal().find("bad checksum on msgid 30 (ATTITUDE) from 1/1"),
            std::string::npos)
      << parser.last_refusal();
}

TEST(MavlinkFrame, AFrameHiddenInsideAFalseStartIsFound) {
  // A stray marker with a length that swallows the real frame: the false start fails its
  // checksum, its marker is skipped, and the real frame inside is taken.
  FrameWriter writer(1, 1);
  const Bytes real = writer.write(LocalPositionNed{7, 1, 2, 3, 4, 5, 6});
  Bytes stream = {kMagicV2, 40, 0, 0, 0, 1, 1, 30, 0, 0};  // claims an ATTITUDE of 40 bytes
  append(stream, real);
  append(stream, garbage(40, 5));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].header.message_id, 32u);
  EXPECT_EQ(parser.counts().bad_checksum, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, 9 + 40);
}

TEST(MavlinkFrame, AnUnknownIdIsSkippedWhole) {
  Bytes stream = raw_v2(1, garbage(31, 1), 124);  // SYS_STATUS: not one of aloft's
  append(stream, raw_v2(0x012345, garbage(20, 2), 0));
  FrameWriter writer(1, 1);
  append(stream, writer.write(Heartbeat{}));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(parser.counts().unknown_message, 2);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_NE(parser.last_refusal().find("msgid 74565"), std::string::npos) << parser.last_refusal();
}

TEST(MavlinkFrame, APayloadLongerThanItsMessageIsRefused) {
  FrameParser parser;
  Bytes payload = garbage(10, 3);  // HEARTBEAT has 9 bytes
  EXPECT_TRUE(parse(parser, raw_v2(0, payload, 50)).empty());
  EXPECT_EQ(parser.counts().bad_length, 1);
  EXPECT_EQ(parser.counts().bad_checksum, 0);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  payload.pop_back();
  EXPECT_EQ(parse(parser, raw_v2(0, payload, 50)).size(), 1u);
}

TEST(MavlinkFrame, UnsupportedIncompatibilityFlagsAreRefused) {
  FrameParser parser;
  EXPECT_TRUE(parse(parser, raw_v2(245, {1, 2}, 130, 0x02)).empty());
  EXPECT_EQ(parser.counts().unsupported_flags, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
}

TEST(MavlinkFrame, Mavlink1FramesAreRecognisedAndSkipped) {
  const Bytes heartbeat_payload = {0x00, 0x00, 0x04, 0x03, 2, 12, 0x81, 4, 3};
  Bytes stream = raw_v1(0, heartbeat_payload, 50);
  FrameWriter writer(1, 1);
  append(stream, writer.write(Heartbeat{}));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(parser.counts().mavlink1, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_NE(parser.last_refusal().find("MAVLink 1"), std::string::npos);

  // With its checksum broken it is just garbage, every byte of it.
  Bytes broken = raw_v1(0, heartbeat_payload, 50);
  broken.back() ^= 0x01;
  FrameParser second;
  EXPECT_TRUE(parse(second, broken).empty());
  EXPECT_EQ(second.counts().mavlink1, 0);
  EXPECT_EQ(second.counts().garbage_bytes, static_cast<long>(broken.size()));
}

TEST(MavlinkFrame, ASignedFrameCarriesLinkIdTimestampAndTag) {
  FrameWriter writer(1, 191, identity(7, 3));
  EXPECT_TRUE(writer.signing());
  const Bytes frame = writer.write(Heartbeat{}, kNow);
  const std::size_t unsigned_size = frame.size() - kSignatureSize_bytes;
  EXPECT_EQ(frame[2], kIncompatSigned);
  EXPECT_EQ(frame[unsigned_size], 3);  // link id
  std::uint64_t timestamp = 0;
  for (int i = 5; i >= 0; --i) timestamp = (timestamp << 8) | frame[unsigned_size + 1 + i];
  EXPECT_EQ(timestamp, kNow);
  // The next frame in the same 10 µs still gets a newer timestamp.
  const Bytes next = writer.write(Heartbeat{}, kNow);
  EXPECT_EQ(next[unsigned_size + 1], static_cast<std::uint8_t>((kNow + 1) & 0xFF));
}

TEST(MavlinkFrame, SignedFramesVerifyWithTheKey) {
  FrameWriter writer(1, 1, identity(7, 3));
  FrameParser parser(key_of(7));
  const std::vector<ReceivedFrame> frames = parse(parser, all_samples(writer));
  ASSERT_EQ(frames.size(), sample_messages().size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_TRUE(frames[i].signature_verified);
    EXPECT_TRUE(frames[i].message == sample_messages()[i]);
    EXPECT_EQ(frames[i].header.incompat_flags, kIncompatSigned);
  }
  EXPECT_EQ(parser.counts().refused(), 0);
}

TEST(MavlinkFrame, WithoutAKeySignedFramesAreTakenUnchecked) {
  FrameWriter writer(1, 1, identity(7, 3));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, all_samples(writer));
  ASSERT_EQ(frames.size(), sample_messages().size());
  EXPECT_FALSE(frames[0].signature_verified);
}

TEST(MavlinkFrame, AnotherKeysSignatureIsBad) {
  FrameWriter writer(1, 1, identity(8, 3));
  FrameParser parser(key_of(7));
  EXPECT_TRUE(parse(parser, all_samples(writer)).empty());
  EXPECT_EQ(parser.counts().bad_signature, static_cast<long>(sample_messages().size()));
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_NE(parser.last_refusal().find("bad signature"), std::string::npos);
}

TEST(MavlinkFrame, EveryByteOfASignedFrameIsCovered) {
  FrameWriter writer(1, 1, identity(7, 3));
  const Bytes frame = writer.write(std::get<HomePosition>(sample_messages()[7]), kNow);
  for (std::size_t at = 0; at < frame.size(); ++at) {
    Bytes flipped = frame;
    flipped[at] ^= 0x10;
    FrameParser parser(key_of(7));
    EXPECT_TRUE(parse(parser, flipped).empty()) << "byte " << at;
    // After the checksum only the signature can tell.
    if (at >= frame.size() - kSignatureSize_bytes) {
      EXPECT_EQ(parser.counts().bad_signature, 1) << "byte " << at;
    }
  }
}

TEST(MavlinkFrame, UnsignedFramesAreRefusedWithAKey) {
  FrameWriter writer(1, 1);
  FrameParser parser(key_of(7));
  EXPECT_TRUE(parse(parser, all_samples(writer)).empty());
  EXPECT_EQ(parser.counts().unsigned_refused, static_cast<long>(sample_messages().size()));
  EXPECT_EQ(parser.counts().refused(), parser.counts().unsigned_refused);
}

TEST(MavlinkFrame, AReplayedFrameIsRefused) {
  FrameWriter writer(1, 1, identity(7, 3));
  const Bytes first = writer.write(Heartbeat{}, kNow);
  const Bytes second = writer.write(Heartbeat{}, kNow);
  FrameParser parser(key_of(7));
  EXPECT_EQ(parse(parser, first).size(), 1u);
  EXPECT_EQ(parse(parser, second).size(), 1u);
  EXPECT_TRUE(parse(parser, first).empty());   // older than its stream's last
  EXPECT_TRUE(parse(parser, second).empty());  // the same again
  EXPECT_EQ(parser.counts().replayed, 2);
  EXPECT_NE(parser.last_refusal().find("replayed"), std::string::npos);
}

TEST(MavlinkFrame, StreamsAreKeptPerLinkSystemAndComponent) {
  // Another link id, system or component is its own stream with its own timestamps.
  FrameParser parser(key_of(7));
  FrameWriter a(1, 1, identity(7, 3));
  EXPECT_EQ(parse(parser, a.write(Heartbeat{}, kNow + 100)).size(), 1u);
  FrameWriter other_link(1, 1, identity(7, 4));
  FrameWriter other_system(2, 1, identity(7, 3));
  FrameWriter other_component(1, 2, identity(7, 3));
  EXPECT_EQ(parse(parser, other_link.write(Heartbeat{}, kNow)).size(), 1u);
  EXPECT_EQ(parse(parser, other_system.write(Heartbeat{}, kNow)).size(), 1u);
  EXPECT_EQ(parse(parser, other_component.write(Heartbeat{}, kNow)).size(), 1u);
  EXPECT_EQ(parser.counts().replayed, 0);
}

TEST(MavlinkFrame, AnOldCaptureIsRefusedByAFreshReceiver) {
  FrameWriter writer(1, 1, identity(7, 3));
  const Bytes old = writer.write(Heartbeat{}, kNow);
  FrameParser parser(key_of(7));
  EXPECT_TRUE(parse(parser, old, kNow + bus::kNewStreamWindow + 1).empty());
  EXPECT_EQ(parser.counts().replayed, 1);
}

TEST(MavlinkFrame, RefusalsAndGarbageTogetherAreCountedByReason) {
  FrameWriter writer(1, 1);
  Bytes stream = garbage(5, 1);
  append(stream, raw_v2(1, {1, 2, 3}, 0));         // unknown
  append(stream, raw_v2(0, Bytes(12, 1), 50));     // too long
  append(stream, raw_v1(245, {1, 2}, 130));        // MAVLink 1
  append(stream, raw_v2(245, {1, 2}, 130, 0x80));  // unsupported flags
  append(stream, writer.write(Heartbeat{}));
  FrameParser parser;
  EXPECT_EQ(parse(parser, stream).size(), 1u);
  const ParserCounts& counts = parser.counts();
  EXPECT_EQ(counts.garbage_bytes, 5);
  EXPECT_EQ(counts.unknown_message, 1);
  EXPECT_EQ(counts.bad_length, 1);
  EXPECT_EQ(counts.mavlink1, 1);
  EXPECT_EQ(counts.unsupported_flags, 1);
  EXPECT_EQ(counts.bad_checksum, 0);
  EXPECT_EQ(counts.refused(), 4);
  EXPECT_EQ(counts.frames_taken, 1);
}

TEST(MavlinkFrame, RandomBytesNeverCrashAndAreAllAccountedFor) {
  std::mt19937 engine(2024);
  FrameParser parser(key_of(1));
  for (int round = 0; round < 2000; ++round) {
    Bytes bytes(engine() % 64);
    for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
    if (round % 3 == 0 && !bytes.empty()) bytes[0] = kMagicV2;
    parse(parser, bytes);
  }
  EXPECT_EQ(parser.counts().frames_taken, 0);
  EXPECT_GT(parser.counts().garbage_bytes, 0);
}

}  // namespace
}  // namespace aloft::mavlink
