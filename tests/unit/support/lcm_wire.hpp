// Test helpers: an LCM message's bytes as they go on the wire, and a message sent through them
// and decoded again (the decode must consume every byte).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace aloft::test {

template <typename Message>
std::vector<std::uint8_t> bytes_of(const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  EXPECT_EQ(message.encode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return bytes;
}

template <typename Message>
Message over_the_wire(const Message& message) {
  const std::vector<std::uint8_t> bytes = bytes_of(message);
  Message decoded;
  EXPECT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  return decoded;
}

}  // namespace aloft::test
