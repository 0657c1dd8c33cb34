// Tests of tools/mavlink/autopilot_modes.hpp: the DO_SET_MODE numbers of PX4 and ArduCopter, the
// modes read back from a HEARTBEAT, and the names in the logs.
#include "autopilot_modes.hpp"

#include <gtest/gtest.h>

namespace aloft::mavlink_bridge {
namespace {

TEST(AutopilotModes, Px4RequestsCarryMainAndSubModes) {
  const mavlink::CommandLong offboard = offboard_mode_request(Autopilot::px4, 1, 1);
  EXPECT_EQ(offboard.command, 176);
  EXPECT_EQ(offboard.param1, 1.0f);
  EXPECT_EQ(offboard.param2, 6.0f);
  EXPECT_EQ(offboard.param3, 0.0f);
  EXPECT_EQ(offboard.target_system, 1);
  EXPECT_EQ(offboard.target_component, 1);
  const mavlink::CommandLong hold = hold_mode_request(Autopilot::px4, 3, 7);
  EXPECT_EQ(hold.command, 176);
  EXPECT_EQ(hold.param1, 1.0f);
  EXPECT_EQ(hold.param2, 4.0f);
  EXPECT_EQ(hold.param3, 3.0f);
  EXPECT_EQ(hold.target_system, 3);
  EXPECT_EQ(hold.target_component, 7);
}

TEST(AutopilotModes, ArdupilotRequestsCarryTheModeNumber) {
  const mavlink::CommandLong guided = offboard_mode_request(Autopilot::ardupilot, 1, 1);
  EXPECT_EQ(guided.param1, 1.0f);
  EXPECT_EQ(guided.param2, 4.0f);
  const mavlink::CommandLong loiter = hold_mode_request(Autopilot::ardupilot, 1, 1);
  EXPECT_EQ(loiter.param2, 5.0f);
}

TEST(AutopilotModes, OtherCommands) {
  const mavlink::CommandLong arm = arm_request(1, 1);
  EXPECT_EQ(arm.command, 400);
  EXPECT_EQ(arm.param1, 1.0f);
  EXPECT_EQ(land_request(1, 1).command, 21);
  const mavlink::CommandLong home = home_position_request(2, 1);
  EXPECT_EQ(home.command, 512);
  EXPECT_EQ(home.param1, 242.0f);
  EXPECT_EQ(home.target_system, 2);
}

TEST(AutopilotModes, Px4ModesReadBackFromCustomMode) {
  const std::uint32_t offboard = 6u << 16;
  const std::uint32_t hold = (4u << 16) | (3u << 24);
  const std::uint32_t land = (4u << 16) | (6u << 24);
  EXPECT_TRUE(is_offboard_mode(Autopilot::px4, offboard));
  EXPECT_FALSE(is_offboard_mode(Autopilot::px4, hold));
  EXPECT_TRUE(is_hold_mode(Autopilot::px4, hold));
  EXPECT_FALSE(is_hold_mode(Autopilot::px4, land));
  EXPECT_EQ(mode_name(Autopilot::px4, offboard), "OFFBOARD");
  EXPECT_EQ(mode_name(Autopilot::px4, hold), "HOLD");
  EXPECT_EQ(mode_name(Autopilot::px4, land), "LAND");
  EXPECT_EQ(mode_name(Autopilot::px4, 3u << 16), "POSCTL");
  EXPECT_EQ(mode_name(Autopilot::px4, (4u << 16) | (5u << 24)), "RTL");
  EXPECT_EQ(mode_name(Autopilot::px4, 0x00630000), "custom 0x00630000");
  EXPECT_EQ(mode_name(Autopilot::px4, (4u << 16) | (99u << 24)), "custom 0x63040000");
}

TEST(AutopilotModes, ArdupilotModesAreTheNumber) {
  EXPECT_TRUE(is_offboard_mode(Autopilot::ardupilot, 4));
  EXPECT_FALSE(is_offboard_mode(Autopilot::ardupilot, 6u << 16));
  EXPECT_TRUE(is_hold_mode(Autopilot::ardupilot, 5));
  EXPECT_EQ(mode_name(Autopilot::ardupilot, 4), "GUIDED");
  EXPECT_EQ(mode_name(Autopilot::ardupilot, 5), "LOITER");
  EXPECT_EQ(mode_name(Autopilot::ardupilot, 9), "LAND");
  EXPECT_EQ(mode_name(Autopilot::ardupilot, 1000), "custom 0x000003e8");
}

TEST(AutopilotModes, ArmedAndNames) {
  EXPECT_TRUE(is_armed(128 | 1));
  EXPECT_FALSE(is_armed(1));
  EXPECT_EQ(result_name(0), "ACCEPTED");
  EXPECT_EQ(result_name(1), "TEMPORARILY_REJECTED");
  EXPECT_EQ(result_name(5), "IN_PROGRESS");
  EXPECT_EQ(result_name(77), "result 77");
  EXPECT_EQ(command_name(176), "DO_SET_MODE");
  EXPECT_EQ(command_name(9999), "command 9999");
  EXPECT_STREQ(autopilot_name(Autopilot::ardupilot), "ardupilot");
}

}  // namespace
}  // namespace aloft::mavlink_bridge
