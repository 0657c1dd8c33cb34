// ALOFT_MISSION's payload both ways: the ground station (aloft-sim) encodes a scenario's Mission
// as a mission_t, and aloftd decodes what arrives — checking its structure (counts, enumerations,
// sizes) and then the mission itself with libaloft's validate_mission — into a Mission, or into
// the list of what is wrong with it. Pure functions of their arguments; any thread.
#pragma once

#include "aloft/mission_t.hpp"
#include "aloft/world/limits.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bridge {

// Larger counts are refused as absurd before anything is built: the count bounds of every
// mission (aloft/world/limits.hpp), checked here on the message's own arrays (and, before
// decoding, on its bytes: message_budget.hpp) so that a corrupted count cannot make the daemon
// allocate gigabytes.
inline constexpr int kMaxObstacles = static_cast<int>(limits::kMaxObstacles);
inline constexpr int kMaxPolygonVertices = static_cast<int>(limits::kMaxPolygonVertices);
inline constexpr int kMaxVertices = static_cast<int>(limits::kMaxTotalVertices);  // all obstacles
inline constexpr int kMaxFinishAreas = static_cast<int>(limits::kMaxFinishAreas);
inline constexpr int kMaxRoadNodes = static_cast<int>(limits::kMaxRoadNodes);
inline constexpr int kMaxRoadLinks = static_cast<int>(limits::kMaxRoadLinks);
inline constexpr int kMaxAgents = static_cast<int>(limits::kMaxAgents);
inline constexpr std::size_t kMaxNameLength = limits::kMaxNameLength;

mission_t to_message(const Mission& mission, std::int64_t utime);

struct MissionDecodeResult {
  std::optional<Mission> mission;   // set exactly when errors is empty
  std::vector<std::string> errors;  // "key.path: reason", the scenario file's key paths
};

MissionDecodeResult from_message(const mission_t& message);

}  // namespace aloft::bridge
