// The command-line options every aloft program on the bus shares: --bus-key FILE and, for those
// that publish, --bus-link-id N (docs/bus-signing.md). Header-only over CLI11; main's thread.
#pragma once

#include "bus_key.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

namespace aloft::bus {

struct BusOptions {
  std::string key_file;  // empty: no key, the bus is open
  int link_id = 0;       // 0-255: the program's default until --bus-link-id (an int: CLI11 reads
                         // a uint8_t as a character)
};

// Adds --bus-key, and --bus-link-id when the program publishes.
inline void add_bus_options(CLI::App& app, BusOptions& options, bool publishes) {
  app.add_option("--bus-key", options.key_file,
                 std::string(publishes ? "Sign what this program publishes and take" : "Take") +
                     " only validly signed, fresh messages (docs/bus-signing.md): FILE holds "
                     "the bus's 32-byte secret, mode 0600 or stricter (make one: umask 077; "
                     "head -c 32 /dev/urandom > FILE). Without it the bus is open: anyone on "
                     "it is believed (a signed bus is still read, unverified)")
      ->type_name("FILE");
  if (publishes) {
    app.add_option("--bus-link-id", options.link_id,
                   "This program's link id in its signatures (0-255, default " +
                       std::to_string(options.link_id) +
                       "): two instances of one program on one signed bus need different ones")
        ->type_name("N")
        ->check(CLI::Range(0, 255));
  }
}

// The key in `file` (a key option's, e.g. --mavlink-key's, which is given). False, with a message
// on `err` naming `program`, the option and the file, when the file is refused: the caller exits 2.
inline bool load_key_file(const std::string& file, const std::string& program,
                          const std::string& option, std::optional<BusKey>& key,
                          std::ostream& err) {
  KeyLoad loaded = load_bus_key(file);
  if (!loaded.key) {
    err << program << ": " << option << " " << loaded.error << '\n';
    return false;
  }
  key = std::move(loaded.key);
  return true;
}

// The key --bus-key names (nothing without the option), as load_key_file.
inline bool load_key_option(const BusOptions& options, const std::string& program,
                            std::optional<BusKey>& key, std::ostream& err) {
  key.reset();
  if (options.key_file.empty()) return true;
  return load_key_file(options.key_file, program, "--bus-key", key, err);
}

}  // namespace aloft::bus
