// The bus's shared secret (docs/bus-signing.md): 32 bytes read from a key file that only its owner
// may read, wiped from memory when the key goes. Immutable once read, so any thread may use a
// const BusKey; the reader is for the programs' start, on their main thread.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace aloft::bus {

constexpr std::size_t kKeySize_bytes = 32;

class BusKey {
 public:
  explicit BusKey(std::span<const std::uint8_t, kKeySize_bytes> bytes);
  ~BusKey();  // sodium_memzero
  BusKey(const BusKey& other);
  BusKey& operator=(const BusKey& other);
  BusKey(BusKey&& other) noexcept;  // the moved-from key is wiped
  BusKey& operator=(BusKey&& other) noexcept;

  std::span<const std::uint8_t, kKeySize_bytes> bytes() const { return bytes_; }

 private:
  std::array<std::uint8_t, kKeySize_bytes> bytes_{};
};

struct KeyLoad {
  std::optional<BusKey> key;
  std::string error;  // when no key: "FILE: what is wrong (and how to fix it)"
};

// Reads the key file at `path`. Refused, with a message naming the file: anything but a regular
// file (a FIFO, a device or a folder is refused before a byte is read, so it cannot hang the
// program), a file that anyone but its owner and this process's user may read or that another
// user owns (its mode must be 0600 or stricter; a POSIX ACL may grant read to this process's
// user alone, which is how systemd hands a service its LoadCredential=), and a file that is not
// exactly 32 bytes.
KeyLoad load_bus_key(const std::string& path);

}  // namespace aloft::bus
