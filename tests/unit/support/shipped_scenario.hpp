// Test helpers: one of the scenarios shipped in config/scenarios, loaded (a test fails, and the
// scenario is empty, when it does not load); a mission's first target.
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

// The index of the mission's first target agent; -1 when it has none.
inline int first_target(const Mission& mission) {
  for (std::size_t i = 0; i < mission.agents.size(); ++i)
    if (mission.agents[i].kind == AgentKind::target) return static_cast<int>(i);
  return -1;
}

}  // namespace aloft::test
