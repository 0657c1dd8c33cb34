// The signature check of signed LCM (bus/signature.hpp) on arbitrary bytes. Input: one byte that
// picks the channel, then the message as it came off the bus. The key is fixed (bytes 0, 1, ...,
// 31), so corpus/bus_signature/ holds messages validly signed with it (made by Python's hmac:
// HMAC-SHA-256 over the channel's length, big-endian in 4 bytes, the channel, the payload and the
// trailer's head), wrongly signed, and unsigned. Properties: verify never reads out of bounds, its
// payload is a prefix, a valid message signs again to the same bytes, the keyless cut agrees,
// and anything signed verifies while a flipped tag bit does not.
#include "fuzz_support.hpp"

#include "signature.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <string>
#include <vector>

namespace {

const std::array<std::string, 4> kChannels = {"ALOFT_VEHICLE_STATE", "ALOFT_COMMAND",
                                              "ALOFT_MISSION", ""};

const aloft::bus::BusKey& fixed_key() {
  static const aloft::bus::BusKey key = [] {
    std::array<std::uint8_t, aloft::bus::kKeySize_bytes> bytes{};
    std::iota(bytes.begin(), bytes.end(), std::uint8_t{0});
    return aloft::bus::BusKey(bytes);
  }();
  return key;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  if (size == 0) return 0;
  const std::string& channel = kChannels[data[0] % kChannels.size()];
  const std::span<const std::uint8_t> message(data + 1, size - 1);
  const bus::BusKey& key = fixed_key();

  const bus::Verified verified = bus::verify(message, channel, key);
  fuzz::require(verified.payload_size_bytes <= message.size(), "the payload is a prefix");
  fuzz::require(bus::payload_size_bytes(message) == verified.payload_size_bytes,
                "the keyless cut is where verify found the trailer");
  if (verified.check == bus::Check::unsigned_message) {
    fuzz::require(verified.payload_size_bytes == message.size(), "unsigned: all of it");
  } else {
    fuzz::require(verified.payload_size_bytes + bus::kTrailerSize_bytes == message.size(),
                  "signed: all but the trailer");
  }
  if (verified.check == bus::Check::valid) {
    std::vector<std::uint8_t> again(
        message.begin(),
        message.begin() + static_cast<std::ptrdiff_t>(verified.payload_size_bytes));
    bus::append_signature(again, channel, key, verified.fields);
    fuzz::require(std::equal(again.begin(), again.end(), message.begin(), message.end()),
                  "a valid message signs again to the same bytes");
    bus::ReplayGuard guard;
    fuzz::require(guard.accept(verified.fields, channel, verified.fields.timestamp),
                  "a new stream's first message at the receiver's time is taken");
    fuzz::require(!guard.accept(verified.fields, channel, verified.fields.timestamp),
                  "the same message again is a replay");
  }

  // The input as a payload: signed, it verifies; with a tag bit flipped, it does not.
  std::vector<std::uint8_t> signed_bytes(message.begin(), message.end());
  const bus::SignatureFields fields{data[0], size * 977u};
  bus::append_signature(signed_bytes, channel, key, fields);
  const bus::Verified round = bus::verify(signed_bytes, channel, key);
  fuzz::require(round.check == bus::Check::valid, "what is signed verifies");
  fuzz::require(round.payload_size_bytes == message.size(), "its payload is the input");
  fuzz::require(
      round.fields.link_id == fields.link_id && round.fields.timestamp == fields.timestamp,
      "its fields come back");
  signed_bytes[signed_bytes.size() - 1 - size % bus::kTagSize_bytes] ^= 0x01;
  fuzz::require(bus::verify(signed_bytes, channel, key).check == bus::Check::bad_signature,
                "a flipped tag bit is a bad signature");
  return 0;
}
