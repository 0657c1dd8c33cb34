// MAVLink 2 framing and payload decoding (mavlink/frame.hpp, message_codec.hpp) on arbitrary
// bytes. Input: a control byte (mavlink_fuzz_input.hpp: key or not, which message's decoder, how
// to cut the stream), then the bytes as they came off a link. corpus/mavlink_frame/ holds streams
// of every message, unsigned and signed with the fixed key, cut payloads, and a stream of every
// kind of refusal (made by make_corpus.cpp). Properties: the parser takes the same frames and
// counts the same refusals however the stream is cut; every byte fed is accounted for (garbage,
// a refused frame's marker, a frame taken or refused whole, dropped at a datagram's end, or still
// buffered); fed as datagrams (the pieces, end_datagram after each) nothing stays buffered, and
// the whole stream as one datagram counts what the stream left buffered as truncated and
// changes nothing else; each frame taken re-encodes to a frame that parses back to the same
// payload; decode_payload takes every payload of its ten messages, and what it decodes
// re-encodes to the bytes it was given, zero-extended or cut to the message's size (a
// STATUSTEXT's text only up to its first NUL).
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
  std::size_t buffered_bytes = 0;
};

// The stream fed in pieces of piece_size_bytes; as datagrams, end_datagram after each piece.
Parsed parse(std::span<const std::uint8_t> stream, bool keyed, std::size_t piece_size_bytes,
             bool datagrams) {
  FrameParser parser(keyed ? std::optional(fuzz::mavlink_fuzz_key()) : std::nullopt);
  Parsed parsed;
  const auto sink = [&](const ReceivedFrame& frame) { parsed.frames.push_back(frame); };
  for (std::size_t at = 0; at < stream.size(); at += piece_size_bytes) {
    parser.feed(stream.subspan(at, std::min(piece_size_bytes, stream.size() - at)),
                fuzz::kMavlinkNow, sink);
    if (datagrams) {
      parser.end_datagram();
      fuzz::require(parser.buffered_bytes() == 0, "nothing stays buffered after a datagram");
    }
  }
  parsed.counts = parser.counts();
  parsed.buffered_bytes = parser.buffered_bytes();
  return parsed;
}

bool same_counts(const ParserCounts& first, const ParserCounts& second) {
  return std::all_of(
      kParserCountFields.begin(), kParserCountFields.end(),
      [&](const ParserCountField& field) { return first.*field.count == second.*field.count; });
}

// Every byte fed is one of: garbage, the one marker byte skipped for a bad checksum or an
// unknown id, dropped at a datagram's end, still buffered, or in a frame taken or refused whole,
// which is 8 (MAVLink 1's smallest) to 280 bytes long.
void check_accounting(const Parsed& parsed, std::size_t fed_bytes) {
  const ParserCounts& counts = parsed.counts;
  const long single_bytes = counts.garbage_bytes + counts.bad_checksum + counts.unknown_id +
                            counts.truncated_bytes + static_cast<long>(parsed.buffered_bytes);
  const long whole_frames =
      counts.frames_taken + counts.refused() - counts.bad_checksum - counts.unknown_id;
  const long in_whole_frames = static_cast<long>(fed_bytes) - single_bytes;
  fuzz::require(in_whole_frames >= 8 * whole_frames &&
                    in_whole_frames <= static_cast<long>(kMaxFrameSize_bytes) * whole_frames,
                "every byte fed is accounted for");
}

// Payload bytes compare equal; messages may hold NaNs, which == would not.
bool same_message(const Message& first, const Message& second) {
  return first.index() == second.index() && encode_payload(first) == encode_payload(second);
}

void check_frames(std::span<const std::uint8_t> stream, const fuzz::MavlinkFuzzControl& control) {
  const std::size_t whole_size = std::max<std::size_t>(stream.size(), 1);
  const Parsed whole = parse(stream, control.keyed, whole_size, false);
  const Parsed pieces = parse(stream, control.keyed, control.piece_size_bytes, false);
  fuzz::require(same_counts(whole.counts, pieces.counts), "any cut gives the same counts");
  fuzz::require(whole.buffered_bytes == pieces.buffered_bytes, "any cut leaves the same buffered");
  fuzz::require(whole.frames.size() == pieces.frames.size(), "any cut gives the same frames");
  fuzz::require(whole.counts.frames_taken == static_cast<long>(whole.frames.size()),
                "every frame taken is handed on");
  check_accounting(whole, stream.size());

  const Parsed datagrams = parse(stream, control.keyed, control.piece_size_bytes, true);
  check_accounting(datagrams, stream.size());
  fuzz::require(datagrams.counts.frames_taken == static_cast<long>(datagrams.frames.size()),
                "every frame taken from datagrams is handed on");
  Parsed one_datagram = parse(stream, control.keyed, whole_size, true);
  fuzz::require(one_datagram.counts.truncated_bytes == static_cast<long>(whole.buffered_bytes),
                "a datagram's end drops what the stream left buffered");
  one_datagram.counts.truncated_bytes = 0;
  fuzz::require(same_counts(one_datagram.counts, whole.counts) &&
                    one_datagram.frames.size() == whole.frames.size(),
                "and changes nothing else");

  for (std::size_t index = 0; index < whole.frames.size(); ++index) {
    const ReceivedFrame& frame = whole.frames[index];
    fuzz::require(frame.header.message_id == info_of(frame.message).id, "the id is the message's");
    fuzz::require(frame.signature_verified == control.keyed, "verified exactly with a key");
    fuzz::require(same_message(frame.message, pieces.frames[index].message),
                  "any cut gives the same messages");
    FrameWriter writer(frame.header.system_id, frame.header.component_id);
    FrameParser again;
    std::vector<ReceivedFrame> back;
    again.feed(writer.write(frame.message), 0,
               [&](const ReceivedFrame& parsed_again) { back.push_back(parsed_again); });
    fuzz::require(back.size() == 1 && same_message(back[0].message, frame.message),
                  "a frame taken re-encodes to a frame that parses back to it");
  }
}

void check_payload(std::span<const std::uint8_t> payload, std::size_t message_index) {
  static const std::vector<std::uint32_t> ids = {0, 30, 32, 76, 77, 84, 85, 242, 245, 253};
  const std::uint32_t id = ids[message_index % ids.size()];
  const MessageInfo* info = find_message(id);
  fuzz::require(info != nullptr && decodes(id), "each of the ten ids is known and decoded");
  const std::optional<Message> decoded = decode_payload(id, payload);
  fuzz::require(decoded.has_value(), "every payload of a decoded message is decoded");
  // Shorter: zero-extended; longer: the bytes past the message are ignored.
  const std::span<const std::uint8_t> kept =
      payload.first(std::min<std::size_t>(payload.size(), info->size_bytes));
  std::vector<std::uint8_t> expected(kept.begin(), kept.end());
  expected.resize(info->size_bytes, 0);
  std::vector<std::uint8_t> encoded = encode_payload(*decoded);
  if (id == 253) {  // STATUSTEXT's text (bytes 1 to 50) is read up to its first NUL
    const auto text_end = std::find(expected.begin() + 1, expected.begin() + 51, 0);
    std::fill(text_end, expected.begin() + 51, 0);
  }
  fuzz::require(encoded == expected,
                "a decoded payload re-encodes to its bytes, zero-extended or cut to its size");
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
