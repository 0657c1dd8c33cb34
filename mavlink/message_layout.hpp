// Where each field of aloft's MAVLink messages sits in a payload, computed from the fields in the
// order common.xml defines them, by MAVLink 2's rule: base fields by element size, largest first
// (stable), then the extension fields in definition order. message_codec.cpp packs by these
// layouts; the tests recompute CRC_EXTRA and the sizes from them to check the codec's table.
// Pure; the layouts are computed once and never change, so any thread may read them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace aloft::mavlink {

struct FieldLayout {
  std::string name;  // as in common.xml
  std::string type;  // the element's type as common.xml names it: "uint32_t", "float", "char"
  std::size_t element_size_bytes = 0;
  std::size_t count = 1;  // an array's length, else 1
  bool array = false;
  bool extension = false;
  std::size_t definition_index = 0;  // place in common.xml's order
  std::size_t offset_bytes = 0;      // place in the payload
};

struct MessageLayout {
  std::vector<FieldLayout> fields;  // in wire order
  std::size_t base_size_bytes = 0;  // the base fields' bytes (MAVLink 1's payload)
  std::size_t size_bytes = 0;       // with the extension fields
};

// The layout of message `id`, or nullptr when aloft does not know the id.
const MessageLayout* layout_of(std::uint32_t id);

// CRC_EXTRA as mavgen derives it from a definition: the checksum of the message's name and a
// space, then for each base field in wire order of its type, a space, its name and a space, and
// for an array its length as one byte; the result's two bytes xor-ed together.
std::uint8_t crc_extra_of(const std::string& message_name, const MessageLayout& layout);

}  // namespace aloft::mavlink
