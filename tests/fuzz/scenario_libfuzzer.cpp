// libFuzzer entry for the scenario loader (clang only): any bytes, never a throw or a crash, and
// a scenario exactly when there are no errors. Run: scenario_libfuzzer config/scenarios/
#include "aloft/world/scenario_loader.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const aloft::ScenarioLoadResult result = aloft::parse_scenario(text, "input.yaml");
  if (result.scenario.has_value() == !result.errors.empty()) std::abort();
  return 0;
}
