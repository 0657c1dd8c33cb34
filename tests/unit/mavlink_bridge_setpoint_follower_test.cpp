// Tests of tools/mavlink/setpoint_follower.hpp: waypoints in order within the acceptance radius,
// a new id restarting, the holds (before any command, HOVER, command loss, the landing), the
// FINISH land trigger inside a finish area (boundary included), and the modes reported.
#include "setpoint_follower.hpp"

#include <gtest/gtest.h>

namespace aloft::mavlink_bridge {
namespace {

constexpr double kTolerance = 1e-12;

Command command(std::uint64_t sequence, Action action, std::vector<Vec2> waypoints,
                double heading_rad = 0.5) {
  Command c;
  c.sequence = sequence;
  c.action = action;
  c.waypoints = std::move(waypoints);
  c.camera_heading_rad = heading_rad;
  return c;
}

// Finish area [170, 190] x [170, 190], as in config/scenarios/default.yaml.
SetpointFollower follower(double radius_m = 1.0, double timeout_s = 0.5) {
  return SetpointFollower(FollowerSettings{radius_m, timeout_s},
                          {Box{{170.0, 170.0}, {190.0, 190.0}}});
}

void expect_setpoint(const SetpointFollower& f, double x, double y, double heading) {
  const std::optional<Setpoint> setpoint = f.setpoint();
  ASSERT_TRUE(setpoint.has_value());
  EXPECT_NEAR(setpoint->position.x(), x, kTolerance);
  EXPECT_NEAR(setpoint->position.y(), y, kTolerance);
  EXPECT_NEAR(setpoint->heading_rad, heading, kTolerance);
}

TEST(SetpointFollower, NothingBeforeThePositionThenHoldsWhereTheVehicleFirstWas) {
  SetpointFollower f = follower();
  EXPECT_FALSE(f.setpoint().has_value());
  EXPECT_EQ(f.mode(), FollowerMode::idle);
  f.observe(0.0, {10.0, 10.0}, 1.25);
  expect_setpoint(f, 10.0, 10.0, 1.25);
  // The hold stays where it began: a drifting vehicle is brought back, not followed.
  f.observe(0.1, {11.0, 9.5}, 1.0);
  expect_setpoint(f, 10.0, 10.0, 1.25);
  EXPECT_EQ(f.mode(), FollowerMode::idle);
  EXPECT_FALSE(f.command_age_s(0.1).has_value());
}

TEST(SetpointFollower, FliesTheWaypointsInOrderThenHoldsAtTheLast) {
  SetpointFollower f = follower(1.0);
  f.observe(0.0, {0.0, 0.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{10.0, 0.0}, {10.0, 10.0}, {0.0, 10.0}}, 0.7));
  expect_setpoint(f, 10.0, 0.0, 0.7);
  EXPECT_EQ(f.mode(), FollowerMode::flying);
  EXPECT_EQ(f.waypoint_index(), 0u);
  f.observe(0.1, {8.9, 0.0}, 0.7);  // 1.1 m short: not reached
  EXPECT_EQ(f.waypoint_index(), 0u);
  f.observe(0.2, {9.0, 0.0}, 0.7);  // exactly the radius: reached
  EXPECT_EQ(f.waypoint_index(), 1u);
  expect_setpoint(f, 10.0, 10.0, 0.7);
  f.observe(0.3, {10.2, 9.5}, 0.7);
  expect_setpoint(f, 0.0, 10.0, 0.7);
  f.observe(0.4, {0.5, 10.5}, 0.7);
  EXPECT_EQ(f.waypoint_index(), 3u);
  expect_setpoint(f, 0.0, 10.0, 0.7);  // held at the last
  EXPECT_EQ(f.mode(), FollowerMode::hovering);
}

TEST(SetpointFollower, WaypointsAlreadyReachedAreSkippedTogether) {
  SetpointFollower f = follower(2.0);
  f.observe(0.0, {5.0, 5.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{5.5, 5.0}, {6.0, 5.5}, {20.0, 5.0}}));
  EXPECT_EQ(f.waypoint_index(), 2u);
  expect_setpoint(f, 20.0, 5.0, 0.5);
}

TEST(SetpointFollower, TheSameIdChangesNothingANewIdStartsAtItsFirstWaypoint) {
  SetpointFollower f = follower();
  f.observe(0.0, {0.0, 0.0}, 0.0);
  const Command first = command(7, Action::fly, {{1.0, 0.0}, {30.0, 0.0}});
  f.take(0.0, first);
  f.observe(0.1, {1.0, 0.0}, 0.0);
  EXPECT_EQ(f.waypoint_index(), 1u);
  f.take(0.15, first);  // aloftd's heartbeat: the same id again
  EXPECT_EQ(f.waypoint_index(), 1u);
  expect_setpoint(f, 30.0, 0.0, 0.5);
  f.take(0.2, command(8, Action::fly, {{2.0, 2.0}, {40.0, 0.0}}, -1.0));
  EXPECT_EQ(f.waypoint_index(), 0u);
  expect_setpoint(f, 2.0, 2.0, -1.0);
}

