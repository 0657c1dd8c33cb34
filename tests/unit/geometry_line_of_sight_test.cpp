// SightBlockers: the blocking rule on the degenerate cases (grazing, running along edges, ending
// on the boundary, zero length), and the fast path against a dense-sampling reference.
#include "aloft/geometry/line_of_sight.hpp"

#include "aloft/core/random.hpp"
#include "aloft/geometry/segment.hpp"

#include "support/random_polygons.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aloft {
namespace {

const Polygon kSquare({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
const Polygon kL({{0, 0}, {20, 0}, {20, 10}, {10, 10}, {10, 20}, {0, 20}});
// Notch 10..20 x 10..30, open at the top.
const Polygon kU({{0, 0}, {30, 0}, {30, 30}, {20, 30}, {20, 10}, {10, 10}, {10, 30}, {0, 30}});

bool clear_in(const Polygon& polygon, const Vec2& a, const Vec2& b) {
  return SightBlockers({polygon}).clear(a, b);
}

TEST(LineOfSight, EmptyWorldIsClear) {
  EXPECT_TRUE(SightBlockers().clear({0, 0}, {100, 100}));
  EXPECT_TRUE(SightBlockers(std::vector<Polygon>{}).clear({0, 0}, {0, 0}));
}

TEST(LineOfSight, SquareCrossingAndMissing) {
  EXPECT_FALSE(clear_in(kSquare, {-5, 5}, {15, 5}));
  EXPECT_FALSE(clear_in(kSquare, {-5, 3}, {15, 7}));
  EXPECT_TRUE(clear_in(kSquare, {-5, 11}, {15, 11}));
  EXPECT_TRUE(clear_in(kSquare, {-5, -5}, {-5, 20}));
  // Bounding boxes overlap, segment misses the corner.
  EXPECT_TRUE(clear_in(kSquare, {9, 12}, {12, 9}));
}

TEST(LineOfSight, GrazingAVertexDoesNotBlock) {
  EXPECT_TRUE(clear_in(kSquare, {5, 15}, {15, 5}));  // touches only (10, 10)
  EXPECT_TRUE(clear_in(kSquare, {-5, 5}, {5, -5}));  // touches only (0, 0)
  // The L's two outer notch corners (10, 20) and (20, 10) lie on one line over the notch.
  EXPECT_TRUE(clear_in(kL, {5, 25}, {25, 5}));
  EXPECT_TRUE(clear_in(kL, {10, 10}, {25, 25}));  // from the reflex vertex out of the notch
  EXPECT_FALSE(clear_in(kL, {10, 10}, {0, 0}));   // from the reflex vertex into the L
}

TEST(LineOfSight, RunningAlongAnEdgeDoesNotBlock) {
  EXPECT_TRUE(clear_in(kSquare, {-5, 0}, {15, 0}));  // along the whole bottom edge and beyond
  EXPECT_TRUE(clear_in(kSquare, {2, 0}, {8, 0}));    // wholly on the edge
  EXPECT_TRUE(clear_in(kSquare, {0, 0}, {10, 0}));   // exactly the edge
  EXPECT_TRUE(clear_in(kSquare, {10, -5}, {10, 15}));
  // Over the U's top: along the left arm's top, over the notch, along the right arm's top.
  EXPECT_TRUE(clear_in(kU, {-5, 30}, {35, 30}));
  EXPECT_TRUE(clear_in(kU, {10, 10}, {20, 10}));  // along the notch floor
  EXPECT_FALSE(clear_in(kU, {5, 10}, {25, 10}));  // ... but beyond it runs inside the arms
}

TEST(LineOfSight, DiagonalThroughTwoVerticesCrossesTheInterior) {
  EXPECT_FALSE(clear_in(kSquare, {0, 0}, {10, 10}));
  EXPECT_FALSE(clear_in(kSquare, {-5, -5}, {15, 15}));
  EXPECT_FALSE(clear_in(kSquare, {10, 0}, {0, 10}));
}

TEST(LineOfSight, ThroughTheUNotch) {
  EXPECT_TRUE(clear_in(kU, {15, 40}, {15, 12}));
  EXPECT_TRUE(clear_in(kU, {15, 40}, {15, 10}));  // ends on the floor
  EXPECT_FALSE(clear_in(kU, {15, 40}, {15, 9}));
  EXPECT_TRUE(clear_in(kU, {10, 30}, {20, 10}));  // notch diagonal, corner to corner
  EXPECT_TRUE(clear_in(kU, {12, 20}, {18, 20}));
  EXPECT_FALSE(clear_in(kU, {15, 20}, {25, 20}));  // into the right arm
  EXPECT_FALSE(clear_in(kU, {0, 30}, {30, 0}));
  EXPECT_TRUE(clear_in(kU, {5, 35}, {25, 35}));  // above everything
}

TEST(LineOfSight, EndpointsOnTheBoundaryOrInside) {
  EXPECT_TRUE(clear_in(kSquare, {-5, 5}, {0, 5}));   // ends on an edge
  EXPECT_TRUE(clear_in(kSquare, {-5, -5}, {0, 0}));  // ends on a vertex
  EXPECT_TRUE(clear_in(kSquare, {0, 5}, {-5, 5}));   // starts on an edge, leaves
  EXPECT_FALSE(clear_in(kSquare, {0, 5}, {5, 5}));   // starts on an edge, goes in
  EXPECT_FALSE(clear_in(kSquare, {0, 0}, {5, 1}));   // starts on a vertex, goes in
  EXPECT_FALSE(clear_in(kSquare, {5, 5}, {20, 5}));  // starts inside
  EXPECT_FALSE(clear_in(kSquare, {20, 5}, {5, 5}));  // ends inside
  EXPECT_FALSE(clear_in(kSquare, {2, 2}, {8, 3}));   // wholly inside
  EXPECT_TRUE(clear_in(kSquare, {0, 3}, {0, 7}));    // both ends on one edge
  EXPECT_FALSE(clear_in(kSquare, {0, 3}, {10, 7}));  // ends on opposite edges
}

TEST(LineOfSight, ZeroLengthSegmentIsAPoint) {
  EXPECT_FALSE(clear_in(kSquare, {5, 5}, {5, 5}));
  EXPECT_TRUE(clear_in(kSquare, {10, 5}, {10, 5}));
  EXPECT_TRUE(clear_in(kSquare, {10, 10}, {10, 10}));
  EXPECT_TRUE(clear_in(kSquare, {15, 5}, {15, 5}));
}

TEST(LineOfSight, CollinearVertexOnAnEdge) {
  const Polygon square({{0, 0}, {5, 0}, {10, 0}, {10, 10}, {0, 10}});
  EXPECT_TRUE(clear_in(square, {5, -5}, {5, 0}));  // ends on the straight-angle vertex
  EXPECT_FALSE(clear_in(square, {5, -5}, {5, 1}));
  EXPECT_TRUE(clear_in(square, {-5, 0}, {15, 0}));
}

TEST(LineOfSight, StarTips) {
  std::vector<Vec2> star;
  for (int i = 0; i < 10; ++i) {
    const double angle = std::numbers::pi * i / 5;
    const double radius = i % 2 == 0 ? 10.0 : 4.0;
    star.emplace_back(radius * std::cos(angle), radius * std::sin(angle));
  }
  const Polygon polygon(star);
  // The highest tip, at 72 degrees, reaches y = 10 sin 72 = 9.51.
  EXPECT_TRUE(clear_in(polygon, {-20, 9.6}, {20, 9.6}));
  EXPECT_FALSE(clear_in(polygon, {-20, 9.4}, {20, 9.4}));
  EXPECT_FALSE(clear_in(polygon, {-20, 0}, {20, 0}));  // through the centre
  EXPECT_FALSE(clear_in(polygon, {9, -5}, {9, 5}));    // through the +x tip only
  EXPECT_TRUE(clear_in(polygon, {10, -5}, {10, 5}));   // grazes the +x tip (10, 0)
}

TEST(LineOfSight, SeveralPolygonsAndFastPathInterior) {
  // Offsets that make no orientation exactly zero, so the branch-free path decides.
  const double s = std::numbers::sqrt2;
  const SightBlockers blockers({Polygon({{s, s}, {10 + s, s}, {10 + s, 10 + s}, {s, 10 + s}}),
                                Polygon({{50 + s, s}, {60 + s, s}, {55 + s, 10 + s}})});
  EXPECT_FALSE(blockers.clear({3.3, 4.1}, {7.7, 8.9}));    // wholly inside the first
  EXPECT_FALSE(blockers.clear({53.3, 3.1}, {56.7, 5.9}));  // wholly inside the second
  EXPECT_TRUE(blockers.clear({20.3, 3.1}, {40.7, 8.9}));   // between them
  EXPECT_FALSE(blockers.clear({20.3, 3.1}, {70.7, 4.9}));  // through the second
  EXPECT_TRUE(blockers.clear({3.3, 12.1}, {57.7, 12.9}));  // over both
}

Polygon random_star(Rng& rng, const Vec2& center, double max_radius_m) {
  return test_support::random_star(rng, center, max_radius_m, 10);
}

// Checks: the fast line of sight equals "some sample along ab is strictly inside a polygon" on
// random star worlds. A sample strictly inside proves a blockage. Conversely, if ab meets an
// interior at q but no sample is inside, the stretch between q and its nearest sample holds a
// boundary point, so ab touches a boundary: exactly those queries (no sample inside, ab touching
// some edge, tested exactly) are left out; they are chords shorter than the sample spacing.
TEST(LineOfSight, AgreesWithDenseSamplingInRandomWorlds) {
  Rng rng(777);
  constexpr double kSpacing_m = 0.25;
  int compared = 0, blocked = 0, left_out = 0;
  for (int world_index = 0; world_index < 20; ++world_index) {
    std::vector<Polygon> polygons;
    const int count = 4 + static_cast<int>(rng.below(5));
    while (static_cast<int>(polygons.size()) < count) {
      Polygon star = random_star(rng, {rng.uniform(20, 180), rng.uniform(20, 180)}, 20.0);
      if (!Polygon::validate(star.vertices())) polygons.push_back(std::move(star));
    }
    const SightBlockers blockers(polygons);
    for (int query = 0; query < 150; ++query) {
      const Vec2 a(rng.uniform(0, 200), rng.uniform(0, 200));
      const Vec2 b(rng.uniform(0, 200), rng.uniform(0, 200));
      const int samples = 1 + static_cast<int>(std::ceil((b - a).norm() / kSpacing_m));
      bool sample_inside = false;
      for (int j = 0; j <= samples && !sample_inside; ++j) {
        const Vec2 p = a + (static_cast<double>(j) / samples) * (b - a);
        for (const Polygon& polygon : polygons) sample_inside |= polygon.contains_strictly(p);
      }
      bool touches = false;
      for (const Polygon& polygon : polygons) {
        for (std::size_t i = 0; i < polygon.size(); ++i)
          touches |= segments_touch(a, b, polygon.vertex(i), polygon.edge_end(i));
      }
      if (!sample_inside && touches) {
        ++left_out;
        continue;
      }
      ++compared;
      blocked += sample_inside;
      ASSERT_EQ(blockers.clear(a, b), !sample_inside)
          << "world " << world_index << " a " << a.transpose() << " b " << b.transpose();
    }
  }
  // Few chords are shorter than 0.25 m, and both answers must be well represented.
  EXPECT_LT(left_out, 60);
  EXPECT_GT(blocked, compared / 5);
  EXPECT_LT(blocked, compared * 4 / 5);
}

}  // namespace
}  // namespace aloft
