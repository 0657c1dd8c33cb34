// Tests of tools/mavlink/local_frame.hpp: aloft's frame to local NED and back, with numbers for
// the default bearing (90 degrees: +x east) and others, round trips, and both origins.
#include "local_frame.hpp"

#include "aloft/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace aloft::mavlink_bridge {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTolerance = 1e-9;

double radians(double degrees) { return degrees * kPi / 180.0; }

// The default mapping of aloft-sim's face: aloft (10, 10), the mission's start, is the home at
// NED (0, 0, 0); +x east.
LocalFrame east_frame() { return LocalFrame({10.0, 10.0}, {0.0, 0.0}, 0.0, radians(90.0)); }

TEST(LocalFrameWrap, AnglesLandInMinusPiExcludedToPiIncluded) {
  EXPECT_NEAR(wrap_angle_rad(0.0), 0.0, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(kPi), kPi, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(-kPi), kPi, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(3.0 * kPi), kPi, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(-7.0 * kPi / 6.0), 5.0 * kPi / 6.0, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(2.0 * kPi + 0.25), 0.25, kTolerance);
  EXPECT_NEAR(wrap_angle_rad(-0.25), -0.25, kTolerance);
}

TEST(LocalFrameEast, PointsAreNorthYEastX) {
  const LocalFrame frame = east_frame();
  // docs/frames.md's worked example: a vehicle at NED (N 120, E 40) is aloft (40, 120) with the
  // origin at aloft (0, 0); here the home is aloft (10, 10).
  const NorthEast ned = frame.to_ned({40.0, 120.0});
  EXPECT_NEAR(ned.north, 110.0, kTolerance);
  EXPECT_NEAR(ned.east, 30.0, kTolerance);
  const Vec2 back = frame.to_aloft({110.0, 30.0});
  EXPECT_NEAR(back.x(), 40.0, kTolerance);
  EXPECT_NEAR(back.y(), 120.0, kTolerance);
  const NorthEast start = frame.to_ned({10.0, 10.0});
  EXPECT_NEAR(start.north, 0.0, kTolerance);
  EXPECT_NEAR(start.east, 0.0, kTolerance);
}

TEST(LocalFrameEast, VelocitiesTurnWithoutTheOffset) {
  const LocalFrame frame = east_frame();
  const NorthEast ned = frame.velocity_to_ned({2.0, -5.0});  // 2 m/s east, 5 m/s south
  EXPECT_NEAR(ned.north, -5.0, kTolerance);
  EXPECT_NEAR(ned.east, 2.0, kTolerance);
  const Vec2 back = frame.velocity_to_aloft({-5.0, 2.0});
  EXPECT_NEAR(back.x(), 2.0, kTolerance);
  EXPECT_NEAR(back.y(), -5.0, kTolerance);
}

TEST(LocalFrameEast, HeadingsAreHalfPiMinusYaw) {
  const LocalFrame frame = east_frame();
  EXPECT_NEAR(frame.yaw_of_heading(0.0), kPi / 2.0, kTolerance);        // east
  EXPECT_NEAR(frame.yaw_of_heading(kPi / 2.0), 0.0, kTolerance);        // north
  EXPECT_NEAR(frame.yaw_of_heading(kPi / 3.0), kPi / 6.0, kTolerance);  // 60 deg ccw of east
  EXPECT_NEAR(frame.yaw_of_heading(5.0 * kPi / 3.0), 5.0 * kPi / 6.0, kTolerance);  // wrapped
  EXPECT_NEAR(frame.yaw_of_heading(kPi), -kPi / 2.0, kTolerance);                   // west
  // A camera pointed west (NED yaw 270 deg) is heading pi.
  EXPECT_NEAR(frame.heading_of_yaw(radians(270.0)), kPi, kTolerance);
  EXPECT_NEAR(frame.heading_of_yaw(0.0), kPi / 2.0, kTolerance);
}

TEST(LocalFrameNorth, WithXNorthEastIsMinusY) {
  // Bearing 0: +x north, so +y (90 deg ccw of +x) is west.
  const LocalFrame frame({10.0, 10.0}, {0.0, 0.0}, 0.0, 0.0);
  const NorthEast ned = frame.to_ned({13.0, 14.0});
  EXPECT_NEAR(ned.north, 3.0, kTolerance);
  EXPECT_NEAR(ned.east, -4.0, kTolerance);
  EXPECT_NEAR(frame.yaw_of_heading(kPi / 3.0), -kPi / 3.0, kTolerance);
  // docs/frames.md: the heading 5 pi / 3 has NED yaw -5 pi / 3, wrapped to pi / 3.
  EXPECT_NEAR(frame.yaw_of_heading(5.0 * kPi / 3.0), kPi / 3.0, kTolerance);
}

