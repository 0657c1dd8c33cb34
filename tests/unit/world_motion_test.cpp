#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "aloft/world/motion.hpp"

namespace aloft {
namespace {

Polygon square(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

struct FreeStates {
  std::vector<double> x, y, vx, vy;
  explicit FreeStates(std::size_t n) : x(n), y(n), vx(n), vy(n) {}
  void predict(const FreeMotion& motion, double dt_s, Rng& rng) {
    motion.predict(x, y, vx, vy, dt_s, rng);
  }
};

TEST(FreeMotion, ReflectsOffAWallByMirroring) {
  const FreeMotion motion{10.0, 0.0, Box{{0.0, 0.0}, {100.0, 100.0}}, nullptr};
  FreeStates s(1);
  s.x[0] = 1.0, s.y[0] = 50.0, s.vx[0] = -3.0, s.vy[0] = 1.0;
  Rng rng(1);
  s.predict(motion, 1.0, rng);
  // 1 m to the wall at x = 0, 2 m back out; y moves freely; vx flips.
  EXPECT_NEAR(s.x[0], 2.0, 1e-12);
  EXPECT_NEAR(s.y[0], 51.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.vx[0], 3.0);
  EXPECT_DOUBLE_EQ(s.vy[0], 1.0);
}

TEST(FreeMotion, ReflectsOffAnObstacleEdgeAndOffTwoWallsInACorner) {
  const std::vector<Polygon> no_fly{square(10.0, 10.0, 20.0, 20.0)};
  const FreeMotion motion{20.0, 0.0, Box{{0.0, 0.0}, {100.0, 100.0}}, &no_fly};
  FreeStates s(2);
  s.x[0] = 5.0, s.y[0] = 15.0, s.vx[0] = 10.0, s.vy[0] = 0.0;  // straight at the left edge
  s.x[1] = 98.0, s.y[1] = 99.0, s.vx[1] = 4.0, s.vy[1] = 4.0;  // into the top-right corner
  Rng rng(1);
  s.predict(motion, 1.0, rng);
  EXPECT_NEAR(s.x[0], 5.0, 1e-12);  // 5 m to x = 10, 5 m back
  EXPECT_NEAR(s.y[0], 15.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.vx[0], -10.0);
  EXPECT_NEAR(s.x[1], 98.0, 1e-12);  // x: 2 m in, 2 m out; y: 1 m in, 3 m out
  EXPECT_NEAR(s.y[1], 97.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.vx[1], -4.0);
  EXPECT_DOUBLE_EQ(s.vy[1], -4.0);
}

TEST(FreeMotion, RevertsWithVelocityReversedWhenBouncesRunOut) {
  // A 1 m corridor between two obstacles, crossed at 100 m/s: far more than kMaxBounces walls.
  const std::vector<Polygon> no_fly{square(0.0, 0.0, 10.0, 100.0), square(11.0, 0.0, 20.0, 100.0)};
  const FreeMotion motion{200.0, 0.0, Box{{0.0, 0.0}, {100.0, 100.0}}, &no_fly};
  FreeStates s(1);
  s.x[0] = 10.5, s.y[0] = 50.0, s.vx[0] = 100.0, s.vy[0] = 0.0;
  Rng rng(1);
  s.predict(motion, 1.0, rng);
  EXPECT_DOUBLE_EQ(s.x[0], 10.5);
  EXPECT_DOUBLE_EQ(s.y[0], 50.0);
  EXPECT_DOUBLE_EQ(s.vx[0], -100.0);
}

TEST(FreeMotion, SpeedNeverExceedsTheMaximum) {
  const FreeMotion motion{3.0, 5.0, Box{{0.0, 0.0}, {200.0, 200.0}}, nullptr};
  FreeStates s(1000);
  for (std::size_t i = 0; i < s.x.size(); ++i) s.x[i] = s.y[i] = 100.0;
  Rng rng(7);
  for (int step = 0; step < 300; ++step) {
    s.predict(motion, 0.1, rng);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      ASSERT_LE(std::hypot(s.vx[i], s.vy[i]), 3.0 * (1.0 + 1e-12)) << "step " << step;
    }
  }
}

TEST(FreeMotion, StaysInBoundsAndOutOfNoFlyPolygonsOverLongRuns) {
  // A square, a concave L and a thin sliver, all near one another and the walls, crossed fast.
  const std::vector<Polygon> no_fly{
      square(20.0, 20.0, 40.0, 40.0),
      Polygon({{60, 10}, {90, 10}, {90, 20}, {70, 20}, {70, 50}, {60, 50}}),
      Polygon({{10, 70}, {90, 71}, {10, 72}}), square(0.0, 90.0, 30.0, 100.0)};
  const Box bounds{{0.0, 0.0}, {100.0, 100.0}};
  const FreeMotion motion{15.0, 10.0, bounds, &no_fly};
  FreeStates s(1000);
  Rng rng(11);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    do {
      s.x[i] = rng.uniform(0.0, 100.0);
      s.y[i] = rng.uniform(0.0, 100.0);
    } while (!motion.is_valid_position({s.x[i], s.y[i]}));
  }
  for (int step = 0; step < 600; ++step) {
    s.predict(motion, 0.1, rng);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const Vec2 p(s.x[i], s.y[i]);
      ASSERT_TRUE(bounds.contains(p)) << "state " << i << " step " << step;
      for (const Polygon& polygon : no_fly) {
        ASSERT_FALSE(polygon.contains(p)) << "state " << i << " step " << step;
      }
    }
  }
}

