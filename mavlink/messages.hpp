// The MAVLink messages aloft speaks (common.xml, MAVLink 2), as plain structs with the fields
// named as in the definitions, and the enumeration values it uses. Only these few: aloft-mavlink
// and aloft-sim's MAVLink face need no others (docs/vehicles.md says which flows where).
// Plain data; message_codec.hpp packs them.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>

namespace aloft::mavlink {

// MAV_TYPE, MAV_AUTOPILOT, MAV_COMPONENT
constexpr std::uint8_t kTypeQuadrotor = 2;
constexpr std::uint8_t kTypeGcs = 6;
constexpr std::uint8_t kTypeOnboardController = 18;
constexpr std::uint8_t kAutopilotArdupilot = 3;
constexpr std::uint8_t kAutopilotInvalid = 8;  // not an autopilot (a companion computer)
constexpr std::uint8_t kAutopilotPx4 = 12;
constexpr std::uint8_t kComponentAutopilot = 1;
constexpr std::uint8_t kComponentOnboardComputer = 191;

// MAV_MODE_FLAG (HEARTBEAT.base_mode) and MAV_STATE (system_status)
constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
constexpr std::uint8_t kModeFlagSafetyArmed = 128;
constexpr std::uint8_t kStateStandby = 3;
constexpr std::uint8_t kStateActive = 4;

// MAV_LANDED_STATE
constexpr std::uint8_t kLandedOnGround = 1;
constexpr std::uint8_t kLandedInAir = 2;

// MAV_CMD and MAV_RESULT
constexpr std::uint16_t kCommandNavReturnToLaunch = 20;
constexpr std::uint16_t kCommandNavLand = 21;
constexpr std::uint16_t kCommandDoSetMode = 176;
constexpr std::uint16_t kCommandComponentArmDisarm = 400;
constexpr std::uint16_t kCommandSetMessageInterval = 511;
constexpr std::uint16_t kCommandRequestMessage = 512;
constexpr std::uint8_t kResultAccepted = 0;
constexpr std::uint8_t kResultTemporarilyRejected = 1;
constexpr std::uint8_t kResultDenied = 2;
constexpr std::uint8_t kResultUnsupported = 3;
constexpr std::uint8_t kResultFailed = 4;

// MAV_FRAME and POSITION_TARGET_TYPEMASK
constexpr std::uint8_t kFrameLocalNed = 1;
constexpr std::uint16_t kIgnoreVelocity = 8 | 16 | 32;
constexpr std::uint16_t kIgnoreAcceleration = 64 | 128 | 256;
constexpr std::uint16_t kIgnoreYawRate = 2048;
// Position and yaw only: what aloft-mavlink streams.
constexpr std::uint16_t kPositionAndYaw = kIgnoreVelocity | kIgnoreAcceleration | kIgnoreYawRate;

// MAV_SEVERITY (STATUSTEXT)
constexpr std::uint8_t kSeverityError = 3;
constexpr std::uint8_t kSeverityWarning = 4;
constexpr std::uint8_t kSeverityInfo = 6;

// PX4's custom_mode: main mode in bits 16-23, sub mode in bits 24-31 (px4_custom_mode.h).
constexpr std::uint8_t kPx4MainPosctl = 3;
constexpr std::uint8_t kPx4MainAuto = 4;
constexpr std::uint8_t kPx4MainOffboard = 6;
constexpr std::uint8_t kPx4SubAutoLoiter = 3;  // "Hold"
constexpr std::uint8_t kPx4SubAutoRtl = 5;
constexpr std::uint8_t kPx4SubAutoLand = 6;
constexpr std::uint32_t px4_custom_mode(std::uint8_t main_mode, std::uint8_t sub_mode = 0) {
  return (std::uint32_t{main_mode} << 16) | (std::uint32_t{sub_mode} << 24);
}
// ArduCopter's custom_mode is the mode number itself.
constexpr std::uint32_t kCopterGuided = 4;
constexpr std::uint32_t kCopterLoiter = 5;
constexpr std::uint32_t kCopterLand = 9;

struct Heartbeat {  // HEARTBEAT (0)
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 0;
  std::uint8_t autopilot = 0;
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 0;
  std::uint8_t mavlink_version = 3;

  bool operator==(const Heartbeat&) const = default;
};

struct Attitude {  // ATTITUDE (30): radians, yaw clockwise from north
  std::uint32_t time_boot_ms = 0;
  float roll = 0, pitch = 0, yaw = 0;
  float rollspeed = 0, pitchspeed = 0, yawspeed = 0;

  bool operator==(const Attitude&) const = default;
};

struct LocalPositionNed {  // LOCAL_POSITION_NED (32): metres and m/s, north-east-down
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;

  bool operator==(const LocalPositionNed&) const = default;
};

struct CommandLong {  // COMMAND_LONG (76)
  float param1 = 0, param2 = 0, param3 = 0, param4 = 0, param5 = 0, param6 = 0, param7 = 0;
  std::uint16_t command = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t confirmation = 0;

  bool operator==(const CommandLong&) const = default;
};

struct CommandAck {  // COMMAND_ACK (77), with its extensions
  std::uint16_t command = 0;
  std::uint8_t result = 0;
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;

  bool operator==(const CommandAck&) const = default;
};

struct SetPositionTargetLocalNed {  // SET_POSITION_TARGET_LOCAL_NED (84)
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0, yaw_rate = 0;
  std::uint16_t type_mask = 0;
  std::uint8_t target_system = 0;
  std::uint8_t target_component = 0;
  std::uint8_t coordinate_frame = kFrameLocalNed;

  bool operator==(const SetPositionTargetLocalNed&) const = default;
};

struct PositionTargetLocalNed {  // POSITION_TARGET_LOCAL_NED (85): the setpoint being flown
  std::uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0;
  float vx = 0, vy = 0, vz = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw = 0, yaw_rate = 0;
  std::uint16_t type_mask = 0;
  std::uint8_t coordinate_frame = kFrameLocalNed;

  bool operator==(const PositionTargetLocalNed&) const = default;
};

struct HomePosition {  // HOME_POSITION (242), with its extension
  std::int32_t latitude = 0, longitude = 0, altitude = 0;  // degE7, degE7, mm
  float x = 0, y = 0, z = 0;                               // local NED, m
  std::array<float, 4> q{1, 0, 0, 0};
  float approach_x = 0, approach_y = 0, approach_z = 0;
  std::uint64_t time_usec = 0;

  bool operator==(const HomePosition&) const = default;
};

struct ExtendedSysState {  // EXTENDED_SYS_STATE (245)
  std::uint8_t vtol_state = 0;
  std::uint8_t landed_state = 0;

  bool operator==(const ExtendedSysState&) const = default;
};

struct StatusText {  // STATUSTEXT (253), with its extensions; text at most 50 bytes
  std::uint8_t severity = kSeverityInfo;
  std::string text;
  std::uint16_t id = 0;
  std::uint8_t chunk_seq = 0;

  bool operator==(const StatusText&) const = default;
};

using Message = std::variant<Heartbeat, Attitude, LocalPositionNed, CommandLong, CommandAck,
                             SetPositionTargetLocalNed, PositionTargetLocalNed, HomePosition,
                             ExtendedSysState, StatusText>;

}  // namespace aloft::mavlink
