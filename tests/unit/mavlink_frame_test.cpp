// mavlink/frame: frames as MAVLink 2 writes them (header, cut payload, checksum with CRC_EXTRA,
// sequence numbers, signature), and a parser that takes them in any split, skips and counts
// garbage, bad checksums, ids outside common.xml, common messages aloft does not decode, MAVLink
// 1 frames and unsupported flags, takes payloads longer than its definitions, drops what a
// datagram leaves unfinished, with a key refuses unsigned, wrongly signed and replayed frames,
// and accounts for every byte fed.
#include "frame.hpp"

#include "checksum.hpp"
#include "support/bus_keys.hpp"
#include "support/mavlink_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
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
  for (std::size_t sequence = 0; sequence < samples.size(); ++sequence) {
    const Message& sample = samples[sequence];
    const std::vector<ReceivedFrame> frames = parse(parser, writer.write(sample));
    ASSERT_EQ(frames.size(), 1u) << info_of(sample).name;
    EXPECT_TRUE(frames[0].message == sample) << info_of(sample).name;
    EXPECT_EQ(frames[0].header.message_id, info_of(sample).id);
    EXPECT_EQ(frames[0].header.system_id, 1);
    EXPECT_EQ(frames[0].header.component_id, 191);
    EXPECT_EQ(frames[0].header.sequence, sequence);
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
  for (int frame = 0; frame < 600; ++frame) {
    EXPECT_EQ(writer.write(Heartbeat{})[4], static_cast<std::uint8_t>(frame % 256)) << frame;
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
      for (std::size_t index = 0; index < count; ++index) {
        EXPECT_TRUE(collected.frames[index].message == sample_messages()[index])
            << cut << ' ' << index;
        EXPECT_EQ(collected.frames[index].signature_verified, signing);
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
  for (std::size_t index = 0; index < samples.size(); ++index) {
    const Bytes noise = garbage(index * 7 + 1, static_cast<unsigned>(index));
    garbage_total += noise.size();
    append(stream, noise);
    append(stream, writer.write(samples[index]));
  }
  const Bytes tail = garbage(33, 99);
  append(stream, tail);
  garbage_total += tail.size();

  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), samples.size());
  for (std::size_t index = 0; index < samples.size(); ++index) {
    EXPECT_TRUE(frames[index].message == samples[index]);
  }
  EXPECT_EQ(parser.counts().garbage_bytes, static_cast<long>(garbage_total));
  EXPECT_EQ(parser.counts().refused(), 0);
}

