#include "frame.hpp"

#include "checksum.hpp"

#include <sodium.h>

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace aloft::mavlink {
namespace {

constexpr std::size_t kTagSize_bytes = 6;
constexpr std::size_t kTimestampSize_bytes = 6;
constexpr std::size_t kV1HeaderSize_bytes = 6;  // magic, len, seq, sysid, compid, msgid

// sodium_init is idempotent and thread-safe; libsodium asks for it before any other call.
void ensure_sodium() {
  static const int status = sodium_init();
  if (status < 0) throw std::runtime_error("libsodium could not be initialised");
}

// MAVLink 2's tag: the first 6 bytes of SHA-256 over the secret key, then the frame from its
// start marker through the checksum, the link id and the timestamp (`signed_bytes`).
std::array<std::uint8_t, kTagSize_bytes> tag_of(const bus::BusKey& key,
                                                std::span<const std::uint8_t> signed_bytes) {
  ensure_sodium();
  crypto_hash_sha256_state state;
  crypto_hash_sha256_init(&state);
  crypto_hash_sha256_update(&state, key.bytes().data(), key.bytes().size());
  crypto_hash_sha256_update(&state, signed_bytes.data(), signed_bytes.size());
  std::array<std::uint8_t, crypto_hash_sha256_BYTES> digest{};
  crypto_hash_sha256_final(&state, digest.data());
  std::array<std::uint8_t, kTagSize_bytes> tag{};
  std::copy_n(digest.begin(), kTagSize_bytes, tag.begin());
  sodium_memzero(&state, sizeof state);
  sodium_memzero(digest.data(), digest.size());
  return tag;
}

// The checksum of a frame: everything after the start marker up to the checksum, then CRC_EXTRA.
std::uint16_t frame_checksum(std::span<const std::uint8_t> after_marker, std::uint8_t crc_extra) {
  return checksum_add(checksum_of(after_marker), crc_extra);
}

std::uint64_t little_endian(std::span<const std::uint8_t> bytes) {
  std::uint64_t value = 0;
  for (std::size_t i = bytes.size(); i-- > 0;) value = (value << 8) | bytes[i];
  return value;
}

// ReplayGuard's stream: MAVLink keeps one timestamp per (link id, system id, component id).
std::string stream_name(std::uint8_t link_id, std::uint8_t system_id, std::uint8_t component_id) {
  return "mavlink link " + std::to_string(link_id) + " from " + std::to_string(system_id) + "/" +
         std::to_string(component_id);
}

std::string about(const FrameHeader& header) {
  std::string text = "msgid " + std::to_string(header.message_id);
  if (const MessageInfo* info = find_message(header.message_id)) {
    text += std::string(" (") + info->name + ")";
  }
  return text + " from " + std::to_string(header.system_id) + "/" +
         std::to_string(header.component_id);
}

FrameHeader header_of(std::span<const std::uint8_t> frame) {
  FrameHeader header;
  header.incompat_flags = frame[2];
  header.compat_flags = frame[3];
  header.sequence = frame[4];
  header.system_id = frame[5];
  header.component_id = frame[6];
  header.message_id = static_cast<std::uint32_t>(little_endian(frame.subspan(7, 3)));
  return header;
}

}  // namespace

FrameWriter::FrameWriter(std::uint8_t system_id, std::uint8_t component_id,
                         std::optional<SigningIdentity> signing)
    : system_id_(system_id), component_id_(component_id), signing_(std::move(signing)) {}

std::vector<std::uint8_t> FrameWriter::write(const Message& message, std::uint64_t now_timestamp) {
  const MessageInfo& info = info_of(message);
  const std::vector<std::uint8_t> payload = encode_payload(message);
  // MAVLink 2 cuts the payload's trailing zeros, but a frame keeps at least one payload byte.
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0) --length;

  std::vector<std::uint8_t> frame;
  frame.reserve(kMaxFrameSize_bytes);
  frame.push_back(kMagicV2);
  frame.push_back(static_cast<std::uint8_t>(length));
  frame.push_back(signing_ ? kIncompatSigned : 0);
  frame.push_back(0);  // compat_flags
  frame.push_back(sequence_++);
  frame.push_back(system_id_);
  frame.push_back(component_id_);
  for (int i = 0; i < 3; ++i) frame.push_back(static_cast<std::uint8_t>(info.id >> (8 * i)));
  frame.insert(frame.end(), payload.begin(), payload.begin() + static_cast<std::ptrdiff_t>(length));
  const std::uint16_t checksum = frame_checksum(std::span(frame).subspan(1), info.crc_extra);
  frame.push_back(static_cast<std::uint8_t>(checksum));
  frame.push_back(static_cast<std::uint8_t>(checksum >> 8));

  if (signing_) {
    frame.push_back(signing_->link_id);
    const std::uint64_t timestamp = clock_.next(now_timestamp);
    for (std::size_t i = 0; i < kTimestampSize_bytes; ++i) {
      frame.push_back(static_cast<std::uint8_t>(timestamp >> (8 * i)));
    }
    const auto tag = tag_of(signing_->key, frame);
    frame.insert(frame.end(), tag.begin(), tag.end());
  }
  return frame;
}

