// MessageBus: the seam between aloftd's loops and the bus (after Drake's DrakeLcmInterface). The
// loops publish LCM encodings and subscribe handlers through it and never see an lcm::LCM: in the
// programs it is a SignedBus over a real LCM (signed_bus.hpp); in unit tests a SignedBus over
// LCM's in-process memq:// or a fake that records what is published and delivers by hand
// (tests/unit/support/fake_bus.hpp). An implementation says which threads may call what.
#pragma once

#include "lcm_codec.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace aloft::bus {

struct ChannelCounts {
  std::int64_t accepted = 0;
  std::int64_t unsigned_messages = 0;  // dropped: no signature, while verifying
  std::int64_t bad_signature = 0;      // dropped: signed, but not with this key for this channel
  std::int64_t replayed = 0;           // dropped: validly signed, but not newer than its stream
  std::int64_t dropped() const { return unsigned_messages + bad_signature + replayed; }
};

struct BusCounts {
  std::map<std::string, ChannelCounts> by_channel;
  ChannelCounts total;
};

class MessageBus {
 public:
  // A message's payload (its LCM encoding) as it came on `channel`.
  using Handler = std::function<void(const std::string& channel, const std::uint8_t* payload,
                                     std::size_t size)>;

  virtual ~MessageBus() = default;

  // Publishes an LCM encoding; 0 when sent.
  virtual int publish_bytes(const std::string& channel, const std::uint8_t* data,
                            std::size_t size) = 0;
  // `handler` gets the payload of every message accepted on `channel` (an LCM channel regex).
  virtual void subscribe(const std::string& channel, Handler handler) = 0;

  // For ALOFT_STATUS: whether the bus signs and verifies, and what it accepted and dropped.
  virtual bool signing() const = 0;
  virtual BusCounts counts() const = 0;
};

// Encodes an LCM message and publishes it on `bus`; 0 when sent, -1 when it does not encode.
template <typename Message>
int publish(MessageBus& bus, const std::string& channel, const Message& message) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = encode(message);  // lcm_codec.hpp: the one encoder
  } catch (const EncodeError&) {
    return -1;
  }
  return bus.publish_bytes(channel, bytes.data(), bytes.size());
}

}  // namespace aloft::bus
