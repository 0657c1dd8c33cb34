// ALOFT_MISSION's payload both ways: the ground station (aloft-sim) encodes a scenario's Mission
// as a mission_t, and aloftd decodes what arrives — checking its structure (counts, enumerations,
// sizes) and then the mission itself with libaloft's validate_mission — into a Mission, or into
// the list of what is wrong with it. Pure functions of their arguments; any thread.
#pragma once

#include "aloft/mission_t.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bridge {

// Larger counts are refused as absurd before anything is built: no mission of this domain comes
// near them, and a corrupted count must not make the daemon allocate gigabytes.
inline constexpr int kMaxObstacles = 10000;
inline constexpr int kMaxPolygonVertices = 10000;
inline constexpr int kMaxFinishAreas = 1000;
inline constexpr int kMaxRoadNodes = 100000;
inline constexpr int kMaxRoadLinks = 100000;
inline constexpr int kMaxAgents = 1000;
inline constexpr std::size_t kMaxNameLength = 256;

mission_t to_message(const Mission& mission, std::int64_t utime);

struct MissionDecodeResult {
  std::optional<Mission> mission;   // set exactly when errors is empty
  std::vector<std::string> errors;  // "key.path: reason", the scenario file's key paths
};

MissionDecodeResult from_message(const mission_t& message);

}  // namespace aloft::bridge
