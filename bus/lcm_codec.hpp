// The one LCM codec of aloft's programs and tests: a message's encoding, and the decoding of bytes
// as one Message with one size rule — the bytes are exactly one encoding, no more, no fewer
// (docs/bus-signing.md, "One codec"). What is refused says why, without the channel or file, which
// the caller adds: "12 trailing bytes after a mission_t". Decoding never throws: a length field
// that asks for more memory than there is (lcmtypes/harden_cpp.cmake refuses most before they
// allocate) is a refusal too, so nothing unwinds through liblcm's C dispatch.
//
// A signed message's trailer (signature.hpp) is not the codec's: SignedBus cuts it before its
// subscribers see the payload, and a reader of raw LCM buffers or log records cuts it with
// payload_size_bytes() first. Header-only, no state, no LCM calls: any thread may call it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft::bus {

// lcm-gen's decoders, as lcmtypes/harden_cpp.cmake leaves them, refuse buffers this large or
// larger (their sizes are ints, and bounding counts by the bytes left keeps those from overflowing
// only below it).
inline constexpr std::size_t kMaxDecodable_bytes = std::size_t{1} << 28;
inline constexpr std::size_t kFingerprint_bytes = 8;

// Why bytes did not decode as a Message: the kind, and the sizes a reason names.
struct DecodeProblem {
  enum class Kind {
    none,               // decoded
    no_bytes,           // an empty message (or none at all)
    too_large,          // at least kMaxDecodable_bytes
    too_short,          // fewer bytes than a fingerprint
    wrong_fingerprint,  // another type's encoding, or garbage
    malformed,          // the right fingerprint, then cut short or a count past the end
    trailing_bytes,     // one encoding, then more bytes
    out_of_memory,      // memory ran out (a caller that counts that apart, as aloftd, asks this)
  };
  Kind kind = Kind::none;
  std::size_t size_bytes = 0;     // of what was given
  std::size_t used_bytes = 0;     // trailing_bytes: what the encoding took
  std::uint64_t fingerprint = 0;  // wrong_fingerprint: the one found
};

// "1 byte", "12 bytes".
inline std::string count_of_bytes(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " byte" : " bytes");
}

// One sentence for `problem` with a message of type `type_name` ("mission_t"), no channel.
inline std::string describe(const DecodeProblem& problem, const char* type_name) {
  const std::string type = type_name;
  const std::string size = count_of_bytes(problem.size_bytes);
  switch (problem.kind) {
    case DecodeProblem::Kind::none: return "";
    case DecodeProblem::Kind::no_bytes: return "no bytes where a " + type + " belongs";
    case DecodeProblem::Kind::too_large:
      return size + ", too many for a " + type + " (LCM takes fewer than " +
             count_of_bytes(kMaxDecodable_bytes) + ")";
    case DecodeProblem::Kind::too_short: return size + ", too few for a " + type + "'s fingerprint";
    case DecodeProblem::Kind::wrong_fingerprint: {
      char hex[19];
      static const char digits[] = "0123456789abcdef";
      hex[0] = '0';
      hex[1] = 'x';
      for (int i = 0; i < 16; ++i) hex[2 + i] = digits[(problem.fingerprint >> (60 - 4 * i)) & 0xf];
      hex[18] = '\0';
      return "not a " + type + ": fingerprint " + hex + " (another type, or garbage)";
    }
    case DecodeProblem::Kind::malformed:
      return "not a " + type + " of " + size + ": cut short, or a count or length past its end";
    case DecodeProblem::Kind::trailing_bytes: {
      const std::size_t trailing = problem.size_bytes - problem.used_bytes;
      return std::to_string(trailing) + (trailing == 1 ? " trailing byte" : " trailing bytes") +
             " after a " + type;
    }
    case DecodeProblem::Kind::out_of_memory:
      return "a " + type + " whose counts ask for more memory than there is";
  }
  return "?";
}

// What decode() made of some bytes: the message, or why not (problem.kind is none exactly when
// message is set).
template <typename Message>
struct DecodeResult {
  std::optional<Message> message;
  DecodeProblem problem;

  explicit operator bool() const { return message.has_value(); }
  // "12 trailing bytes after a mission_t"; empty when decoded.
  std::string reason() const { return describe(problem, Message::getTypeName()); }
};

// The bytes [data, data + size) as exactly one encoding of Message, or the problem with them.
template <typename Message>
DecodeResult<Message> decode(const void* data, std::size_t size) noexcept {
  DecodeResult<Message> result;
  DecodeProblem& problem = result.problem;
  problem.size_bytes = size;
  using Kind = DecodeProblem::Kind;
  if (data == nullptr || size == 0) {
    problem.kind = Kind::no_bytes;
    return result;
  }
  if (size >= kMaxDecodable_bytes) {
    problem.kind = Kind::too_large;
    return result;
  }
  if (size < kFingerprint_bytes) {
    problem.kind = Kind::too_short;
    return result;
  }
  // LCM's fingerprint: eight bytes, big-endian, first.
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::uint64_t fingerprint = 0;
  for (std::size_t i = 0; i < kFingerprint_bytes; ++i) fingerprint = (fingerprint << 8) | bytes[i];
  if (fingerprint != static_cast<std::uint64_t>(Message::getHash())) {
    problem.kind = Kind::wrong_fingerprint;
    problem.fingerprint = fingerprint;
    return result;
  }
  const int length = static_cast<int>(size);
  try {
    Message message{};
    const int used = message.decode(data, 0, length);
    if (used < 0 || used > length) {
      problem.kind = Kind::malformed;
    } else if (used < length) {
      problem.kind = Kind::trailing_bytes;
      problem.used_bytes = static_cast<std::size_t>(used);
    } else {
      result.message.emplace(std::move(message));
    }
  } catch (const std::bad_alloc&) {
    // A resize the hardening did not bound, asking for more than there is.
    result.message.reset();
    problem.kind = Kind::out_of_memory;
  } catch (const std::length_error&) {
    // The same, past what a vector can hold at all.
    result.message.reset();
    problem.kind = Kind::out_of_memory;
  } catch (...) {
    // Anything else a generated decoder throws is a message it could not read.
    result.message.reset();
    problem.kind = Kind::malformed;
  }
  return result;
}

template <typename Message>
DecodeResult<Message> decode(const std::vector<std::uint8_t>& bytes) noexcept {
  return decode<Message>(bytes.data(), bytes.size());
}

// What encode() throws when LCM's encoder refuses a message (a count that disagrees with its
// array, say); it names the type.
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The LCM encoding of `message`, exactly getEncodedSize() bytes.
template <typename Message>
std::vector<std::uint8_t> encode(const Message& message) {
  const int size = message.getEncodedSize();
  if (size < 0) throw EncodeError(std::string("cannot encode a ") + Message::getTypeName());
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  if (message.encode(bytes.data(), 0, size) != size)
    throw EncodeError(std::string("cannot encode a ") + Message::getTypeName());
  return bytes;
}

}  // namespace aloft::bus
