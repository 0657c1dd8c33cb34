// The messages an offboard computer sends a PX4 autopilot, for the tests of aloft-sim's PX4 face
// (tests/unit/sim_px4_emulation_test.cpp, tests/integration/sim_mavlink_test.cpp): a position
// and yaw setpoint in local NED and COMMAND_LONGs, addressed to system 1's autopilot unless told.
// Header-only, plain values.
#pragma once

#include "messages.hpp"

#include <cstdint>

namespace aloft::mavlink::test {

inline constexpr float kSetpointDown_m = -20.0f;  // 20 m up: z is down

inline SetPositionTargetLocalNed position_setpoint(float north_m, float east_m,
                                                   float yaw_rad = 0.0f,
                                                   std::uint8_t target_system = 1) {
  SetPositionTargetLocalNed setpoint;
  setpoint.x = north_m;
  setpoint.y = east_m;
  setpoint.z = kSetpointDown_m;
  setpoint.yaw = yaw_rad;
  setpoint.type_mask = kPositionAndYaw;
  setpoint.coordinate_frame = kFrameLocalNed;
  setpoint.target_system = target_system;
  setpoint.target_component = kComponentAutopilot;
  return setpoint;
}

inline CommandLong command_long(std::uint16_t command, float param1 = 0, float param2 = 0,
                                float param3 = 0, std::uint8_t target_system = 1) {
  CommandLong message;
  message.command = command;
  message.param1 = param1;
  message.param2 = param2;
  message.param3 = param3;
  message.target_system = target_system;
  message.target_component = kComponentAutopilot;
  return message;
}

// MAV_CMD_DO_SET_MODE to a PX4 main mode (and sub mode), the custom-mode flag set.
inline CommandLong px4_set_mode(std::uint8_t main_mode, std::uint8_t sub_mode = 0,
                                std::uint8_t target_system = 1) {
  return command_long(kCommandDoSetMode, kModeFlagCustomModeEnabled, main_mode, sub_mode,
                      target_system);
}

inline CommandLong px4_offboard(std::uint8_t target_system = 1) {
  return px4_set_mode(kPx4MainOffboard, 0, target_system);
}
inline CommandLong px4_hold(std::uint8_t target_system = 1) {
  return px4_set_mode(kPx4MainAuto, kPx4SubAutoLoiter, target_system);
}
inline CommandLong arm(std::uint8_t target_system = 1) {
  return command_long(kCommandComponentArmDisarm, 1, 0, 0, target_system);
}

}  // namespace aloft::mavlink::test