FrameParser::FrameParser(std::optional<bus::BusKey> key) : key_(std::move(key)) {}

namespace {

// What the parser made of the bytes at the front of what it holds.
enum class Outcome {
  need_more,  // a frame may start here: wait for more bytes
  taken,      // a frame, handed on
  refused,    // counted in ParserCounts, `consumed` bytes skipped
  garbage,    // not a frame start: `consumed` bytes skipped as garbage
};

struct Step {
  Outcome outcome = Outcome::need_more;
  std::size_t consumed = 0;
};

// The parser's state that one feed() works on.
struct Parsing {
  const std::optional<bus::BusKey>& key;
  bus::ReplayGuard& replay_guard;
  ParserCounts& counts;
  std::string& last_refusal;
  std::uint64_t now_timestamp;
  std::vector<ReceivedFrame> taken;

  // Refuses the frame at the front, counting it under `count` and saying why.
  Step refuse(long& count, std::string why, std::size_t consumed) {
    ++count;
    last_refusal = std::move(why);
    return {Outcome::refused, consumed};
  }
};

// With a key: the signed frame `frame` (of `header`) verified and new, or the refusal.
std::optional<Step> check_signature(std::span<const std::uint8_t> frame, const FrameHeader& header,
                                    Parsing& parsing) {
  const std::size_t signature_at = frame.size() - kSignatureSize_bytes;
  const std::uint8_t link_id = frame[signature_at];
  const std::uint64_t timestamp =
      little_endian(frame.subspan(signature_at + 1, kTimestampSize_bytes));
  const auto expected = tag_of(*parsing.key, frame.first(frame.size() - kTagSize_bytes));
  if (sodium_memcmp(expected.data(), frame.data() + frame.size() - kTagSize_bytes,
                    kTagSize_bytes) != 0) {
    return parsing.refuse(parsing.counts.bad_signature,
                          "bad signature on " + about(header) + " link " + std::to_string(link_id),
                          frame.size());
  }
  const bus::SignatureFields fields{link_id, timestamp};
  if (!parsing.replay_guard.accept(fields,
                                   stream_name(link_id, header.system_id, header.component_id),
                                   parsing.now_timestamp)) {
    return parsing.refuse(parsing.counts.replayed,
                          "replayed or stale timestamp " + std::to_string(timestamp) + " on " +
                              about(header) + " link " + std::to_string(link_id),
                          frame.size());
  }
  return std::nullopt;
}

// `rest` begins with MAVLink 2's marker.
Step parse_v2(std::span<const std::uint8_t> rest, Parsing& parsing) {
  if (rest.size() < kHeaderSize_bytes) return {};
  const std::size_t length = rest[1];
  const FrameHeader header = header_of(rest);
  ParserCounts& counts = parsing.counts;
  // Decided on the header alone, so that a stray marker in noise is given up at once: only the
  // marker is skipped, as for a bad checksum (another dialect's message cannot be checked).
  const MessageInfo* info = find_message(header.message_id);
  if (info == nullptr) return parsing.refuse(counts.unknown_id, "unknown " + about(header), 1);
  const bool is_signed = (header.incompat_flags & kIncompatSigned) != 0;
  const std::size_t size =
      kHeaderSize_bytes + length + kChecksumSize_bytes + (is_signed ? kSignatureSize_bytes : 0);
  if (rest.size() < size) return {};

  const std::uint16_t checksum =
      frame_checksum(rest.subspan(1, kHeaderSize_bytes - 1 + length), info->crc_extra);
  if (checksum != little_endian(rest.subspan(kHeaderSize_bytes + length, kChecksumSize_bytes))) {
    // Only the marker is skipped: a real frame may begin inside what looked like this one.
    return parsing.refuse(counts.bad_checksum, "bad checksum on " + about(header), 1);
  }
  if ((header.incompat_flags & ~kIncompatSigned) != 0) {
    return parsing.refuse(counts.unsupported_flags,
                          "unsupported incompatibility flags " +
                              std::to_string(header.incompat_flags) + " on " + about(header),
                          size);
  }
  if (parsing.key) {
    if (!is_signed)
      return parsing.refuse(counts.unsigned_refused, "unsigned " + about(header), size);
    if (const std::optional<Step> refused = check_signature(rest.first(size), header, parsing)) {
      return *refused;
    }
  }
  // A payload longer than aloft's definition holds extension fields newer than it: decoded
  // with them ignored, as MAVLink 2 says.
  std::optional<Message> message =
      decode_payload(header.message_id, rest.subspan(kHeaderSize_bytes, length));
  if (!message) return parsing.refuse(counts.unhandled_message, "unhandled " + about(header), size);
  ++counts.frames_taken;
  parsing.taken.push_back(ReceivedFrame{header, std::move(*message), parsing.key.has_value()});
  return {Outcome::taken, size};
}

// `rest` begins with MAVLink 1's marker. Such frames are recognised only to be skipped whole:
// one of a common.xml id whose checksum holds is counted, anything else is garbage.
Step parse_v1(std::span<const std::uint8_t> rest, Parsing& parsing) {
  if (rest.size() < kV1HeaderSize_bytes) return {};
  const MessageInfo* info = find_message(rest[5]);
  if (info == nullptr) return {Outcome::garbage, 1};
  const std::size_t length = rest[1];
  const std::size_t size = kV1HeaderSize_bytes + length + kChecksumSize_bytes;
  if (rest.size() < size) return {};
  const std::uint16_t checksum =
      frame_checksum(rest.subspan(1, kV1HeaderSize_bytes - 1 + length), info->crc_extra);
  if (checksum != little_endian(rest.subspan(kV1HeaderSize_bytes + length, kChecksumSize_bytes))) {
    return {Outcome::garbage, 1};
  }
  FrameHeader header;
  header.sequence = rest[2];
  header.system_id = rest[3];
  header.component_id = rest[4];
  header.message_id = rest[5];
  return parsing.refuse(parsing.counts.mavlink1, "MAVLink 1 frame, " + about(header), size);
}

// The bytes up to the next start marker of either version.
Step skip_garbage(std::span<const std::uint8_t> rest) {
  const auto marker = std::find_if(rest.begin(), rest.end(), [](std::uint8_t byte) {
    return byte == kMagicV2 || byte == kMagicV1;
  });
  return {Outcome::garbage, static_cast<std::size_t>(marker - rest.begin())};
}

}  // namespace

