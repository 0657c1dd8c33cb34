// One message of each kind aloft speaks over MAVLink, every field set to a distinctive non-zero
// value (negative where the type is signed, fractions that binary floats cannot hold exactly, a
// 64-bit time above 2^53), so that a field misplaced or misread shows. Shared test data for the
// codec and framing unit tests, the wire test's mavlink_wire_frames and the fuzz seeds
// (make_corpus.cpp), so they all exercise the same values. Each call returns a new vector the
// caller owns, in the order of Message's alternatives; any thread may call it.
#pragma once

#include "messages.hpp"

#include <vector>

namespace aloft::mavlink::test {

inline std::vector<Message> sample_messages() {
  Heartbeat heartbeat;
  heartbeat.custom_mode = px4_custom_mode(kPx4MainAuto, kPx4SubAutoLoiter);
  heartbeat.type = kTypeQuadrotor;
  heartbeat.autopilot = kAutopilotPx4;
  heartbeat.base_mode = kModeFlagCustomModeEnabled | kModeFlagSafetyArmed;
  heartbeat.system_status = kStateActive;
  heartbeat.mavlink_version = 3;

  Attitude attitude;
  attitude.time_boot_ms = 123456;
  attitude.roll = 0.1f;
  attitude.pitch = -0.25f;
  attitude.yaw = 2.75f;
  attitude.rollspeed = 0.0625f;
  attitude.pitchspeed = -0.3f;
  attitude.yawspeed = 1.5f;

  LocalPositionNed position;
  position.time_boot_ms = 654321;
  position.x = 12.5f;
  position.y = -7.2f;
  position.z = -20.0f;
  position.vx = 1.1f;
  position.vy = -0.3f;
  position.vz = 0.05f;

  CommandLong command;
  command.param1 = 1.0f;
  command.param2 = 6.0f;
  command.param3 = 3.5f;
  command.param4 = -4.25f;
  command.param5 = 47.397742f;
  command.param6 = 8.545594f;
  command.param7 = 488.5f;
  command.command = kCommandDoSetMode;
  command.target_system = 7;
  command.target_component = 9;
  command.confirmation = 2;

  CommandAck ack;
  ack.command = kCommandComponentArmDisarm;
  ack.result = kResultTemporarilyRejected;
  ack.progress = 55;
  ack.result_param2 = -123456;
  ack.target_system = 5;
  ack.target_component = kComponentOnboardComputer;

  SetPositionTargetLocalNed setpoint;
  setpoint.time_boot_ms = 987654;
  setpoint.x = 10.5f;
  setpoint.y = -3.25f;
  setpoint.z = -20.0f;
  setpoint.vx = 0.5f;
  setpoint.vy = -0.75f;
  setpoint.vz = 0.125f;
  setpoint.afx = 0.01f;
  setpoint.afy = -0.02f;
  setpoint.afz = 0.03f;
  setpoint.yaw = 1.2345f;
  setpoint.yaw_rate = -0.0625f;
  setpoint.type_mask = kPositionAndYaw;
  setpoint.target_system = 3;
  setpoint.target_component = 4;
  setpoint.coordinate_frame = kFrameLocalNed;

  PositionTargetLocalNed target;
  target.time_boot_ms = 4000123;
  target.x = -1.5f;
  target.y = 2.25f;
  target.z = -19.5f;
  target.vx = -0.1f;
  target.vy = 0.2f;
  target.vz = -0.3f;
  target.afx = 0.4f;
  target.afy = -0.5f;
  target.afz = 0.6f;
  target.yaw = -2.5f;
  target.yaw_rate = 0.7f;
  target.type_mask = kPositionAndYaw | 1024;
  target.coordinate_frame = kFrameLocalNed;

  HomePosition home;
  home.latitude = 473977420;
  home.longitude = -1224194000;
  home.altitude = 488000;
  home.x = 1.5f;
  home.y = -2.5f;
  home.z = 0.25f;
  home.q = {0.5f, -0.5f, 0.5f, 0.7f};
  home.approach_x = 3.0f;
  home.approach_y = -4.0f;
  home.approach_z = 5.5f;
  home.time_usec = 0x0123456789ABCDEFull;

  ExtendedSysState state;
  state.vtol_state = 3;
  state.landed_state = kLandedInAir;

  StatusText text;
  text.severity = kSeverityWarning;
  text.text = "Offboard control lost: HOLD";
  text.id = 4660;
  text.chunk_seq = 7;

  return {heartbeat, attitude, position, command, ack, setpoint, target, home, state, text};
}

}  // namespace aloft::mavlink::test
