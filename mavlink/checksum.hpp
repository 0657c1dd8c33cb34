// MAVLink's checksum: CRC-16/MCRF4XX (the X.25 polynomial 0x1021, reflected, seeded 0xFFFF, no
// final xor), which the MAVLink C library calls crc_accumulate. A frame's checksum covers the
// bytes after the start marker through the payload, then the message's CRC_EXTRA byte (a digest
// of its definition, so two sides with different definitions of one id reject each other).
// Pure functions.
#pragma once

#include <cstdint>
#include <span>

namespace aloft::mavlink {

constexpr std::uint16_t kChecksumSeed = 0xFFFF;

std::uint16_t checksum_add(std::uint16_t checksum, std::uint8_t byte);
std::uint16_t checksum_of(std::span<const std::uint8_t> bytes,
                          std::uint16_t checksum = kChecksumSeed);

}  // namespace aloft::mavlink
