// What the vehicle's sensors report (docs/model.md §3): a sensor tick's detections with the camera
// they were seen through, and a classification. The truth simulator produces them and aloftd takes
// them in from the bus, so they live in world, below both drivers' parts. Plain values; any thread.
#pragma once

#include <optional>
#include <vector>

#include "aloft/geometry/vec2.hpp"
#include "aloft/world/camera.hpp"

namespace aloft {

// One sensor tick: the camera as it was, and per agent (parallel to mission.agents) a reported
// position or nothing.
struct SensorFrame {
  double time_s = 0.0;
  Camera camera;
  std::vector<std::optional<Vec2>> detections;
};

struct ClassificationEvent {
  double time_s = 0.0;
  int target = -1;  // index in mission.agents
};

}  // namespace aloft
