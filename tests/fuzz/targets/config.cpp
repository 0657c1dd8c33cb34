// The config loader on any text: never a throw or a crash; a config exactly when there are no
// errors; and a config it accepts survives config_to_yaml and parse_config unchanged.
#include "fuzz_support.hpp"

#include "aloft/config/config.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aloft;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ConfigResult result = parse_config(text, "input.yaml");
  fuzz::require(result.config.has_value() == result.errors.empty(),
                "a config exactly when there are no errors");
  for (const ConfigError& error : result.errors)
    fuzz::require(!error.reason.empty(), "an error has a reason: " + error.to_string());
  if (!result.config) return 0;
  fuzz::require(validate_config(*result.config).empty(), "a loaded config validates");
  const ConfigResult again = parse_config(config_to_yaml(*result.config), "again.yaml");
  fuzz::require(again.config.has_value() && *again.config == *result.config,
                "a config reads back from its YAML unchanged");
  return 0;
}