TEST(MavlinkFrame, ABadChecksumSkipsOnlyTheMarker) {
  FrameWriter writer(1, 1);
  Bytes corrupted = writer.write(Attitude{1, 0.5f, 0.25f, 0.125f, 1, 2, 3});
  corrupted[12] ^= 0x40;  // a payload byte
  bool marker_inside = false;
  for (std::size_t at = 1; at < corrupted.size(); ++at) {
    marker_inside = marker_inside || corrupted[at] == kMagicV2 || corrupted[at] == kMagicV1;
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

TEST(MavlinkFrame, AnUnhandledCommonMessageIsCheckedThenSkippedWhole) {
  // SYS_STATUS (id 1, CRC_EXTRA 124): common.xml's, not one of aloft's ten.
  Bytes stream = raw_v2(1, garbage(31, 1), 124);
  FrameWriter writer(1, 1);
  append(stream, writer.write(Heartbeat{}));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(parser.counts().unhandled_message, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, 0);
  EXPECT_NE(parser.last_refusal().find("unhandled msgid 1 (SYS_STATUS) from 1/1"),
            std::string::npos)
      << parser.last_refusal();

  // With another CRC_EXTRA its checksum fails: only the marker is skipped.
  Bytes wrong = raw_v2(1, garbage(31, 1), 125);
  FrameParser second;
  EXPECT_TRUE(parse(second, wrong).empty());
  EXPECT_EQ(second.counts().bad_checksum, 1);
  EXPECT_EQ(second.counts().unhandled_message, 0);
}

TEST(MavlinkFrame, AFalseStartOfAnUnhandledMessageNoLongerEatsTheFramesAfterIt) {
  // Serial noise: a stray marker and a plausible header of SYS_STATUS claiming 40 bytes, then
  // good frames. Its checksum fails, so only its marker is skipped and the frames are found.
  FrameWriter writer(1, 1);
  Bytes stream = {kMagicV2, 40, 0, 0, 0, 1, 1, 1, 0, 0};
  const std::vector<Message> samples = sample_messages();
  for (const Message& sample : samples) append(stream, writer.write(sample));
  FrameParser parser;
  const std::vector<ReceivedFrame> frames = parse(parser, stream);
  ASSERT_EQ(frames.size(), samples.size());
  for (std::size_t index = 0; index < samples.size(); ++index) {
    EXPECT_TRUE(frames[index].message == samples[index]) << index;
  }
  EXPECT_EQ(parser.counts().bad_checksum, 1);
  EXPECT_EQ(parser.counts().garbage_bytes, 9);
  EXPECT_EQ(parser.counts().unhandled_message, 0);
}

TEST(MavlinkFrame, AnIdOutsideCommonXmlSkipsOnlyItsMarkerAsSoonAsItsHeaderIsIn) {
  // Another dialect's message (or noise) cannot have its checksum checked: it is treated as a
  // bad one, decided on the header alone.
  const Bytes unknown = raw_v2(0x012345, {1, 2, 3}, 0);
  for (std::size_t at = 1; at < unknown.size(); ++at) {
    ASSERT_NE(unknown[at], kMagicV2) << "the test's frame must hold no marker after its first";
    ASSERT_NE(unknown[at], kMagicV1);
  }
  FrameParser parser;
  EXPECT_TRUE(parse(parser, Bytes(unknown.begin(), unknown.begin() + 10)).empty());
  EXPECT_EQ(parser.counts().unknown_id, 1);
  EXPECT_EQ(parser.buffered_bytes(), 0u);  // not waiting for the 3 bytes it claims
  EXPECT_EQ(parser.counts().garbage_bytes, 9);
  EXPECT_NE(parser.last_refusal().find("unknown msgid 74565"), std::string::npos)
      << parser.last_refusal();

  Bytes stream = unknown;
  FrameWriter writer(1, 1);
  append(stream, writer.write(Heartbeat{}));
  FrameParser second;
  EXPECT_EQ(parse(second, stream).size(), 1u);
  EXPECT_EQ(second.counts().unknown_id, 1);
  EXPECT_EQ(second.counts().garbage_bytes, static_cast<long>(unknown.size() - 1));
  EXPECT_EQ(second.counts().refused(), 1);
}

TEST(MavlinkFrame, APayloadLongerThanItsMessageIsTakenWithTheExtraBytesIgnored) {
  // A sender with a newer common.xml sends extension fields aloft does not know.
  Heartbeat heartbeat;
  heartbeat.custom_mode = 0x01020304;
  heartbeat.type = kTypeQuadrotor;
  heartbeat.mavlink_version = 3;
  Bytes payload = encode_payload(heartbeat);  // HEARTBEAT has 9 bytes
  for (const std::size_t length : {10u, 40u, 255u}) {
    Bytes longer = payload;
    longer.resize(length, 0x5A);
    FrameParser parser;
    const std::vector<ReceivedFrame> frames = parse(parser, raw_v2(0, longer, 50));
    ASSERT_EQ(frames.size(), 1u) << length << ": " << parser.last_refusal();
    EXPECT_TRUE(frames[0].message == Message{heartbeat}) << length;
    EXPECT_EQ(parser.counts().refused(), 0) << length;
    EXPECT_EQ(parser.counts().garbage_bytes, 0) << length;
  }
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
  for (int byte = 5; byte >= 0; --byte) {
    timestamp = (timestamp << 8) | frame[unsigned_size + 1 + static_cast<std::size_t>(byte)];
  }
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
  for (std::size_t index = 0; index < frames.size(); ++index) {
    EXPECT_TRUE(frames[index].signature_verified);
    EXPECT_TRUE(frames[index].message == sample_messages()[index]);
    EXPECT_EQ(frames[index].header.incompat_flags, kIncompatSigned);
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
  FrameWriter first_stream(1, 1, identity(7, 3));
  EXPECT_EQ(parse(parser, first_stream.write(Heartbeat{}, kNow + 100)).size(), 1u);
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

// Datagrams (udp: links): end_datagram after each.
std::vector<ReceivedFrame> parse_datagram(FrameParser& parser, const Bytes& datagram) {
  std::vector<ReceivedFrame> frames = parse(parser, datagram);
  parser.end_datagram();
  return frames;
}

TEST(MavlinkFrame, ATinyDatagramClaimingALongFrameCannotHoldBackTheNext) {
  FrameWriter writer(1, 1);
  const std::vector<Message> traffic_messages = {Heartbeat{}, Attitude{1, 0.5f, 0.25f, 0.125f},
                                                 LocalPositionNed{7, 1, 2, 3, 4, 5, 6}};
  Bytes traffic;
  for (const Message& message : traffic_messages) append(traffic, writer.write(message));
  ASSERT_LT(traffic.size(), 270u);
  // A stranger's 10 bytes claiming a signed HEARTBEAT of 255 bytes: 280 bytes of frame.
  const Bytes jam = {kMagicV2, 0xFF, kIncompatSigned, 0, 0, 0, 0, 0, 0, 0};

  FrameParser parser;
  EXPECT_TRUE(parse_datagram(parser, jam).empty());
  EXPECT_EQ(parser.counts().truncated_bytes, 10);
  EXPECT_EQ(parser.buffered_bytes(), 0u);
  EXPECT_NE(parser.last_refusal().find("msgid 0 (HEARTBEAT) from 0/0 claiming 255 payload bytes "
                                       "cut short at a datagram's end: 10 bytes dropped"),
            std::string::npos)
      << parser.last_refusal();
  const std::vector<ReceivedFrame> frames = parse_datagram(parser, traffic);
  ASSERT_EQ(frames.size(), traffic_messages.size());
  for (std::size_t index = 0; index < frames.size(); ++index) {
    EXPECT_TRUE(frames[index].message == traffic_messages[index]) << index;
  }
  EXPECT_EQ(parser.counts().truncated_bytes, 10);
  EXPECT_EQ(parser.counts().refused(), 0);

  // The review's datagram, FD FF 01 00 00 00 00 FF FF FF, names an id outside common.xml: its
  // marker is skipped at once, datagram or not.
  FrameParser second;
  EXPECT_TRUE(parse_datagram(second, {0xFD, 0xFF, 0x01, 0, 0, 0, 0, 0xFF, 0xFF, 0xFF}).empty());
  EXPECT_EQ(second.counts().unknown_id, 1);
  EXPECT_EQ(second.counts().garbage_bytes, 9);
  EXPECT_EQ(parse_datagram(second, traffic).size(), traffic_messages.size());

  // Without end_datagram (a byte stream, as a serial link's) the jam holds the traffic back
  // until 280 bytes have come: why datagram links must call it.
  FrameParser stream;
  EXPECT_TRUE(parse(stream, jam).empty());
  EXPECT_TRUE(parse(stream, traffic).empty());
  EXPECT_EQ(stream.buffered_bytes(), jam.size() + traffic.size());
}

TEST(MavlinkFrame, AFrameCutShortAtADatagramsEndIsDroppedNotCompletedByTheNext) {
  // A datagram cut by the receive buffer, or a frame split across two datagrams: no frame is
  // taken from the datagram that only completes it, so confirm_last_sender cannot credit it.
  FrameWriter writer(1, 1);
  const Bytes frame = writer.write(std::get<HomePosition>(sample_messages()[7]));
  const std::size_t half = frame.size() / 2;
  FrameParser parser;
  EXPECT_TRUE(parse_datagram(parser, Bytes(frame.begin(), frame.begin() + half)).empty());
  EXPECT_EQ(parser.counts().truncated_bytes, static_cast<long>(half));
  EXPECT_TRUE(parse_datagram(parser, Bytes(frame.begin() + half, frame.end())).empty());
  EXPECT_EQ(parser.counts().frames_taken, 0);
  // The next whole frame is taken.
  EXPECT_EQ(parse_datagram(parser, writer.write(Heartbeat{})).size(), 1u);
  // A datagram that ends on a frame's end leaves nothing to drop.
  EXPECT_EQ(parser.counts().truncated_bytes, static_cast<long>(half));
  EXPECT_EQ(parser.buffered_bytes(), 0u);
}

TEST(MavlinkFrame, RefusalsAndGarbageTogetherAreCountedByReason) {
  FrameWriter writer(1, 1);
  Bytes stream = garbage(5, 1);
  append(stream, raw_v2(1, {1, 2, 3}, 124));      // unhandled (SYS_STATUS)
  const Bytes unknown = raw_v2(3, {1, 2, 3}, 0);  // an id outside common.xml: the rest is garbage
  ASSERT_EQ(std::count(unknown.begin() + 1, unknown.end(), kMagicV2) +
                std::count(unknown.begin() + 1, unknown.end(), kMagicV1),
            0);
  append(stream, unknown);
  append(stream, raw_v2(0, Bytes(12, 1), 50));     // longer than HEARTBEAT: taken
  append(stream, raw_v1(245, {1, 2}, 130));        // MAVLink 1
  append(stream, raw_v2(245, {1, 2}, 130, 0x80));  // unsupported flags
  append(stream, writer.write(Heartbeat{}));
  Bytes cut = writer.write(Attitude{});
  cut.pop_back();  // the datagram ends before its frame does
  append(stream, cut);
  FrameParser parser;
  EXPECT_EQ(parse_datagram(parser, stream).size(), 2u);
  const ParserCounts& counts = parser.counts();
  EXPECT_EQ(counts.garbage_bytes, 5 + static_cast<long>(unknown.size()) - 1);
  EXPECT_EQ(counts.truncated_bytes, static_cast<long>(cut.size()));
  EXPECT_EQ(counts.unhandled_message, 1);
  EXPECT_EQ(counts.unknown_id, 1);
  EXPECT_EQ(counts.mavlink1, 1);
  EXPECT_EQ(counts.unsupported_flags, 1);
  EXPECT_EQ(counts.bad_checksum, 0);
  EXPECT_EQ(counts.refused(), 4);
  EXPECT_EQ(counts.frames_taken, 2);
}

TEST(MavlinkFrame, TheCountFieldsTableListsEveryCountOnce) {
  ParserCounts counts;
  long value = 1;
  for (const ParserCountField& field : kParserCountFields) counts.*field.count = value++;
  // Each field written once: the values are 1, 2, ..., in the struct's order.
  const std::vector<long> expected = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const std::vector<long> got = {
      counts.frames_taken,  counts.garbage_bytes,     counts.truncated_bytes,
      counts.bad_checksum,  counts.unknown_id,        counts.unhandled_message,
      counts.mavlink1,      counts.unsupported_flags, counts.unsigned_refused,
      counts.bad_signature, counts.replayed};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(counts.refused(), 4 + 5 + 6 + 7 + 8 + 9 + 10 + 11);
  EXPECT_STREQ(kParserCountFields[3].name, "bad_checksum");
  EXPECT_STREQ(kParserCountFields[3].label, "bad checksum");
}

// Where the bytes fed to a parser went, checked one byte at a time.
class Accounting {
 public:
  explicit Accounting(FrameParser& parser) : parser_(parser) {}

  // Feeds `bytes` one at a time. After each, the bytes it let go (the byte fed, plus the
  // buffered bytes it no longer holds) must be exactly the garbage, marker and frame bytes it
  // counted: with no frame taken or refused whole, garbage plus one per bad checksum or unknown
  // id; otherwise the rest lies in those frames, 8 (MAVLink 1's smallest) to 280 bytes each.
  void feed(const Bytes& bytes) {
    for (const std::uint8_t byte : bytes) {
      const ParserCounts before = parser_.counts();
      const long buffered_before = static_cast<long>(parser_.buffered_bytes());
      parser_.feed(Bytes{byte}, kNow, [](const ReceivedFrame&) {});
      ++fed_;
      const ParserCounts& after = parser_.counts();
      const long let_go = 1 + buffered_before - static_cast<long>(parser_.buffered_bytes());
      const long single_bytes = change(before, after, &ParserCounts::garbage_bytes) +
                                change(before, after, &ParserCounts::bad_checksum) +
                                change(before, after, &ParserCounts::unknown_id);
      const long whole_frames = change(before, after, &ParserCounts::frames_taken) +
                                (after.refused() - before.refused()) -
                                change(before, after, &ParserCounts::bad_checksum) -
                                change(before, after, &ParserCounts::unknown_id);
      const long in_whole_frames = let_go - single_bytes;
      if (whole_frames == 0) {
        ASSERT_EQ(in_whole_frames, 0) << "byte " << fed_;
      } else {
        ASSERT_GE(in_whole_frames, 8 * whole_frames) << "byte " << fed_;
        ASSERT_LE(in_whole_frames, static_cast<long>(kMaxFrameSize_bytes) * whole_frames)
            << "byte " << fed_;
      }
      in_whole_frames_ += in_whole_frames;
    }
  }

  // The datagram's end: what was buffered is dropped, all of it counted.
  void end_datagram() {
    const long buffered = static_cast<long>(parser_.buffered_bytes());
    const long truncated_before = parser_.counts().truncated_bytes;
    parser_.end_datagram();
    ASSERT_EQ(parser_.counts().truncated_bytes - truncated_before, buffered);
    ASSERT_EQ(parser_.buffered_bytes(), 0u);
  }

  // Every byte fed: garbage, a skipped marker, in a frame taken or refused whole, dropped at a
  // datagram's end, or still buffered.
  void expect_all_accounted_for() const {
    const ParserCounts& counts = parser_.counts();
    EXPECT_EQ(fed_, counts.garbage_bytes + counts.bad_checksum + counts.unknown_id +
                        in_whole_frames_ + counts.truncated_bytes +
                        static_cast<long>(parser_.buffered_bytes()));
  }

  long in_whole_frames() const { return in_whole_frames_; }

 private:
  static long change(const ParserCounts& before, const ParserCounts& after,
                     long ParserCounts::*count) {
    return after.*count - before.*count;
  }

  FrameParser& parser_;
  long fed_ = 0;
  long in_whole_frames_ = 0;
};

TEST(MavlinkFrame, RandomBytesNeverCrashAndAreAllAccountedFor) {
  // Random datagrams, a third starting with MAVLink 2's marker and a sixth with MAVLink 1's,
  // and every fifth a sample frame after the noise: with a key (nothing can be taken) and
  // without; as datagrams, and as one stream.
  for (const bool keyed : {true, false}) {
    for (const bool datagrams : {true, false}) {
      std::mt19937 engine(2024);
      FrameParser parser(keyed ? std::optional(key_of(1)) : std::nullopt);
      Accounting accounting(parser);
      FrameWriter writer(1, 1);
      long frames_inserted = 0;
      for (int round = 0; round < 2000; ++round) {
        Bytes bytes(engine() % 64);
        for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
        if (round % 3 == 0 && !bytes.empty()) bytes[0] = kMagicV2;
        if (round % 6 == 1 && !bytes.empty()) bytes[0] = kMagicV1;
        if (round % 5 == 0) {
          append(bytes, writer.write(sample_messages()[engine() % sample_messages().size()]));
          ++frames_inserted;
        }
        accounting.feed(bytes);
        if (datagrams) accounting.end_datagram();
      }
      SCOPED_TRACE(std::string(keyed ? "keyed" : "no key") +
                   (datagrams ? ", datagrams" : ", a stream"));
      accounting.expect_all_accounted_for();
      const ParserCounts& counts = parser.counts();
      EXPECT_GT(counts.garbage_bytes, 0);
      EXPECT_GT(counts.bad_checksum + counts.unknown_id, 0);
      EXPECT_GT(accounting.in_whole_frames(), 0);
      if (keyed) {
        EXPECT_EQ(counts.frames_taken, 0);
        EXPECT_GT(counts.unsigned_refused, 0);
      } else {
        EXPECT_GT(counts.frames_taken, 0);
        EXPECT_LE(counts.frames_taken, frames_inserted);
      }
      if (datagrams) {
        EXPECT_GT(counts.truncated_bytes, 0);
      }
    }
  }
}

}  // namespace
}  // namespace aloft::mavlink