TEST(FreeMotion, VelocityVarianceGrowsAsSigmaSquaredTimesTime) {
  // Far from the clamp and the walls: each velocity component is a sum of independent
  // N(0, σ² dt), so its variance at time t is σ² t (0.25 t here), checked at t = 2, 5 and 10 s.
  const FreeMotion motion{1e9, 0.5, Box{{-1e9, -1e9}, {1e9, 1e9}}, nullptr};
  const std::size_t n = 20000;
  FreeStates s(n);
  Rng rng(3);
  int steps = 0;
  for (const int until : {20, 50, 100}) {
    for (; steps < until; ++steps) s.predict(motion, 0.1, rng);
    double sum_x = 0.0, sum_y = 0.0, sum_sq_x = 0.0, sum_sq_y = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum_x += s.vx[i];
      sum_y += s.vy[i];
      sum_sq_x += s.vx[i] * s.vx[i];
      sum_sq_y += s.vy[i] * s.vy[i];
    }
    const double expected = 0.25 * 0.1 * steps;
    // Sample variance of a normal: sd = σ²t sqrt(2 / n) = 1 % of σ²t; 5 sd.
    const double variance_tolerance = 5 * expected * std::sqrt(2.0 / n);
    EXPECT_NEAR(sum_sq_x / n, expected, variance_tolerance) << "t = " << 0.1 * steps;
    EXPECT_NEAR(sum_sq_y / n, expected, variance_tolerance) << "t = " << 0.1 * steps;
    // Mean: sd sqrt(σ²t / n); 5 sd.
    EXPECT_NEAR(sum_x / n, 0.0, 5 * std::sqrt(expected / n));
    EXPECT_NEAR(sum_y / n, 0.0, 5 * std::sqrt(expected / n));
  }
}

// A (0,0) — B (100,0) — C (200,0), and B — D (100,100): B meets 3 links, A, C, D are dead ends.
RoadNetwork tee_network() {
  return RoadNetwork({"a", "b", "c", "d"}, {{0, 0}, {100, 0}, {200, 0}, {100, 100}},
                     {{0, 1}, {1, 2}, {1, 3}});
}

struct RoadStates {
  std::vector<int> link;
  std::vector<double> distance_m, speed_mps;
  std::vector<std::int8_t> direction;
  explicit RoadStates(std::size_t n) : link(n), distance_m(n), speed_mps(n), direction(n, 1) {}
  void predict(const RoadMotion& motion, double dt_s, Rng& rng) {
    motion.predict(link, distance_m, speed_mps, direction, dt_s, rng);
  }
};

