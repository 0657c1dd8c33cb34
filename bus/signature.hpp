// Signed LCM, after MAVLink 2's message signing (docs/bus-signing.md): a 27-byte trailer after a
// message's LCM encoding — a marker, the sender's link id, a 48-bit timestamp and a 16-byte tag,
// HMAC-SHA-256 over the channel, the encoding and the trailer's head, truncated — and the
// receiver's rule against replays. LCM decoders read only what their type needs, so lcm-spy still
// shows a signed message; aloft's own strict decoders are given the payload without the trailer.
// Pure: the time is passed in. Sign and verify are reentrant; a ReplayGuard or a SenderClock
// belongs to one caller at a time.
#pragma once

#include "bus_key.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace aloft::bus {

// "ASG1": aloft signature, version 1. It tells a signed message (valid or not) from an unsigned
// one; only the tag says whether it is valid.
constexpr std::array<std::uint8_t, 4> kTrailerMarker = {'A', 'S', 'G', '1'};
constexpr std::size_t kTagSize_bytes = 16;
// marker, link id (1), timestamp (6, big-endian as LCM's integers), tag
constexpr std::size_t kTrailerSize_bytes = kTrailerMarker.size() + 1 + 6 + kTagSize_bytes;
constexpr std::uint64_t kMaxTimestamp = (std::uint64_t{1} << 48) - 1;
// MAVLink's epoch and unit: 10 µs since 2015-01-01T00:00:00Z (a 48-bit count lasts 89 years).
constexpr std::int64_t kEpoch_unix_us = 1'420'070'400'000'000;
constexpr std::int64_t kTimestampUnit_us = 10;
// A stream not heard before is taken up only with a timestamp at most this much older than the
// receiver's clock and than the newest timestamp it has accepted.
constexpr std::uint64_t kNewStreamWindow = 60'000'000 / kTimestampUnit_us;  // 60 s

// Signature time of a Unix time in µs (clamped to the 48-bit range).
std::uint64_t timestamp_of_unix_us(std::int64_t unix_us);

struct SignatureFields {
  std::uint8_t link_id = 0;
  std::uint64_t timestamp = 0;  // units of 10 µs since kEpoch_unix_us, < 2^48
};

// Appends the trailer signing `message` (an LCM encoding) for `channel` to `message`.
void append_signature(std::vector<std::uint8_t>& message, const std::string& channel,
                      const BusKey& key, SignatureFields fields);

enum class Check {
  unsigned_message,  // no trailer
  bad_signature,     // a trailer whose tag is not the key's for this channel and payload
  valid,
};

struct Verified {
  Check check = Check::unsigned_message;
  std::size_t payload_size_bytes = 0;  // the LCM encoding's: all of it when unsigned
  SignatureFields fields;              // when valid
};

// Checks `message` as received on `channel` (constant time in the tag).
Verified verify(std::span<const std::uint8_t> message, const std::string& channel,
                const BusKey& key);

// Without a key: the size of what precedes a trailer, if `message` ends in one (its tag is not
// checked), else all of it. So a reader that cannot verify still decodes a signed bus or log.
std::size_t payload_size_bytes(std::span<const std::uint8_t> message);

// MAVLink's replay rule, per stream (link id, channel): a message is taken only if its timestamp
// is newer than the stream's last; a stream's first only if it is at most kNewStreamWindow older
// than both the receiver's clock and the newest timestamp taken so far (a replay of an old
// capture to a receiver that just started is refused).
class ReplayGuard {
 public:
  // Whether to take a validly signed message; taken ones become their stream's last.
  bool accept(const SignatureFields& fields, const std::string& channel,
              std::uint64_t now_timestamp);
  std::size_t streams() const { return last_.size(); }

 private:
  std::map<std::pair<std::uint8_t, std::string>, std::uint64_t> last_;
  std::uint64_t newest_ = 0;
};

// A sender's timestamps: its clock, but strictly increasing over everything it signs (several
// messages in one 10 µs, or a clock stepped back, still give new timestamps).
class SenderClock {
 public:
  std::uint64_t next(std::uint64_t now_timestamp);

 private:
  std::uint64_t last_ = 0;
};

}  // namespace aloft::bus
