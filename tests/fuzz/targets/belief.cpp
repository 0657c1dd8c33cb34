// ALOFT_BELIEF as the monitors read it back against a mission (daemon/bridge/monitor_messages).
#include "fuzz_support.hpp"

#include "bridge/monitor_messages.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  belief_t message;
  if (!fuzz::decode_all(message, data, size)) return 0;
  const Mission& mission = fuzz::mission();
  const bridge::Decoded<bridge::DecodedBelief> decoded = bridge::from_message(message, mission);
  fuzz::require(decoded.value.has_value() == decoded.error.empty(),
                "a value exactly when there is no error");
  if (!decoded.value) return 0;
  const auto again =
      bridge::from_message(fuzz::over_the_wire(bridge::to_message(
                               decoded.value->belief, decoded.value->progress, message.utime)),
                           mission);
  fuzz::require(again.value.has_value(), "a decoded belief re-encodes: " + again.error);
  return 0;
}
