// What aloft-sim (or a real vehicle's adapter) publishes, both ways: ALOFT_VEHICLE_STATE,
// ALOFT_DETECTIONS, ALOFT_CLASSIFICATION and ALOFT_SCORE. Encoding names agents by their mission
// ids; decoding maps ids back to mission indices and refuses, naming the field, a message with a
// non-finite number, a position outside the world, an unknown id or enumeration, or an absurd
// count. Pure functions of their arguments (the Mission is borrowed for the call); any thread.
#pragma once

#include "aloft/classification_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "aloft/world/scenario.hpp"
#include "aloft/world/sensor_frame.hpp"
#include "bridge/decoded.hpp"

#include <cstdint>

namespace aloft::bridge {

enum class VehicleMode : std::int8_t { idle, flying, hovering, classifying, finished };

// The vehicle as ALOFT_VEHICLE_STATE reports it; the pose is known exactly (docs/model.md,
// "Conventions").
struct VehicleState {
  double time_s = 0.0;  // episode time
  Vec2 position{0.0, 0.0};
  Vec2 velocity{0.0, 0.0};
  double camera_heading_rad = 0.0;
  VehicleMode mode = VehicleMode::idle;
  bool episode_over = false;
};

// The score as ALOFT_SCORE reports it.
struct ScoreReport {
  double time_s = 0.0;
  Score score;
  int classified_targets = 0;
  bool finished = false;
  std::int64_t refused_commands = 0;
};

// A vehicle faster than this many times its mission speed is a corrupted message.
inline constexpr double kMaxSpeedFactor = 10.0;

vehicle_state_t to_message(const VehicleState& state, std::int64_t utime);
Decoded<VehicleState> from_message(const vehicle_state_t& message, const Mission& mission);

// frame.detections is parallel to mission.agents (nothing: no detection of that agent).
detections_t to_message(const SensorFrame& frame, const Mission& mission, std::int64_t utime);
// Also refuses a detection farther from the camera than its range plus the noise's reach
// (P_max / α, docs/model.md, "radial detection noise": no draw of the model lands there) and two
// detections of one agent.
Decoded<SensorFrame> from_message(const detections_t& message, const Mission& mission);

classification_t to_message(const ClassificationEvent& event, const Mission& mission,
                            std::int64_t utime);
// Refuses an id that is not an observation target of the mission.
Decoded<ClassificationEvent> from_message(const classification_t& message, const Mission& mission);

score_t to_message(const ScoreReport& report, std::int64_t utime);
Decoded<ScoreReport> from_message(const score_t& message);

}  // namespace aloft::bridge
