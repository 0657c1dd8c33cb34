// ALOFT_DETECTIONS as aloftd decodes it against a mission (daemon/bridge/sim_messages).
#include "fuzz_support.hpp"

#include "bridge/sim_messages.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  detections_t message;
  if (!fuzz::decode_all(message, data, size)) return 0;
  const Mission& mission = fuzz::mission();
  const bridge::Decoded<SensorFrame> decoded = bridge::from_message(message, mission);
  fuzz::require(decoded.value.has_value() == decoded.error.empty(),
                "a value exactly when there is no error");
  if (!decoded.value) return 0;
  fuzz::require(decoded.value->detections.size() == mission.agents.size(),
                "detections parallel to the agents");
  const auto again = bridge::from_message(
      fuzz::over_the_wire(bridge::to_message(*decoded.value, mission, message.utime)), mission);
  fuzz::require(again.value.has_value(), "a decoded frame re-encodes: " + again.error);
  return 0;
}
