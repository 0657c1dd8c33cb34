// ALOFT_MISSION as aloftd decodes it (daemon/bridge/mission_message): any bytes give a mission
// or errors, never both, never a crash; a decoded mission passes validate_mission and goes over
// the bus again.
#include "fuzz_support.hpp"

#include "bridge/mission_message.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  mission_t message;
  if (!fuzz::decode_all(message, data, size)) return 0;
  const bridge::MissionDecodeResult decoded = bridge::from_message(message);
  fuzz::require(decoded.mission.has_value() == decoded.errors.empty(),
                "a mission exactly when there are no errors");
  if (!decoded.mission) return 0;
  fuzz::require(validate_mission(*decoded.mission).empty(), "a decoded mission validates");
  const mission_t again = fuzz::over_the_wire(bridge::to_message(*decoded.mission, message.utime));
  fuzz::require(bridge::from_message(again).mission.has_value(), "a decoded mission re-encodes");
  return 0;
}
