// MAVLink 2 framing and payload decoding (mavlink/frame.hpp, message_codec.hpp) on arbitrary
// bytes. Input: a control byte (mavlink_fuzz_input.hpp: key or not, which message's decoder, how
// to cut the stream), then the bytes as they came off a link. corpus/mavlink_frame/ holds streams
// of every message, unsigned and signed with the fixed key, cut payloads, and a stream of every
// kind of refusal (made by make_corpus.cpp). Properties: the parser takes the same frames and
// counts the same refusals however the stream is cut; it never counts more bytes than it was fed;
// each frame taken re-encodes to a frame that parses back to the same payload; decode_payload
// takes exactly the payloads not longer than the message, and what it decodes re-encodes to the
// bytes it was given, zero-extended (a STATUSTEXT's text only up to its first NUL).
#include "fuzz_support.hpp"
#include "mavlink_fuzz_input.hpp"

#include "frame.hpp"
#include "message_codec.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace {

using namespace aloft;
using namespace aloft::mavlink;

struct Parsed {
  std::vector<ReceivedFrame> frames;
  ParserCounts counts;
};

Parsed parse(std::span<const std::uint8_t> stream, bool keyed, std::size_t piece_size_bytes) {
  FrameParser parser(keyed ? std::optional(fuzz::mavlink_fuzz_key()) : std::nullopt);
  Parsed parsed;
  const auto sink = [&](const ReceivedFrame& frame) { parsed.frames.push_back(frame); };
  for (std::size_t at = 0; at < stream.size(); at += piece_size_bytes) {
    parser.feed(stream.subspan(at, std::min(piece_size_bytes, stream.size() - at)),
                fuzz::kMavlinkNow, sink);
  }
  parsed.counts = parser.counts();
  return parsed;
}

bool same_counts(const ParserCounts& a, const ParserCounts& b) {
  return a.frames_taken == b.frames_taken && a.garbage_bytes == b.garbage_bytes &&
         a.bad_checksum == b.bad_checksum && a.unknown_message == b.unknown_message &&
         a.bad_length == b.bad_length && a.mavlink1 == b.mavlink1 &&
         a.unsupported_flags == b.unsupported_flags && a.unsigned_refused == b.unsigned_refused &&
         a.bad_signature == b.bad_signature && a.replayed == b.replayed;
}

// Payload bytes compare equal; messages may hold NaNs, which == would not.
bool same_message(const Message& a, const Message& b) {
  return a.index() == b.index() && encode_payload(a) == encode_payload(b);
}

void check_frames(std::span<const std::uint8_t> stream, const fuzz::MavlinkFuzzControl& control) {
  const Parsed whole = parse(stream, control.keyed, std::max<std::size_t>(stream.size(), 1));
  const Parsed pieces = parse(stream, control.keyed, control.piece_size_bytes);
  fuzz::require(same_counts(whole.counts, pieces.counts), "any cut gives the same counts");
  fuzz::require(whole.frames.size() == pieces.frames.size(), "any cut gives the same frames");
  fuzz::require(whole.counts.frames_taken == static_cast<long>(whole.frames.size()),
                "every frame taken is handed on");
  const ParserCounts& counts = whole.counts;
  const long counted = counts.garbage_bytes + counts.refused() + counts.frames_taken;
  fuzz::require(counted <= static_cast<long>(stream.size()),
                "each refusal, frame and garbage byte is at least one byte fed");

  for (std::size_t i = 0; i < whole.frames.size(); ++i) {
    const ReceivedFrame& frame = whole.frames[i];
    fuzz::require(frame.header.message_id == info_of(frame.message).id, "the id is the message's");
    fuzz::require(frame.signature_verified == control.keyed, "verified exactly with a key");
    fuzz::require(same_message(frame.message, pieces.frames[i].message),
                  "any cut gives the same messages");
    FrameWriter writer(frame.header.system_id, frame.header.component_id);
    FrameParser again;
    std::vector<ReceivedFrame> back;
    again.feed(writer.write(frame.message), 0, [&](const ReceivedFrame& f) { back.push_back(f); });
    fuzz::require(back.size() == 1 && same_message(back[0].message, frame.message),
                  "a frame taken re-encodes to a frame that parses back to it");
  }
}

void check_payload(std::span<const std::uint8_t> payload, std::size_t message_index) {
  static const std::vector<std::uint32_t> ids = {0, 30, 32, 76, 77, 84, 85, 242, 245, 253};
  const std::uint32_t id = ids[message_index % ids.size()];
  const MessageInfo* info = find_message(id);
  fuzz::require(info != nullptr, "each of the ten ids is known");
  const std::optional<Message> decoded = decode_payload(id, payload);
  fuzz::require(decoded.has_value() == (payload.size() <= info->size_bytes),
                "decoded exactly when not longer than the message");
  if (!decoded) return;
  std::vector<std::uint8_t> expected(payload.begin(), payload.end());
  expected.resize(info->size_bytes, 0);
  std::vector<std::uint8_t> encoded = encode_payload(*decoded);
  if (id == 253) {  // STATUSTEXT's text (bytes 1 to 50) is read up to its first NUL
    const auto text_end = std::find(expected.begin() + 1, expected.begin() + 51, 0);
    std::fill(text_end, expected.begin() + 51, 0);
  }
  fuzz::require(encoded == expected, "a decoded payload re-encodes to its zero-extended bytes");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const fuzz::MavlinkFuzzControl control = fuzz::mavlink_control_of(data[0]);
  const std::span<const std::uint8_t> stream(data + 1, size - 1);
  check_frames(stream, control);
  check_payload(stream, control.message_index);
  return 0;
}
