#include "checksum.hpp"

namespace aloft::mavlink {

// The byte-at-a-time form of the reflected CRC-CCITT (polynomial 0x1021 reflected: 0x8408): the
// byte is folded into the low half, then the two shifted copies of the folded value stand for
// the polynomial's terms x^12 and x^5.
std::uint16_t checksum_add(std::uint16_t checksum, std::uint8_t byte) {
  std::uint8_t folded = static_cast<std::uint8_t>(byte ^ (checksum & 0xFF));
  folded = static_cast<std::uint8_t>(folded ^ (folded << 4));
  return static_cast<std::uint16_t>((checksum >> 8) ^ (folded << 8) ^ (folded << 3) ^
                                    (folded >> 4));
}

std::uint16_t checksum_of(std::span<const std::uint8_t> bytes, std::uint16_t checksum) {
  for (const std::uint8_t byte : bytes) checksum = checksum_add(checksum, byte);
  return checksum;
}

}  // namespace aloft::mavlink
