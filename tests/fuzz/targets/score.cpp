// ALOFT_SCORE as the bridge decodes it (daemon/bridge/sim_messages; aloft-plot and the HIL tests).
#include "fuzz_support.hpp"

#include "bridge/sim_messages.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  score_t message;
  if (!fuzz::decode_all(message, data, size)) return 0;
  const bridge::Decoded<bridge::ScoreReport> decoded = bridge::from_message(message);
  fuzz::require(decoded.value.has_value() == decoded.error.empty(),
                "a value exactly when there is no error");
  if (!decoded.value) return 0;
  const auto again =
      bridge::from_message(fuzz::over_the_wire(bridge::to_message(*decoded.value, message.utime)));
  fuzz::require(again.value.has_value(), "a decoded score re-encodes: " + again.error);
  return 0;
}
