// The input format of the mavlink_frame fuzz target (targets/mavlink_frame.cpp), written down once
// for the target that reads it and for make_corpus.cpp, which writes its seeds in it: one control
// byte, then the bytes as they came off a MAVLink link. The control byte's bit 0 gives the parser
// the fixed key (bytes 0, 1, ..., 31, as the bus_signature target's), bits 1-4 pick the message
// whose decode_payload gets the bytes too (modulo the ten), bits 5-7 the size of the pieces the
// stream is fed in the second time (and the datagrams of the third). Plain values and pure
// functions; the key is built once, on first use, and only read after: any thread may call them.
#pragma once

#include "bus_key.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>

namespace aloft::fuzz {

// The receiver's clock for the replay rule, in signature units: 2023-07-23 (27e12 x 10 µs after
// 2015-01-01); the seeds' signed frames carry timestamps from here on.
constexpr std::uint64_t kMavlinkNow = 27'000'000'000'000;

struct MavlinkFuzzControl {
  bool keyed = false;
  std::size_t message_index = 0;  // into Message's alternatives, modulo their count
  std::size_t piece_size_bytes = 1;
};

inline MavlinkFuzzControl mavlink_control_of(std::uint8_t byte) {
  MavlinkFuzzControl control;
  control.keyed = (byte & 1) != 0;
  control.message_index = (byte >> 1) & 0x0F;
  control.piece_size_bytes = 1 + 23 * static_cast<std::size_t>(byte >> 5);  // 1, 24, ..., 162
  return control;
}

inline std::uint8_t mavlink_control_byte(bool keyed, std::size_t message_index,
                                         std::size_t piece_selector) {
  return static_cast<std::uint8_t>((keyed ? 1 : 0) | ((message_index & 0x0F) << 1) |
                                   ((piece_selector & 0x07) << 5));
}

inline const bus::BusKey& mavlink_fuzz_key() {
  static const bus::BusKey key = [] {
    std::array<std::uint8_t, bus::kKeySize_bytes> bytes{};
    std::iota(bytes.begin(), bytes.end(), std::uint8_t{0});
    return bus::BusKey(bytes);
  }();
  return key;
}

}  // namespace aloft::fuzz
