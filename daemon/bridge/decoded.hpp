// Decoded<T>: what a checked decoding of one LCM message gives — the value, or the first thing
// wrong with the message (for the daemon's rate-limited log and its invalid-message count).
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace aloft::bridge {

template <typename T>
struct Decoded {
  std::optional<T> value;
  std::string error;  // set exactly when value is empty: "field: reason"

  static Decoded ok(T v) { return {std::move(v), {}}; }
  static Decoded fail(std::string why) { return {std::nullopt, std::move(why)}; }
};

}  // namespace aloft::bridge
