#include "autopilot_modes.hpp"

#include <cstdio>

namespace aloft::mavlink_bridge {
namespace {

constexpr std::uint8_t kResultInProgress = 5;

mavlink::CommandLong command_to(std::uint16_t command, std::uint8_t target_system,
                                std::uint8_t target_component) {
  mavlink::CommandLong message;
  message.command = command;
  message.target_system = target_system;
  message.target_component = target_component;
  return message;
}

mavlink::CommandLong set_mode(std::uint8_t target_system, std::uint8_t target_component,
                              float custom_mode, float custom_sub_mode) {
  mavlink::CommandLong message =
      command_to(mavlink::kCommandDoSetMode, target_system, target_component);
  message.param1 = kBaseModeCustom;
  message.param2 = custom_mode;
  message.param3 = custom_sub_mode;
  return message;
}

std::uint8_t px4_main(std::uint32_t custom_mode) { return (custom_mode >> 16) & 0xFF; }
std::uint8_t px4_sub(std::uint32_t custom_mode) { return (custom_mode >> 24) & 0xFF; }

std::string unknown_mode(std::uint32_t custom_mode) {
  char text[32];
  std::snprintf(text, sizeof text, "custom 0x%08x", static_cast<unsigned>(custom_mode));
  return text;
}

// px4_custom_mode.h's names, as QGroundControl shows them.
std::string px4_mode_name(std::uint32_t custom_mode) {
  switch (px4_main(custom_mode)) {
    case 1: return "MANUAL";
    case 2: return "ALTCTL";
    case mavlink::kPx4MainPosctl: return "POSCTL";
    case mavlink::kPx4MainAuto:
      switch (px4_sub(custom_mode)) {
        case 1: return "READY";
        case 2: return "TAKEOFF";
        case mavlink::kPx4SubAutoLoiter: return "HOLD";
        case 4: return "MISSION";
        case mavlink::kPx4SubAutoRtl: return "RTL";
        case mavlink::kPx4SubAutoLand: return "LAND";
        case 8: return "FOLLOW";
        case 9: return "PRECLAND";
        default: return unknown_mode(custom_mode);
      }
    case 5: return "ACRO";
    case mavlink::kPx4MainOffboard: return "OFFBOARD";
    case 7: return "STABILIZED";
    default: return unknown_mode(custom_mode);
  }
}

// ArduCopter's mode numbers (its Copter::Mode::Number).
std::string copter_mode_name(std::uint32_t custom_mode) {
  switch (custom_mode) {
    case 0: return "STABILIZE";
    case 1: return "ACRO";
    case 2: return "ALT_HOLD";
    case 3: return "AUTO";
    case mavlink::kCopterGuided: return "GUIDED";
    case mavlink::kCopterLoiter: return "LOITER";
    case 6: return "RTL";
    case 7: return "CIRCLE";
    case mavlink::kCopterLand: return "LAND";
    case 16: return "POSHOLD";
    case 17: return "BRAKE";
    default: return unknown_mode(custom_mode);
  }
}

}  // namespace

const char* autopilot_name(Autopilot autopilot) {
  return autopilot == Autopilot::px4 ? "px4" : "ardupilot";
}

mavlink::CommandLong offboard_mode_request(Autopilot autopilot, std::uint8_t target_system,
                                           std::uint8_t target_component) {
  if (autopilot == Autopilot::px4)
    return set_mode(target_system, target_component, mavlink::kPx4MainOffboard, 0);
  return set_mode(target_system, target_component, mavlink::kCopterGuided, 0);
}

mavlink::CommandLong hold_mode_request(Autopilot autopilot, std::uint8_t target_system,
                                       std::uint8_t target_component) {
  if (autopilot == Autopilot::px4)
    return set_mode(target_system, target_component, mavlink::kPx4MainAuto,
                    mavlink::kPx4SubAutoLoiter);
  return set_mode(target_system, target_component, mavlink::kCopterLoiter, 0);
}

mavlink::CommandLong arm_request(std::uint8_t target_system, std::uint8_t target_component) {
  mavlink::CommandLong message =
      command_to(mavlink::kCommandComponentArmDisarm, target_system, target_component);
  message.param1 = 1.0f;
  return message;
}

mavlink::CommandLong land_request(std::uint8_t target_system, std::uint8_t target_component) {
  // PX4 and ArduCopter take a COMMAND_LONG NAV_LAND as "switch to LAND", landing where the
  // vehicle is whatever the position parameters say; zeros keep every receiver's finiteness
  // checks happy.
  return command_to(mavlink::kCommandNavLand, target_system, target_component);
}

mavlink::CommandLong home_position_request(std::uint8_t target_system,
                                           std::uint8_t target_component) {
  mavlink::CommandLong message =
      command_to(mavlink::kCommandRequestMessage, target_system, target_component);
  message.param1 = 242.0f;  // HOME_POSITION's id
  return message;
}

bool is_offboard_mode(Autopilot autopilot, std::uint32_t custom_mode) {
  if (autopilot == Autopilot::px4) return px4_main(custom_mode) == mavlink::kPx4MainOffboard;
  return custom_mode == mavlink::kCopterGuided;
}

bool is_hold_mode(Autopilot autopilot, std::uint32_t custom_mode) {
  if (autopilot == Autopilot::px4)
    return px4_main(custom_mode) == mavlink::kPx4MainAuto &&
           px4_sub(custom_mode) == mavlink::kPx4SubAutoLoiter;
  return custom_mode == mavlink::kCopterLoiter;
}

std::string mode_name(Autopilot autopilot, std::uint32_t custom_mode) {
  return autopilot == Autopilot::px4 ? px4_mode_name(custom_mode) : copter_mode_name(custom_mode);
}

std::string result_name(std::uint8_t result) {
  switch (result) {
    case mavlink::kResultAccepted: return "ACCEPTED";
    case mavlink::kResultTemporarilyRejected: return "TEMPORARILY_REJECTED";
    case mavlink::kResultDenied: return "DENIED";
    case mavlink::kResultUnsupported: return "UNSUPPORTED";
    case mavlink::kResultFailed: return "FAILED";
    case kResultInProgress: return "IN_PROGRESS";
    default: return "result " + std::to_string(result);
  }
}

std::string command_name(std::uint16_t command) {
  switch (command) {
    case mavlink::kCommandNavReturnToLaunch: return "NAV_RETURN_TO_LAUNCH";
    case mavlink::kCommandNavLand: return "NAV_LAND";
    case mavlink::kCommandDoSetMode: return "DO_SET_MODE";
    case mavlink::kCommandComponentArmDisarm: return "COMPONENT_ARM_DISARM";
    case mavlink::kCommandSetMessageInterval: return "SET_MESSAGE_INTERVAL";
    case mavlink::kCommandRequestMessage: return "REQUEST_MESSAGE";
    default: return "command " + std::to_string(command);
  }
}

}  // namespace aloft::mavlink_bridge
