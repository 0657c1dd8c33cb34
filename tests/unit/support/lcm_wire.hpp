// Test helpers: an LCM message's bytes as they go on the wire, and a message sent through them
// and decoded again, both by the one codec (bus/lcm_codec.hpp: the decode takes every byte).
#pragma once

#include "lcm_codec.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace aloft::test {

template <typename Message>
std::vector<std::uint8_t> bytes_of(const Message& message) {
  return bus::encode(message);
}

template <typename Message>
Message over_the_wire(const Message& message) {
  bus::DecodeResult<Message> decoded = bus::decode<Message>(bytes_of(message));
  EXPECT_TRUE(decoded) << decoded.reason();
  return decoded ? std::move(*decoded.message) : Message{};
}

}  // namespace aloft::test
