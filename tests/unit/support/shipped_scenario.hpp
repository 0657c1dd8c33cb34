// Test helper: one of the scenarios shipped in config/scenarios, loaded (a test fails, and the
// scenario is empty, when it does not load).
#pragma once

#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <string>

namespace aloft::test {

inline Scenario shipped_scenario(const std::string& name) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(loaded.scenario) << name;
  return loaded.scenario ? *loaded.scenario : Scenario{};
}

}  // namespace aloft::test
