// Packs and unpacks the payloads of messages.hpp as MAVLink 2 puts them on the wire: fields by
// size (largest first, in definition order within a size), little-endian, extension fields
// after, in definition order. A received payload may be shorter than the message's (MAVLink 2
// cuts trailing zero bytes; a MAVLink 1 sender omits extensions): the missing bytes read as zero.
// It may be longer (a sender with a newer definition: extension fields aloft does not know):
// the extra bytes are ignored. Also holds every common.xml message's id, CRC_EXTRA and sizes,
// so framing can check the checksum of messages aloft does not decode. Pure functions over
// constant tables: any thread may call them.
#pragma once

#include "messages.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace aloft::mavlink {

// One message's definition, as far as framing needs it (a row of common_messages.inc).
struct MessageInfo {
  std::uint32_t id = 0;
  const char* name = "";
  std::uint8_t crc_extra = 0;
  std::uint8_t base_size_bytes = 0;  // without extensions (MAVLink 1's length)
  std::uint8_t size_bytes = 0;       // with extensions
};

// Every message of common.xml (with standard.xml and minimal.xml), by increasing id.
std::span<const MessageInfo> common_messages();
// The definition of message `id` if common.xml has it, whether or not aloft decodes it.
const MessageInfo* find_message(std::uint32_t id);
// Whether decode_payload reads message `id`: one of the ten of messages.hpp.
bool decodes(std::uint32_t id);
const MessageInfo& info_of(const Message& message);

// The whole payload (size_bytes of its definition), trailing zeros not yet cut.
std::vector<std::uint8_t> encode_payload(const Message& message);

// The message `id` from `payload`, zero-extended when shorter than the message and with the
// bytes past it ignored when longer; nothing when aloft does not decode the id (decodes()).
std::optional<Message> decode_payload(std::uint32_t id, std::span<const std::uint8_t> payload);

}  // namespace aloft::mavlink
