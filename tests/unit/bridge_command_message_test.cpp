// ALOFT_COMMAND both ways (daemon/bridge/command_message.*): every action with its waypoints and
// target survives the wire, and corrupted commands are refused with the field named.
#include "bridge/command_message.hpp"

#include "aloft/world/scenario_loader.hpp"

#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;
using test::first_target;
using test::over_the_wire;

Mission default_mission() { return test::shipped_scenario("default").mission; }

TEST(BridgeCommandMessage, EveryActionSurvivesTheWire) {
  const Mission mission = default_mission();
  const int target = first_target(mission);
  ASSERT_GE(target, 0);
  for (const Action action : {Action::fly, Action::hover, Action::classify, Action::finish}) {
    Command command;
    command.sequence = 41;
    command.action = action;
    command.waypoints = {{10.0, 20.0}, {30.5, 40.25}};
    command.camera_heading_rad = 1.25;
    if (action == Action::classify) command.target = target;
    const command_t message = over_the_wire(to_message(command, mission, 5));
    if (action == Action::classify)
      EXPECT_EQ(message.target_id, mission.agents[target].id);
    else
      EXPECT_EQ(message.target_id, "");
    const Decoded<Command> back = from_message(message, mission);
    ASSERT_TRUE(back.value) << back.error;
    EXPECT_EQ(back.value->sequence, 41u);
    EXPECT_EQ(back.value->action, action);
    EXPECT_EQ(back.value->waypoints, command.waypoints);
    EXPECT_EQ(back.value->camera_heading_rad, 1.25);
    EXPECT_EQ(back.value->target, action == Action::classify ? target : -1);
  }
}

TEST(BridgeCommandMessage, RefusesCorruptedCommandsNamingTheField) {
  const Mission mission = default_mission();
  Command fly;
  fly.action = Action::fly;
  fly.waypoints = {{10.0, 10.0}};
  const command_t good = to_message(fly, mission, 1);
  const auto error_of = [&](const command_t& m) { return from_message(m, mission).error; };
  command_t m = good;
  m.action = 4;
  EXPECT_EQ(error_of(m), "action: unknown action 4");
  m = good;
  m.num_waypoints = -1;
  EXPECT_EQ(error_of(m).rfind("waypoints: count -1", 0), 0u);
  m = good;
  m.waypoints[0].y_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of(m), "waypoints[0]: not finite");
  m = good;
  m.waypoints[0].x_m = 1e7;
  EXPECT_EQ(error_of(m), "waypoints[0]: outside the world");
  m = good;
  m.camera_heading_rad = -HUGE_VAL;
  EXPECT_EQ(error_of(m), "camera_heading_rad: not finite");
  m = good;
  m.action = command_t::ACTION_CLASSIFY;
  m.target_id = "";
  EXPECT_EQ(error_of(m), "target_id: '' is no observation target");
}

}  // namespace
}  // namespace aloft::bridge
