#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aloft/world/camera.hpp"

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;

Vec2 at(const Vec2& origin, double bearing_rad, double distance_m) {
  return origin + distance_m * Vec2(std::cos(bearing_rad), std::sin(bearing_rad));
}

TEST(Camera, InViewIsWithinRangeAndHalfTheFieldOfViewOfTheHeading) {
  const Vec2 origin(10.0, 20.0);
  const Camera camera(origin, 0.0, kPi / 2, 60.0);
  EXPECT_TRUE(camera.in_view(at(origin, 0.0, 59.999)));
  EXPECT_TRUE(camera.in_view(at(origin, 0.0, 60.0 - 1e-9)));
  EXPECT_FALSE(camera.in_view(at(origin, 0.0, 60.001)));
  EXPECT_TRUE(camera.in_view(at(origin, 44.0 * kPi / 180, 30.0)));
  EXPECT_TRUE(camera.in_view(at(origin, -44.0 * kPi / 180, 30.0)));
  EXPECT_FALSE(camera.in_view(at(origin, 46.0 * kPi / 180, 30.0)));
  EXPECT_FALSE(camera.in_view(at(origin, -46.0 * kPi / 180, 30.0)));
  EXPECT_FALSE(camera.in_view(at(origin, kPi, 10.0)));
  EXPECT_TRUE(camera.in_view(origin));  // the camera's own position counts as seen
}

TEST(Camera, HeadingsWrapAroundTheCircle) {
  const Vec2 origin(0.0, 0.0);
  // Heading −10° written as 350° and as −10° + 4π: the same footprint.
  for (const double heading : {350.0 * kPi / 180, -10.0 * kPi / 180 + 4 * kPi}) {
    const Camera camera(origin, heading, kPi / 2, 60.0);
    EXPECT_TRUE(camera.in_view(at(origin, 30.0 * kPi / 180, 20.0)));    // 40° off
    EXPECT_FALSE(camera.in_view(at(origin, 40.0 * kPi / 180, 20.0)));   // 50° off
    EXPECT_TRUE(camera.in_view(at(origin, -50.0 * kPi / 180, 20.0)));   // 40° off
    EXPECT_FALSE(camera.in_view(at(origin, -60.0 * kPi / 180, 20.0)));  // 50° off
  }
}

TEST(Camera, WideFieldsOfViewAndTheOmnidirectionalCircle) {
  const Vec2 origin(0.0, 0.0);
  const Camera wide(origin, 0.0, 1.5 * kPi, 60.0);  // 270°: only a 90° wedge behind is unseen
  EXPECT_TRUE(wide.in_view(at(origin, 130.0 * kPi / 180, 20.0)));
  EXPECT_FALSE(wide.in_view(at(origin, 140.0 * kPi / 180, 20.0)));
  const Camera omni = Camera::omnidirectional(origin, 60.0);
  EXPECT_TRUE(omni.is_omnidirectional());
  EXPECT_TRUE(omni.in_view(at(origin, kPi, 59.0)));
  EXPECT_TRUE(omni.in_view(at(origin, -kPi / 2, 59.0)));
  EXPECT_FALSE(omni.in_view(at(origin, kPi, 61.0)));
}

TEST(Camera, VisibleNeedsLineOfSightToo) {
  const SightBlockers blockers({Polygon({{20, -5}, {30, -5}, {30, 5}, {20, 5}})});
  const Camera camera({0.0, 0.0}, 0.0, kPi / 2, 60.0);
  EXPECT_TRUE(camera.in_view({40.0, 0.0}));
  EXPECT_FALSE(camera.visible({40.0, 0.0}, blockers));    // behind the building
  EXPECT_TRUE(camera.visible({40.0, 20.0}, blockers));    // beside it
  EXPECT_FALSE(camera.visible({-40.0, 20.0}, blockers));  // clear, but out of the view
  const Camera omni = Camera::omnidirectional({0.0, 0.0}, 60.0);
  EXPECT_TRUE(omni.visible({-40.0, 20.0}, blockers));
  EXPECT_FALSE(omni.visible({40.0, 0.0}, blockers));
}

}  // namespace
}  // namespace aloft
