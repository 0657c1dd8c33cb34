#include "signature.hpp"

#include <sodium.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace aloft::bus {
namespace {

constexpr std::size_t kHeadSize_bytes = kTrailerSize_bytes - kTagSize_bytes;

// sodium_init is idempotent and thread-safe; libsodium asks for it before any other call.
void ensure_sodium() {
  static const int status = sodium_init();
  if (status < 0) throw std::runtime_error("libsodium could not be initialised");
}

// HMAC-SHA-256 over the channel's length (4 bytes, big-endian) and name, the payload and the
// trailer's head (marker, link id, timestamp): the channel is covered, so a message signed for
// one channel is no good on another.
std::array<std::uint8_t, crypto_auth_hmacsha256_BYTES> tag_of(
    const std::string& channel, std::span<const std::uint8_t> payload,
    std::span<const std::uint8_t, kHeadSize_bytes> head, const BusKey& key) {
  ensure_sodium();
  crypto_auth_hmacsha256_state state;
  crypto_auth_hmacsha256_init(&state, key.bytes().data(), key.bytes().size());
  const auto length = static_cast<std::uint32_t>(channel.size());
  const std::uint8_t length_bytes[4] = {
      static_cast<std::uint8_t>(length >> 24), static_cast<std::uint8_t>(length >> 16),
      static_cast<std::uint8_t>(length >> 8), static_cast<std::uint8_t>(length)};
  crypto_auth_hmacsha256_update(&state, length_bytes, sizeof length_bytes);
  crypto_auth_hmacsha256_update(&state, reinterpret_cast<const unsigned char*>(channel.data()),
                                channel.size());
  crypto_auth_hmacsha256_update(&state, payload.data(), payload.size());
  crypto_auth_hmacsha256_update(&state, head.data(), head.size());
  std::array<std::uint8_t, crypto_auth_hmacsha256_BYTES> tag{};
  crypto_auth_hmacsha256_final(&state, tag.data());
  sodium_memzero(&state, sizeof state);
  return tag;
}

bool has_marker(std::span<const std::uint8_t> message) {
  return message.size() >= kTrailerSize_bytes &&
         std::equal(kTrailerMarker.begin(), kTrailerMarker.end(),
                    message.end() - static_cast<std::ptrdiff_t>(kTrailerSize_bytes));
}

}  // namespace

std::uint64_t timestamp_of_unix_us(std::int64_t unix_us) {
  if (unix_us <= kEpoch_unix_us) return 0;
  return std::min(kMaxTimestamp,
                  static_cast<std::uint64_t>((unix_us - kEpoch_unix_us) / kTimestampUnit_us));
}

void append_signature(std::vector<std::uint8_t>& message, const std::string& channel,
                      const BusKey& key, SignatureFields fields) {
  const std::size_t payload_size = message.size();
  std::array<std::uint8_t, kHeadSize_bytes> head{};
  std::copy(kTrailerMarker.begin(), kTrailerMarker.end(), head.begin());
  head[4] = fields.link_id;
  const std::uint64_t timestamp = std::min(fields.timestamp, kMaxTimestamp);
  for (int i = 0; i < 6; ++i) head[5 + i] = static_cast<std::uint8_t>(timestamp >> (8 * (5 - i)));
  const auto tag =
      tag_of(channel, std::span<const std::uint8_t>(message.data(), payload_size), head, key);
  message.insert(message.end(), head.begin(), head.end());
  message.insert(message.end(), tag.begin(), tag.begin() + kTagSize_bytes);
}

Verified verify(std::span<const std::uint8_t> message, const std::string& channel,
                const BusKey& key) {
  Verified result;
  if (!has_marker(message)) {
    result.payload_size_bytes = message.size();
    return result;
  }
  const std::size_t payload_size = message.size() - kTrailerSize_bytes;
  const std::span<const std::uint8_t, kHeadSize_bytes> head(message.data() + payload_size,
                                                            kHeadSize_bytes);
  const auto expected = tag_of(channel, message.first(payload_size), head, key);
  result.payload_size_bytes = payload_size;
  if (sodium_memcmp(expected.data(), message.data() + payload_size + kHeadSize_bytes,
                    kTagSize_bytes) != 0) {
    result.check = Check::bad_signature;
    return result;
  }
  result.check = Check::valid;
  result.fields.link_id = head[4];
  for (int i = 0; i < 6; ++i) {
    result.fields.timestamp = (result.fields.timestamp << 8) | head[5 + i];
  }
  return result;
}

std::size_t payload_size_bytes(std::span<const std::uint8_t> message) {
  return has_marker(message) ? message.size() - kTrailerSize_bytes : message.size();
}

bool ReplayGuard::accept(const SignatureFields& fields, const std::string& channel,
                         std::uint64_t now_timestamp) {
  const auto stream = last_.find({fields.link_id, channel});
  if (stream != last_.end()) {
    if (fields.timestamp <= stream->second) return false;
    stream->second = fields.timestamp;
  } else {
    const std::uint64_t reference = std::max(now_timestamp, newest_);
    if (fields.timestamp + kNewStreamWindow < reference) return false;
    last_.emplace(std::make_pair(fields.link_id, channel), fields.timestamp);
  }
  newest_ = std::max(newest_, fields.timestamp);
  return true;
}

std::uint64_t SenderClock::next(std::uint64_t now_timestamp) {
  last_ = std::min(kMaxTimestamp, std::max(now_timestamp, last_ + 1));
  return last_;
}

}  // namespace aloft::bus