void FrameParser::feed(std::span<const std::uint8_t> bytes, std::uint64_t now_timestamp,
                       const std::function<void(const ReceivedFrame&)>& on_frame) {
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
  Parsing parsing{key_, replay_guard_, counts_, last_refusal_, now_timestamp, {}};
  std::size_t at = 0;
  while (at < buffer_.size()) {
    const std::span<const std::uint8_t> rest(buffer_.data() + at, buffer_.size() - at);
    const Step step = rest[0] == kMagicV2   ? parse_v2(rest, parsing)
                      : rest[0] == kMagicV1 ? parse_v1(rest, parsing)
                                            : skip_garbage(rest);
    if (step.outcome == Outcome::need_more) break;
    if (step.outcome == Outcome::garbage) counts_.garbage_bytes += static_cast<long>(step.consumed);
    at += step.consumed;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(at));
  // Handed on only once the parser's own state is whole again, so a handler that throws cannot
  // make a frame be delivered twice.
  for (const ReceivedFrame& frame : parsing.taken) on_frame(frame);
}

void FrameParser::end_datagram() {
  if (buffer_.empty()) return;
  counts_.truncated_bytes += static_cast<long>(buffer_.size());
  // The buffer begins with a frame's start that was waiting for the rest of it.
  const std::string what = buffer_[0] == kMagicV2 && buffer_.size() >= kHeaderSize_bytes
                               ? " of " + about(header_of(buffer_)) + " claiming " +
                                     std::to_string(buffer_[1]) + " payload bytes"
                               : "";
  last_refusal_ = "a frame" + what +
                  " cut short at a datagram's end: " + std::to_string(buffer_.size()) +
                  " bytes dropped";
  buffer_.clear();
}

}  // namespace aloft::mavlink
