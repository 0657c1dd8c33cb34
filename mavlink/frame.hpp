// MAVLink 2 framing: a FrameWriter turns messages into frames for one component (its system and
// component ids, its own sequence numbers, signed when it has a key); a FrameParser finds frames
// in a byte stream (or datagrams: end_datagram), checks each one's checksum (of any common.xml
// message: message_codec.hpp's table) and, with a key, its signature and timestamp, hands on the
// ten messages of messages.hpp and counts every byte and frame it refuses, by reason.
// Wire format (mavlink.io, "Serialization"):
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

// What a FrameParser took and refused, since it was made. Every byte fed is part of a frame
// taken, skipped looking for a frame (garbage_bytes), the start marker of a frame refused after
// its header or checksum was read (bad_checksum, unknown_id: one byte each), part of a frame
// refused whole (the other refusals), dropped at a datagram's end (truncated_bytes), or still
// buffered (FrameParser::buffered_bytes()).
struct ParserCounts {
  long frames_taken = 0;       // handed on
  long garbage_bytes = 0;      // skipped while looking for a start marker
  long truncated_bytes = 0;    // left at a datagram's end (end_datagram): a frame cut short
  long bad_checksum = 0;       // a frame whose checksum did not match (its marker is skipped)
  long unknown_id = 0;         // an id common.xml does not have (its marker is skipped)
  long unhandled_message = 0;  // a common.xml message aloft does not decode (skipped whole)
  long mavlink1 = 0;           // MAVLink 1 frames (0xFE), skipped: aloft speaks MAVLink 2 only
  long unsupported_flags = 0;  // incompatibility flags other than signing
  long unsigned_refused = 0;   // with a key: no signature
  long bad_signature = 0;      // with a key: a tag that is not the key's
  long replayed = 0;           // with a key: not newer than its stream's last, or too old
  // Frames refused, for every reason (the byte counts and frames_taken left out).
  long refused() const;
};

// One field of ParserCounts, for code that lists them all (logs, status messages, tests), so
// that a count added to ParserCounts is added here once and reaches all of them.
struct ParserCountField {
  const char* name;   // the field's name: "bad_checksum"
  const char* label;  // for logs: "bad checksum"
  long ParserCounts::*count;
  bool frames_refused;  // a count of refused frames, which refused() adds up
};

inline constexpr std::array kParserCountFields = {
    ParserCountField{"frames_taken", "frames taken", &ParserCounts::frames_taken, false},
    ParserCountField{"garbage_bytes", "garbage bytes", &ParserCounts::garbage_bytes, false},
    ParserCountField{"truncated_bytes", "truncated bytes", &ParserCounts::truncated_bytes, false},
    ParserCountField{"bad_checksum", "bad checksum", &ParserCounts::bad_checksum, true},
    ParserCountField{"unknown_id", "unknown id", &ParserCounts::unknown_id, true},
    ParserCountField{"unhandled_message", "unhandled message", &ParserCounts::unhandled_message,
                     true},
    ParserCountField{"mavlink1", "MAVLink 1", &ParserCounts::mavlink1, true},
    ParserCountField{"unsupported_flags", "unsupported flags", &ParserCounts::unsupported_flags,
                     true},
    ParserCountField{"unsigned_refused", "unsigned", &ParserCounts::unsigned_refused, true},
    ParserCountField{"bad_signature", "bad signature", &ParserCounts::bad_signature, true},
    ParserCountField{"replayed", "replayed", &ParserCounts::replayed, true},
};
static_assert(sizeof(ParserCounts) == kParserCountFields.size() * sizeof(long),
              "kParserCountFields lists every field of ParserCounts");

inline long ParserCounts::refused() const {
  long total = 0;
  for (const ParserCountField& field : kParserCountFields) {
    if (field.frames_refused) total += this->*field.count;
  }
  return total;
}

struct ReceivedFrame {
  FrameHeader header;
  Message message;
  bool signature_verified = false;  // true only with a key
};

class FrameParser {
 public:
  // Without a key every well-formed frame of a message aloft decodes is taken, signed or not (a
  // signature is then unchecked); with one, only frames validly signed with it whose timestamp
  // passes bus::ReplayGuard for their stream (link id, system id, component id).
  explicit FrameParser(std::optional<bus::BusKey> key = std::nullopt);

  // Feeds bytes as they came (any split: a frame may span calls) and calls `on_frame` for each
  // frame taken, in order. now_timestamp: the receiver's clock in signature units, for the
  // replay rule.
  void feed(std::span<const std::uint8_t> bytes, std::uint64_t now_timestamp,
            const std::function<void(const ReceivedFrame&)>& on_frame);

  // Datagram links (Link::datagrams(): udp:, udpout:) call this after feeding each datagram;
  // serial links never do, a frame may span their reads. MAVLink sends whole frames in a
  // datagram, so what is still buffered (a frame cut short, as by a datagram larger than the
  // receive buffer, or a false start whose length runs past the datagram, with whatever
  // followed it) is dropped and counted as truncated_bytes. Then a stranger's tiny datagram
  // that claims a long frame cannot swallow the next datagrams, and every frame taken lies
  // wholly in the datagram just fed (the one Link::confirm_last_sender credits).
  void end_datagram();

  // Bytes held for a frame not yet whole.
  std::size_t buffered_bytes() const { return buffer_.size(); }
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
