// The flight modes aloft-mavlink asks for and reads back, in the numbers of the two autopilots it
// speaks to (vehicle.autopilot): PX4's custom_mode packs a main and a sub mode (px4_custom_mode.h),
// ArduCopter's is the mode number itself. OFFBOARD (PX4) and GUIDED (ArduPilot) are where the
// vehicle follows the bridge's setpoints; HOLD (PX4 AUTO.LOITER) and LOITER are where it is
// handed back. Pure functions; any thread.
#pragma once

#include "messages.hpp"

#include <cstdint>
#include <string>

namespace aloft::mavlink_bridge {

enum class Autopilot { px4, ardupilot };

const char* autopilot_name(Autopilot autopilot);  // "px4", "ardupilot"

// DO_SET_MODE's base mode: custom_mode is meant.
inline constexpr float kBaseModeCustom = 1.0f;

// COMMAND_LONG DO_SET_MODE (176) for the mode where the vehicle follows setpoints: PX4 1, 6, 0;
// ArduPilot 1, 4 (GUIDED).
mavlink::CommandLong offboard_mode_request(Autopilot autopilot, std::uint8_t target_system,
                                           std::uint8_t target_component);
// DO_SET_MODE for the hand-back mode: PX4 1, 4, 3 (AUTO.LOITER, "Hold"); ArduPilot 1, 5 (LOITER).
mavlink::CommandLong hold_mode_request(Autopilot autopilot, std::uint8_t target_system,
                                       std::uint8_t target_component);
// COMPONENT_ARM_DISARM (400) with param1 1.
mavlink::CommandLong arm_request(std::uint8_t target_system, std::uint8_t target_component);
// NAV_LAND (21): land where the vehicle is.
mavlink::CommandLong land_request(std::uint8_t target_system, std::uint8_t target_component);
// REQUEST_MESSAGE (512) for HOME_POSITION (242).
mavlink::CommandLong home_position_request(std::uint8_t target_system,
                                           std::uint8_t target_component);

// What a HEARTBEAT's custom_mode is, for the autopilot named.
bool is_offboard_mode(Autopilot autopilot, std::uint32_t custom_mode);
bool is_hold_mode(Autopilot autopilot, std::uint32_t custom_mode);
// "OFFBOARD", "HOLD", "POSCTL", "LAND", ... (PX4); "GUIDED", "LOITER", "LAND", ... (ArduPilot);
// "custom 0x00060000" for a number it does not know.
std::string mode_name(Autopilot autopilot, std::uint32_t custom_mode);

// HEARTBEAT.base_mode has MAV_MODE_FLAG_SAFETY_ARMED.
inline bool is_armed(std::uint8_t base_mode) {
  return (base_mode & mavlink::kModeFlagSafetyArmed) != 0;
}

// "ACCEPTED", "TEMPORARILY_REJECTED", ... (MAV_RESULT), or the number.
std::string result_name(std::uint8_t result);
// "DO_SET_MODE", "COMPONENT_ARM_DISARM", "NAV_LAND", ... (MAV_CMD), or the number.
std::string command_name(std::uint16_t command);

}  // namespace aloft::mavlink_bridge