TEST(SetpointFollower, HoverHoldsWhereTheVehicleWasWhenItCame) {
  SetpointFollower f = follower();
  f.observe(0.0, {0.0, 0.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{50.0, 0.0}}));
  f.observe(1.0, {8.0, 0.0}, 0.0);
  f.take(1.0, command(2, Action::hover, {{99.0, 99.0}}, 2.0));  // a hover's waypoints are ignored
  expect_setpoint(f, 8.0, 0.0, 2.0);
  EXPECT_EQ(f.mode(), FollowerMode::hovering);
  f.observe(1.3, {9.0, 0.3}, 2.0);  // overshoot: the hold stays
  expect_setpoint(f, 8.0, 0.0, 2.0);
}

TEST(SetpointFollower, AHoverBeforeAnyPositionHoldsAtTheFirstPosition) {
  SetpointFollower f = follower();
  f.take(0.0, command(1, Action::hover, {}, 1.5));
  EXPECT_FALSE(f.setpoint().has_value());
  f.observe(0.1, {3.0, 4.0}, 0.0);
  expect_setpoint(f, 3.0, 4.0, 1.5);
}

TEST(SetpointFollower, ClassifyWithoutWaypointsHoldsAndReportsClassifying) {
  SetpointFollower f = follower();
  f.observe(0.0, {20.0, 30.0}, 0.0);
  Command classify = command(3, Action::classify, {}, -2.0);
  classify.target = 0;
  f.take(0.0, classify);
  expect_setpoint(f, 20.0, 30.0, -2.0);
  EXPECT_EQ(f.mode(), FollowerMode::classifying);
}

TEST(SetpointFollower, CommandLossHoldsWhereTheVehicleIsAndTheyComeBack) {
  SetpointFollower f = follower(1.0, 0.5);
  f.observe(0.0, {0.0, 0.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{100.0, 0.0}}, 0.3));
  EXPECT_EQ(f.observe(0.25, {2.0, 0.0}, 0.3), FollowerEvent::none);
  EXPECT_EQ(f.observe(0.49, {3.9, 0.0}, 0.3), FollowerEvent::none);
  EXPECT_EQ(f.observe(0.5, {4.0, 0.0}, 0.3), FollowerEvent::commands_lost);
  EXPECT_TRUE(f.commands_lost());
  expect_setpoint(f, 4.0, 0.0, 0.3);  // where it was, the command's heading kept
  EXPECT_EQ(f.mode(), FollowerMode::hovering);
  EXPECT_EQ(f.observe(0.6, {4.6, 0.0}, 0.3), FollowerEvent::none);  // reported once
  expect_setpoint(f, 4.0, 0.0, 0.3);
  EXPECT_NEAR(*f.command_age_s(0.6), 0.6, kTolerance);
  // The same command again resumes it.
  EXPECT_EQ(f.take(2.0, command(1, Action::fly, {{100.0, 0.0}}, 0.3)),
            FollowerEvent::commands_back);
  EXPECT_FALSE(f.commands_lost());
  expect_setpoint(f, 100.0, 0.0, 0.3);
  EXPECT_EQ(f.mode(), FollowerMode::flying);
}

TEST(SetpointFollower, CommandLossIsNoticedWithoutANewPosition) {
  SetpointFollower f = follower(1.0, 0.5);
  f.observe(0.0, {1.0, 2.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{100.0, 0.0}}));
  EXPECT_EQ(f.check_commands(0.4), FollowerEvent::none);
  EXPECT_EQ(f.check_commands(0.5), FollowerEvent::commands_lost);
  expect_setpoint(f, 1.0, 2.0, 0.5);
  // Before any command there is nothing to lose.
  SetpointFollower idle = follower(1.0, 0.5);
  idle.observe(0.0, {0.0, 0.0}, 0.0);
  EXPECT_EQ(idle.check_commands(100.0), FollowerEvent::none);
}

TEST(SetpointFollower, FinishLandsOnlyInsideAFinishAreaBoundaryIncluded) {
  SetpointFollower f = follower();
  f.observe(0.0, {160.0, 180.0}, 0.0);
  f.take(0.0, command(1, Action::finish, {{180.0, 180.0}}));
  EXPECT_FALSE(f.land_due());
  f.observe(0.1, {169.99, 180.0}, 0.0);
  EXPECT_FALSE(f.land_due());
  f.observe(0.2, {170.0, 180.0}, 0.0);  // on the boundary
  EXPECT_TRUE(f.land_due());
  EXPECT_EQ(f.mode(), FollowerMode::flying);
  f.start_landing();
  EXPECT_FALSE(f.land_due());
  EXPECT_EQ(f.mode(), FollowerMode::landing);
  expect_setpoint(f, 170.0, 180.0, 0.5);  // holds where it is while the land is asked for
  f.take(0.3, command(2, Action::fly, {{0.0, 0.0}}));  // commands no longer move it
  expect_setpoint(f, 170.0, 180.0, 0.5);
  f.finish();
  EXPECT_EQ(f.mode(), FollowerMode::finished);
  EXPECT_FALSE(f.land_due());
}

TEST(SetpointFollower, AFlyThroughAFinishAreaDoesNotLand) {
  SetpointFollower f = follower();
  f.observe(0.0, {175.0, 175.0}, 0.0);
  f.take(0.0, command(1, Action::fly, {{200.0, 200.0}}));
  EXPECT_FALSE(f.land_due());
  // Nor does a finish while commands are lost.
  f.take(0.1, command(2, Action::finish, {{250.0, 250.0}}));
  EXPECT_TRUE(f.land_due());
  f.check_commands(1.0);
  EXPECT_FALSE(f.land_due());
}

}  // namespace
}  // namespace aloft::mavlink_bridge
