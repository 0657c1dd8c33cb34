// The scenario loader on any text: never a throw or a crash; a scenario exactly when there are no
// errors, every error located in the file; and a scenario it accepts is a mission the bus carries
// (ALOFT_MISSION's decoder accepts what the encoder makes of it: one set of bounds for both paths).
#include "fuzz_support.hpp"

#include "bridge/mission_message.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ScenarioLoadResult result = parse_scenario(text, "input.yaml");
  fuzz::require(result.scenario.has_value() == result.errors.empty(),
                "a scenario exactly when there are no errors");
  for (const ScenarioError& error : result.errors)
    fuzz::require(error.file == "input.yaml" && !error.reason.empty(),
                  "an error names the file and a reason: " + error.to_string());
  if (!result.scenario) return 0;
  fuzz::require(validate_scenario(*result.scenario).empty(), "a loaded scenario validates");
  const mission_t message = fuzz::over_the_wire(bridge::to_message(result.scenario->mission, 0));
  const bridge::MissionDecodeResult decoded = bridge::from_message(message);
  fuzz::require(decoded.mission.has_value(),
                "a loaded scenario's mission decodes from the bus: " +
                    (decoded.errors.empty() ? std::string() : decoded.errors.front()));
  return 0;
}