TEST(LocalFrameThirty, XAtBearingThirtyDegrees) {
  // +x at 30 deg east of north, so +y at -60 deg (60 deg west of north); reference at NED
  // (100, -50).
  const LocalFrame frame({0.0, 0.0}, {100.0, -50.0}, 0.0, radians(30.0));
  const NorthEast along_x = frame.to_ned({2.0, 0.0});
  EXPECT_NEAR(along_x.north, 100.0 + std::sqrt(3.0), kTolerance);
  EXPECT_NEAR(along_x.east, -50.0 + 1.0, kTolerance);
  const NorthEast along_y = frame.to_ned({0.0, 2.0});
  EXPECT_NEAR(along_y.north, 100.0 + 1.0, kTolerance);
  EXPECT_NEAR(along_y.east, -50.0 - std::sqrt(3.0), kTolerance);
  // Heading 0 (along +x) is yaw 30 deg; heading 90 deg (along +y) is yaw -60 deg.
  EXPECT_NEAR(frame.yaw_of_heading(0.0), radians(30.0), kTolerance);
  EXPECT_NEAR(frame.yaw_of_heading(kPi / 2.0), radians(-60.0), kTolerance);
}

TEST(LocalFrameRoundTrip, PointsVelocitiesAndHeadingsComeBack) {
  Rng rng(1717);
  for (int i = 0; i < 200; ++i) {
    const double bearing = rng.uniform(-2.0 * kPi, 2.0 * kPi);
    const LocalFrame frame({rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)},
                           {rng.uniform(-500.0, 500.0), rng.uniform(-500.0, 500.0)},
                           rng.uniform(-10.0, 10.0), bearing);
    const Vec2 point{rng.uniform(-1000.0, 1000.0), rng.uniform(-1000.0, 1000.0)};
    const Vec2 point_back = frame.to_aloft(frame.to_ned(point));
    EXPECT_NEAR(point_back.x(), point.x(), 1e-9);
    EXPECT_NEAR(point_back.y(), point.y(), 1e-9);
    const Vec2 velocity{rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)};
    const Vec2 velocity_back = frame.velocity_to_aloft(frame.velocity_to_ned(velocity));
    EXPECT_NEAR(velocity_back.x(), velocity.x(), 1e-12);
    EXPECT_NEAR(velocity_back.y(), velocity.y(), 1e-12);
    // Distances are kept: the map is a rotation (and a reflection: NED is left-handed).
    const NorthEast turned = frame.velocity_to_ned(velocity);
    EXPECT_NEAR(std::hypot(turned.north, turned.east), velocity.norm(), 1e-12);
    const double heading = rng.uniform(-10.0, 10.0);
    EXPECT_NEAR(frame.heading_of_yaw(frame.yaw_of_heading(heading)), wrap_angle_rad(heading), 1e-9);
    // The camera's axis points the same way in both frames.
    const double yaw = frame.yaw_of_heading(heading);
    const NorthEast axis = frame.velocity_to_ned({std::cos(heading), std::sin(heading)});
    EXPECT_NEAR(axis.north, std::cos(yaw), 1e-9);
    EXPECT_NEAR(axis.east, std::sin(yaw), 1e-9);
  }
}

TEST(LocalFrameOrigin, HomeNeedsTheHomePosition) {
  FrameSettings settings;  // origin home, bearing 90
  EXPECT_FALSE(frame_of(settings, {10.0, 20.0}, std::nullopt).has_value());
  const std::optional<LocalFrame> frame =
      frame_of(settings, {10.0, 20.0}, HomeNed{5.0, -3.0, -1.5});
  ASSERT_TRUE(frame.has_value());
  const NorthEast start = frame->to_ned({10.0, 20.0});
  EXPECT_NEAR(start.north, 5.0, kTolerance);
  EXPECT_NEAR(start.east, -3.0, kTolerance);
  const NorthEast east_of_start = frame->to_ned({11.0, 20.0});
  EXPECT_NEAR(east_of_start.north, 5.0, kTolerance);
  EXPECT_NEAR(east_of_start.east, -2.0, kTolerance);
  // 20 m above a home 1.5 m above the local origin.
  EXPECT_NEAR(frame->down_at_altitude(20.0), -21.5, kTolerance);
}

TEST(LocalFrameOrigin, LocalPutsTheOriginWhereTheSettingsSay) {
  FrameSettings settings;
  settings.origin = FrameOrigin::local;
  settings.local_origin = {100.0, 50.0};
  settings.x_axis_bearing_deg = 90.0;
  // The home is not needed, and is ignored when known.
  for (const std::optional<HomeNed>& home :
       {std::optional<HomeNed>{}, std::optional<HomeNed>{HomeNed{7.0, 8.0, -9.0}}}) {
    const std::optional<LocalFrame> frame = frame_of(settings, {10.0, 20.0}, home);
    ASSERT_TRUE(frame.has_value());
    const NorthEast origin = frame->to_ned({100.0, 50.0});
    EXPECT_NEAR(origin.north, 0.0, kTolerance);
    EXPECT_NEAR(origin.east, 0.0, kTolerance);
    const Vec2 start = frame->to_aloft({-30.0, -90.0});
    EXPECT_NEAR(start.x(), 10.0, kTolerance);
    EXPECT_NEAR(start.y(), 20.0, kTolerance);
    EXPECT_NEAR(frame->down_at_altitude(20.0), -20.0, kTolerance);
  }
}

}  // namespace
}  // namespace aloft::mavlink_bridge
