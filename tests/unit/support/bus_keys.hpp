// A known bus key for the signing tests: bytes fill, fill + 1, ... (distinct fills, distinct keys).
#pragma once

#include "bus_key.hpp"

#include <array>
#include <cstdint>
#include <numeric>

namespace aloft::bus::test {

inline BusKey key_of(std::uint8_t fill) {
  std::array<std::uint8_t, kKeySize_bytes> bytes{};
  std::iota(bytes.begin(), bytes.end(), fill);
  return BusKey(bytes);
}

}  // namespace aloft::bus::test
