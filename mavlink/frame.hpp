// MAVLink 2 framing: a FrameWriter turns messages into frames for one component (its system and
// component ids, its own sequence numbers, signed when it has a key); a FrameParser finds frames
// in a byte stream, checks each one's checksum and, with a key, its signature and timestamp, and
// counts every byte and frame it refuses, by reason. Wire format (mavlink.io, "Serialization"):
//   0xFD, len, incompat_flags, compat_flags, seq, sysid, compid, msgid (3 bytes, LE),
//   payload (len bytes, trailing zeros cut), checksum (2 bytes, LE),
//   and when incompat_flags has kIncompatSigned: link id, timestamp (6 bytes, LE, 10 µs since
//   2015-01-01), tag (the first 6 bytes of SHA-256 over key, frame up to and including the
//   checksum, link id and timestamp).
// Pure: time is passed in. Each writer or parser belongs to one caller at a time.
#pragma once

#include "message_codec.hpp"
#include "messages.hpp"

#include "bus_key.hpp"
#include "signature.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aloft::mavlink {

constexpr std::uint8_t kMagicV2 = 0xFD;
constexpr std::uint8_t kMagicV1 = 0xFE;
constexpr std::uint8_t kIncompatSigned = 0x01;
constexpr std::size_t kHeaderSize_bytes = 10;  // magic through msgid
constexpr std::size_t kChecksumSize_bytes = 2;
constexpr std::size_t kSignatureSize_bytes = 13;
constexpr std::size_t kMaxFrameSize_bytes =
    kHeaderSize_bytes + 255 + kChecksumSize_bytes + kSignatureSize_bytes;

struct FrameHeader {
  std::uint8_t incompat_flags = 0;
  std::uint8_t compat_flags = 0;
  std::uint8_t sequence = 0;
  std::uint8_t system_id = 0;
  std::uint8_t component_id = 0;
  std::uint32_t message_id = 0;
};

// Signing as MAVLink 2 does it: the key is the 32-byte secret of a key file in the bus's format
// (bus/bus_key.hpp), timestamps are bus::SignatureFields' (10 µs since 2015-01-01).
struct SigningIdentity {
  bus::BusKey key;
  std::uint8_t link_id = 0;
};

class FrameWriter {
 public:
  FrameWriter(std::uint8_t system_id, std::uint8_t component_id,
              std::optional<SigningIdentity> signing = std::nullopt);

  // One frame carrying `message`; the sequence number goes up by one per frame (mod 256).
  // now_timestamp: the sender's clock in signature units (bus::timestamp_of_unix_us), used only
  // when signing, where a bus::SenderClock keeps the timestamps strictly increasing.
  std::vector<std::uint8_t> write(const Message& message, std::uint64_t now_timestamp = 0);

  bool signing() const { return signing_.has_value(); }
  std::uint8_t system_id() const { return system_id_; }
  std::uint8_t component_id() const { return component_id_; }

 private:
  std::uint8_t system_id_, component_id_;
  std::uint8_t sequence_ = 0;
  std::optional<SigningIdentity> signing_;
  bus::SenderClock clock_;
};

// What a FrameParser refused, since it was made. Every byte fed is either part of a taken frame,
// part of a refused frame counted here, skipped (garbage_bytes), or still buffered.
struct ParserCounts {
  long frames_taken = 0;       // handed on
  long garbage_bytes = 0;      // skipped while looking for a start marker
  long bad_checksum = 0;       // a frame whose checksum did not match (its marker is skipped)
  long unknown_message = 0;    // a frame of an id aloft does not know (skipped unchecked)
  long bad_length = 0;         // longer than its message's definition
  long mavlink1 = 0;           // MAVLink 1 frames (0xFE), skipped: aloft speaks MAVLink 2 only
  long unsupported_flags = 0;  // incompatibility flags other than signing
  long unsigned_refused = 0;   // with a key: no signature
  long bad_signature = 0;      // with a key: a tag that is not the key's
  long replayed = 0;           // with a key: not newer than its stream's last, or too old
  long refused() const {
    return bad_checksum + unknown_message + bad_length + mavlink1 + unsupported_flags +
           unsigned_refused + bad_signature + replayed;
  }
};

struct ReceivedFrame {
  FrameHeader header;
  Message message;
  bool signature_verified = false;  // true only with a key
};

class FrameParser {
 public:
  // Without a key every well-formed frame of a known message is taken, signed or not (a
  // signature is then unchecked); with one, only frames validly signed with it whose timestamp
  // passes bus::ReplayGuard for their stream (link id, system id, component id).
  explicit FrameParser(std::optional<bus::BusKey> key = std::nullopt);

  // Feeds bytes as they came (any split: a frame may span calls) and calls `on_frame` for each
  // frame taken, in order. now_timestamp: the receiver's clock in signature units, for the
  // replay rule.
  void feed(std::span<const std::uint8_t> bytes, std::uint64_t now_timestamp,
            const std::function<void(const ReceivedFrame&)>& on_frame);

  const ParserCounts& counts() const { return counts_; }
  // The last refusal in words ("bad checksum on msgid 84 from 1/1"), for logs; empty if none.
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  std::optional<bus::BusKey> key_;
  bus::ReplayGuard replay_guard_;
  std::vector<std::uint8_t> buffer_;
  ParserCounts counts_;
  std::string last_refusal_;
};

}  // namespace aloft::mavlink
