// mavlink/checksum: CRC-16/MCRF4XX, checked against its catalogue check value and against a
// bit-at-a-time reference written from the algorithm's parameters.
#include "checksum.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace aloft::mavlink {
namespace {

std::vector<std::uint8_t> bytes_of(const std::string& text) {
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

// The parameters of CRC-16/MCRF4XX, applied one bit at a time: reflected polynomial 0x8408
// (0x1021 reversed), input and output reflected, seed 0xFFFF, no final xor.
std::uint16_t reference_checksum(const std::vector<std::uint8_t>& bytes) {
  std::uint16_t crc = 0xFFFF;
  for (const std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1) ? static_cast<std::uint16_t>((crc >> 1) ^ 0x8408)
                      : static_cast<std::uint16_t>(crc >> 1);
    }
  }
  return crc;
}

TEST(MavlinkChecksum, TheCatalogueCheckValueOf123456789Is0x6F91) {
  EXPECT_EQ(checksum_of(bytes_of("123456789")), 0x6F91);
}

TEST(MavlinkChecksum, NothingLeavesTheSeed) {
  EXPECT_EQ(checksum_of({}), kChecksumSeed);
  EXPECT_EQ(checksum_of({}, 0x1234), 0x1234);
}

TEST(MavlinkChecksum, AgreesWithTheBitwiseReferenceOnRandomBytes) {
  std::mt19937 engine(17);
  for (int round = 0; round < 200; ++round) {
    std::vector<std::uint8_t> bytes(engine() % 300);
    for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
    EXPECT_EQ(checksum_of(bytes), reference_checksum(bytes)) << "round " << round;
  }
}

TEST(MavlinkChecksum, AccumulatesAcrossPieces) {
  const std::vector<std::uint8_t> whole = bytes_of("MAVLink frames are checked in pieces");
  for (std::size_t cut = 0; cut <= whole.size(); ++cut) {
    const std::vector<std::uint8_t> head(whole.begin(), whole.begin() + cut);
    const std::vector<std::uint8_t> tail(whole.begin() + cut, whole.end());
    EXPECT_EQ(checksum_of(tail, checksum_of(head)), checksum_of(whole)) << cut;
  }
  std::uint16_t byte_by_byte = kChecksumSeed;
  for (const std::uint8_t byte : whole) byte_by_byte = checksum_add(byte_by_byte, byte);
  EXPECT_EQ(byte_by_byte, checksum_of(whole));
}

TEST(MavlinkChecksum, EveryFlippedBitChangesIt) {
  const std::vector<std::uint8_t> bytes = bytes_of("HEARTBEAT");
  const std::uint16_t original = checksum_of(bytes);
  for (std::size_t at = 0; at < bytes.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<std::uint8_t> flipped = bytes;
      flipped[at] ^= static_cast<std::uint8_t>(1 << bit);
      EXPECT_NE(checksum_of(flipped), original) << at << ':' << bit;
    }
  }
}

}  // namespace
}  // namespace aloft::mavlink
