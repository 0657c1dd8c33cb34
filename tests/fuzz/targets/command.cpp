// ALOFT_COMMAND as aloft-sim decodes it against its mission (daemon/bridge/command_message).
#include "fuzz_support.hpp"

#include "bridge/command_message.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  command_t message;
  if (!fuzz::decode_all(message, data, size)) return 0;
  const Mission& mission = fuzz::mission();
  const bridge::Decoded<Command> decoded = bridge::from_message(message, mission);
  fuzz::require(decoded.value.has_value() == decoded.error.empty(),
                "a value exactly when there is no error");
  if (!decoded.value) return 0;
  fuzz::require(decoded.value->waypoints.size() <= static_cast<std::size_t>(bridge::kMaxWaypoints),
                "at most kMaxWaypoints waypoints");
  const auto again = bridge::from_message(
      fuzz::over_the_wire(bridge::to_message(*decoded.value, mission, message.utime)), mission);
  fuzz::require(again.value.has_value(), "a decoded command re-encodes: " + again.error);
  return 0;
}