TEST(RoadMotion, StaysOnItsLinksWithSpeedInRange) {
  const RoadNetwork roads = tee_network();
  const RoadMotion motion{25.0, 8.0, &roads};
  RoadStates s(500);
  Rng rng(5);
  for (std::size_t i = 0; i < s.link.size(); ++i) {
    s.link[i] = static_cast<int>(rng.below(3));
    s.distance_m[i] = rng.uniform(0.0, roads.link(s.link[i]).length_m);
  }
  for (int step = 0; step < 1000; ++step) {
    s.predict(motion, 0.5, rng);
    for (std::size_t i = 0; i < s.link.size(); ++i) {
      ASSERT_GE(s.link[i], 0);
      ASSERT_LT(s.link[i], 3);
      ASSERT_GE(s.distance_m[i], 0.0);
      ASSERT_LE(s.distance_m[i], roads.link(s.link[i]).length_m);
      ASSERT_TRUE(s.direction[i] == 1 || s.direction[i] == -1);
      ASSERT_GE(s.speed_mps[i], 0.0);
      ASSERT_LE(s.speed_mps[i], 25.0);
    }
  }
}

TEST(RoadMotion, AtAThreeWayNodeTakesEachOtherLinkWithProbabilityOneHalf) {
  const RoadNetwork roads = tee_network();
  const RoadMotion motion{5.0, 0.0, &roads};  // σ = 0: the speed stays 1 m/s
  const std::size_t n = 10000;
  RoadStates s(n);
  for (std::size_t i = 0; i < n; ++i) {
    s.link[i] = 0;
    s.distance_m[i] = 99.75;  // 0.25 m before B, so 0.75 m onto the next link
    s.speed_mps[i] = 1.0;
  }
  Rng rng(9);
  s.predict(motion, 1.0, rng);
  int to_c = 0, to_d = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_NE(s.link[i], 0) << "never back onto the link it came from";
    EXPECT_EQ(s.direction[i], 1);  // both links start at B
    EXPECT_NEAR(s.distance_m[i], 0.75, 1e-12);
    (s.link[i] == 1 ? to_c : to_d) += 1;
  }
  // Binomial sd sqrt(0.25 / n) = 0.005; 5 sd.
  EXPECT_NEAR(static_cast<double>(to_c) / n, 0.5, 5 * 0.005);
  EXPECT_EQ(to_c + to_d, static_cast<int>(n));
}

TEST(RoadMotion, UTurnsAtADeadEnd) {
  const RoadNetwork roads = tee_network();
  const RoadMotion motion{5.0, 0.0, &roads};
  RoadStates s(1);
  s.link[0] = 0;
  s.distance_m[0] = 0.5;
  s.speed_mps[0] = 2.0;
  s.direction[0] = -1;  // towards A, a dead end
  Rng rng(1);
  s.predict(motion, 1.0, rng);
  EXPECT_EQ(s.link[0], 0);
  EXPECT_EQ(s.direction[0], 1);
  EXPECT_NEAR(s.distance_m[0], 1.5, 1e-12);
}

TEST(RoadMotion, CrossesSeveralNodesInOneStep) {
  // A chain a — b — c of 1 m links: b has one other link, c is a dead end.
  const RoadNetwork roads({"a", "b", "c"}, {{0, 0}, {1, 0}, {2, 0}}, {{0, 1}, {2, 1}});
  const RoadMotion motion{5.0, 0.0, &roads};
  RoadStates s(1);
  s.link[0] = 0;
  s.distance_m[0] = 0.0;
  s.speed_mps[0] = 2.5;
  Rng rng(1);
  s.predict(motion, 1.0, rng);
  // 1 m to b, onto link 1 (from c to b) at its `to` end heading to c, 1 m to c, U-turn, 0.5 m.
  EXPECT_EQ(s.link[0], 1);
  EXPECT_EQ(s.direction[0], 1);
  EXPECT_NEAR(s.distance_m[0], 0.5, 1e-12);
  EXPECT_NEAR((motion.position(s.link[0], s.distance_m[0]) - Vec2(1.5, 0.0)).norm(), 0.0, 1e-12);
}

TEST(RoadMotion, ProjectsAFreeStateOntoTheRoads) {
  const RoadNetwork roads = tee_network();
  const RoadState state = project_onto_roads(roads, {50.0, 3.0}, {-4.0, 0.5}, 3.0);
  EXPECT_EQ(state.link, 0);
  EXPECT_NEAR(state.distance_m, 50.0, 1e-12);
  EXPECT_EQ(state.direction, -1);
  EXPECT_DOUBLE_EQ(state.speed_mps, 3.0);  // |v| = 4.03 clamped to v_max
}

}  // namespace
}  // namespace aloft
