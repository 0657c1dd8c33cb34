// CollisionWorld: exact point queries, and FCL's segment and clearance queries cross-checked
// against exact 2D distances.
#include "aloft/geometry/collision_world.hpp"

#include "aloft/core/random.hpp"
#include "aloft/geometry/segment.hpp"

#include "support/random_polygons.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace aloft {
namespace {

Polygon square(double x0, double y0, double side) {
  return Polygon({{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}});
}

// U shape opening upwards: outer 0..30 x 0..30, notch 10..20 x 10..30.
Polygon u_shape() {
  return Polygon({{0, 0}, {30, 0}, {30, 30}, {20, 30}, {20, 10}, {10, 10}, {10, 30}, {0, 30}});
}

// Exact 2D distance from segment ab to the closed polygon.
double exact_distance(const Polygon& polygon, const Vec2& a, const Vec2& b) {
  if (polygon.contains(a) || polygon.contains(b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best =
        std::min(best, distance_segment_to_segment(a, b, polygon.vertex(i), polygon.edge_end(i)));
  return best;
}

TEST(CollisionWorld, EmptyWorldIsFreeEverywhere) {
  const CollisionWorld world;
  EXPECT_TRUE(world.is_free({1.0, 2.0}));
  EXPECT_EQ(world.clearance({1.0, 2.0}), std::numeric_limits<double>::infinity());
  EXPECT_TRUE(world.is_segment_free({0, 0}, {100, 100}, 5.0));
}

TEST(CollisionWorld, RejectsInvalidPolygonByIndex) {
  const Polygon bow_tie({{0, 0}, {10, 10}, {10, 0}, {0, 10}});
  try {
    CollisionWorld world({square(0, 0, 1), bow_tie});
    FAIL() << "bow-tie accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("polygon 1"), std::string::npos) << error.what();
  }
}

TEST(CollisionWorld, RejectsNegativeMargin) {
  const CollisionWorld world({square(0, 0, 10)});
  EXPECT_THROW(world.is_segment_free({20, 0}, {30, 0}, -1.0), std::invalid_argument);
  EXPECT_THROW(world.is_segment_free({20, 0}, {30, 0}, std::nan("")), std::invalid_argument);
}

Polygon random_star(Rng& rng, const Vec2& center, double max_radius_m) {
  return test_support::random_star(rng, center, max_radius_m, 8);
}

std::vector<Polygon> random_world(Rng& rng) {
  std::vector<Polygon> polygons;
  while (polygons.size() < 6) {
    Polygon star = random_star(rng, {rng.uniform(20, 180), rng.uniform(20, 180)}, 20.0);
    if (!Polygon::validate(star.vertices())) polygons.push_back(std::move(star));
  }
  return polygons;
}

TEST(CollisionWorld, PointQueriesOnSquareAndUShape) {
  const Polygon u = u_shape();
  const CollisionWorld world({square(100, 100, 10), u});
  EXPECT_FALSE(world.is_free({105, 105}));
  EXPECT_FALSE(world.is_free({110, 105}));  // boundary is not free
  EXPECT_TRUE(world.is_free({111, 105}));
  EXPECT_TRUE(world.is_free({15, 20}));  // in the U's notch
  EXPECT_FALSE(world.is_free({5, 20}));  // in the U's left arm
  EXPECT_EQ(world.clearance({105, 105}), 0.0);
  EXPECT_NEAR(world.clearance({113, 105}), 3.0, 1e-9);
  EXPECT_NEAR(world.clearance({113, 114}), 5.0,
              1e-9);                                  // to the corner (110, 110): a 3-4-5 triangle
  EXPECT_NEAR(world.clearance({15, 20}), 5.0, 1e-9);  // notch walls at x = 10 and x = 20
  EXPECT_NEAR(world.clearance({15, 40}), std::hypot(5.0, 10.0), 1e-9);  // to the notch's corners
}

TEST(CollisionWorld, SegmentQueries) {
  const CollisionWorld world({square(100, 100, 10), u_shape()});
  EXPECT_FALSE(world.is_segment_free({90, 105}, {120, 105}, 0.0));   // straight through
  EXPECT_FALSE(world.is_segment_free({102, 102}, {108, 108}, 0.0));  // wholly inside
  EXPECT_FALSE(world.is_segment_free({110, 105}, {120, 105}, 0.0));  // ends on the boundary
  EXPECT_TRUE(world.is_segment_free({90, 112}, {120, 112}, 1.9));    // passes 2 m above
  EXPECT_FALSE(world.is_segment_free({90, 112}, {120, 112}, 2.1));
  EXPECT_TRUE(world.is_segment_free({111, 90}, {111, 120}, 0.0));  // 1 m beside the right edge
  // Down into the U's notch: the walls are 5 m away on either side, the floor at y = 10.
  EXPECT_TRUE(world.is_segment_free({15, 40}, {15, 16}, 4.9));
  EXPECT_FALSE(world.is_segment_free({15, 40}, {15, 16}, 5.1));
  EXPECT_FALSE(world.is_segment_free({15, 40}, {15, 14}, 4.9));  // within 4 m of the floor
  // Zero-length segments are points.
  EXPECT_TRUE(world.is_segment_free({15, 20}, {15, 20}, 4.9));
  EXPECT_FALSE(world.is_segment_free({15, 20}, {15, 20}, 5.1));
  EXPECT_FALSE(world.is_segment_free({105, 105}, {105, 105}, 0.0));
}

TEST(CollisionWorld, SegmentGrazingACornerIsNotFreeAtZeroMargin) {
  const CollisionWorld world({square(0, 0, 10)});
  EXPECT_FALSE(world.is_segment_free({5, 15}, {15, 5}, 0.0));  // touches only (10, 10)
  EXPECT_TRUE(world.is_segment_free({5, 15.01}, {15.01, 5}, 0.0));
}

// FCL against exact 2D distances on random star-shaped worlds. libccd's GJK tolerance is 1e-6 m;
// segments whose exact distance lies within 1e-4 m (100 x that) of the margin are left out.
TEST(CollisionWorld, FclAgreesWithExactDistancesInRandomWorlds) {
  Rng rng(20240611);
  int compared = 0, left_out = 0;
  for (int world_index = 0; world_index < 10; ++world_index) {
    const std::vector<Polygon> polygons = random_world(rng);
    const CollisionWorld world(polygons);
    for (int query = 0; query < 200; ++query) {
      const Vec2 a(rng.uniform(0, 200), rng.uniform(0, 200));
      const Vec2 b = a + Vec2(rng.uniform(-40, 40), rng.uniform(-40, 40));
      const double margin_m = query % 4 == 0 ? 0.0 : rng.uniform(0.0, 10.0);
      double exact_segment = std::numeric_limits<double>::infinity();
      double exact_point = std::numeric_limits<double>::infinity();
      for (const Polygon& polygon : polygons) {
        exact_segment = std::min(exact_segment, exact_distance(polygon, a, b));
        exact_point = std::min(exact_point, polygon.distance(a));
      }
      ASSERT_NEAR(world.clearance(a), exact_point, 1e-9) << a.transpose();
      const bool ambiguous = margin_m > 0.0 && std::abs(exact_segment - margin_m) < 1e-4;
      if (ambiguous) {
        ++left_out;
        continue;
      }
      ++compared;
      ASSERT_EQ(world.is_segment_free(a, b, margin_m), exact_segment > margin_m)
          << "a " << a.transpose() << " b " << b.transpose() << " margin " << margin_m
          << " exact distance " << exact_segment;
    }
  }
  EXPECT_LT(left_out, 10);
  EXPECT_GT(compared, 1900);
}

}  // namespace
}  // namespace aloft
