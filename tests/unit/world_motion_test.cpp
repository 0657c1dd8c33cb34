#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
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

// The free motion model as it stood before predict's fast path: every move runs the bounce search
// and the validity guard. FreeMotion::predict must match it bit for bit, draws included.
namespace reference {

struct Hit {
  double t = std::numeric_limits<double>::infinity();
  Vec2 normal{0.0, 0.0};
  int polygon = -2;
  int edge = -1;
};

double cross(const Vec2& p, const Vec2& q) { return p.x() * q.y() - p.y() * q.x(); }

void consider(Hit& best, double t, const Vec2& normal, int polygon, int edge) {
  if (t >= 0.0 && t <= 1.0 && t < best.t) best = {t, normal, polygon, edge};
}

bool is(const Hit& h, int polygon, int edge) { return h.polygon == polygon && h.edge == edge; }

Hit first_hit(const FreeMotion& m, const Vec2& a, const Vec2& b, const Hit& last) {
  Hit best;
  const Vec2 r = b - a;
  const Box& w = m.bounds;
  if (b.x() < w.min.x() && r.x() < 0.0 && !is(last, -1, 0))
    consider(best, (w.min.x() - a.x()) / r.x(), {1.0, 0.0}, -1, 0);
  if (b.x() > w.max.x() && r.x() > 0.0 && !is(last, -1, 1))
    consider(best, (w.max.x() - a.x()) / r.x(), {1.0, 0.0}, -1, 1);
  if (b.y() < w.min.y() && r.y() < 0.0 && !is(last, -1, 2))
    consider(best, (w.min.y() - a.y()) / r.y(), {0.0, 1.0}, -1, 2);
  if (b.y() > w.max.y() && r.y() > 0.0 && !is(last, -1, 3))
    consider(best, (w.max.y() - a.y()) / r.y(), {0.0, 1.0}, -1, 3);
  if (m.no_fly == nullptr) return best;
  for (int k = 0; k < static_cast<int>(m.no_fly->size()); ++k) {
    const Polygon& polygon = (*m.no_fly)[k];
    const Box& box = polygon.bounds();
    if (!(std::max(a.x(), b.x()) >= box.min.x() && std::min(a.x(), b.x()) <= box.max.x() &&
          std::max(a.y(), b.y()) >= box.min.y() && std::min(a.y(), b.y()) <= box.max.y()))
      continue;
    for (int e = 0; e < static_cast<int>(polygon.size()); ++e) {
      const Vec2& c = polygon.vertex(e);
      const Vec2 s = polygon.edge_end(e) - c;
      const double denominator = cross(r, s);
      if (denominator >= 0.0 || is(last, k, e)) continue;
      const Vec2 ca = c - a;
      const double t = cross(ca, s) / denominator;
      const double u = cross(ca, r) / denominator;
      if (u < 0.0 || u > 1.0) continue;
      consider(best, t, Vec2(s.y(), -s.x()) / s.norm(), k, e);
    }
  }
  return best;
}

void predict(const FreeMotion& m, std::span<double> x, std::span<double> y, std::span<double> vx,
             std::span<double> vy, double dt_s, Rng& rng) {
  if (!(dt_s > 0.0)) return;
  const double sigma = m.accel_sigma * std::sqrt(dt_s);
  for (std::size_t i = 0; i < x.size(); ++i) {
    Vec2 v(vx[i] + sigma * rng.normal(), vy[i] + sigma * rng.normal());
    const double speed_sq = v.squaredNorm();
    if (speed_sq > m.max_speed_mps * m.max_speed_mps) v *= m.max_speed_mps / std::sqrt(speed_sq);
    const Vec2 drawn = v;
    const Vec2 start(x[i], y[i]);
    Vec2 from = start, to = start + v * dt_s;
    Hit last;
    bool settled = false;
    for (int bounce = 0; bounce <= FreeMotion::kMaxBounces; ++bounce) {
      const Hit hit = first_hit(m, from, to, last);
      if (hit.polygon == -2) {
        settled = true;
        break;
      }
      if (bounce == FreeMotion::kMaxBounces) break;
      const Vec2 contact = from + hit.t * (to - from);
      to -= 2.0 * (to - contact).dot(hit.normal) * hit.normal;
      v -= 2.0 * v.dot(hit.normal) * hit.normal;
      from = contact;
      last = hit;
    }
    if (!settled || !m.is_valid_position(to)) {
      to = start;
      v = -drawn;
    }
    x[i] = to.x(), y[i] = to.y(), vx[i] = v.x(), vy[i] = v.y();
  }
}

}  // namespace reference

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

// Starting states meant to reach every branch: random valid positions, points on the walls and on
// the obstacles' bounding boxes and vertices, a few invalid ones (inside an obstacle, outside the
// bounds), at speeds from crawling to many metres a step.
// With `cluster_m` > 0, runs of 50 states share a centre and the random ones lie within
// cluster_m of it, like a particle filter's cloud.
FreeStates varied_states(const FreeMotion& motion, std::size_t n, Rng& rng, double cluster_m = 0) {
  FreeStates s(n);
  const Box& b = motion.bounds;
  Vec2 centre(0.0, 0.0);
  const auto draw = [&] {
    if (cluster_m == 0.0) {
      return Vec2(rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y()));
    }
    return b.clamp(centre +
                   Vec2(rng.uniform(-cluster_m, cluster_m), rng.uniform(-cluster_m, cluster_m)));
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 50 == 0) {
      centre = {rng.uniform(b.min.x(), b.max.x()), rng.uniform(b.min.y(), b.max.y())};
    }
    Vec2 p = draw();
    const std::uint64_t kind = rng.below(10);
    if (kind == 0) {  // on a wall
      (rng.bernoulli(0.5) ? p.x() : p.y()) = rng.bernoulli(0.5) ? b.min.x() : b.max.x();
    } else if (kind == 1 && motion.no_fly != nullptr && !motion.no_fly->empty()) {
      const Polygon& polygon = (*motion.no_fly)[rng.below(motion.no_fly->size())];
      if (rng.bernoulli(0.5)) {  // on the box, outside the polygon more often than not
        const Box& box = polygon.bounds();
        p = {rng.bernoulli(0.5) ? box.min.x() : box.max.x(),
             rng.uniform(box.min.y() - 1.0, box.max.y() + 1.0)};
      } else {  // a vertex
        p = polygon.vertex(rng.below(polygon.size()));
      }
    } else if (kind == 2) {  // anywhere, perhaps invalid
      p = {rng.uniform(b.min.x() - 5.0, b.max.x() + 5.0),
           rng.uniform(b.min.y() - 5.0, b.max.y() + 5.0)};
    } else {
      for (int tries = 0; !motion.is_valid_position(p) && tries < 100; ++tries) p = draw();
    }
    const double speed = rng.bernoulli(0.2) ? rng.uniform(0.0, 40.0) : rng.uniform(0.0, 4.0);
    const double heading = rng.uniform(0.0, 6.283185307179586);
    s.x[i] = p.x(), s.y[i] = p.y();
    s.vx[i] = speed * std::cos(heading), s.vy[i] = speed * std::sin(heading);
  }
  return s;
}

// Runs FreeMotion::predict and the reference from the same states and identically seeded engines
// for `steps` steps, asserting every state equal bit for bit after each, and the engines in step.
// Each predict call takes a batch of `batch` states (one particle filter's set, say).
void expect_same_as_reference(const FreeMotion& motion, std::uint64_t seed, int steps,
                              double cluster_m = 0.0, std::size_t batch = 2000) {
  Rng setup(seed);
  FreeStates fast = varied_states(motion, 2000, setup, cluster_m);
  FreeStates slow = fast;
  Rng rng_fast(seed + 1), rng_slow(seed + 1);
  for (int step = 0; step < steps; ++step) {
    if (step % 7 == 3) {  // an odd number of normal() draws between calls: the spare is in use
      ASSERT_EQ(bits(rng_fast.normal()), bits(rng_slow.normal()));
    }
    const double dt_s = step % 5 == 4 ? 0.5 : 0.1;
    for (std::size_t first = 0; first < fast.x.size(); first += batch) {
      const std::size_t count = std::min(batch, fast.x.size() - first);
      const auto part = [&](std::vector<double>& values) {
        return std::span<double>(values).subspan(first, count);
      };
      motion.predict(part(fast.x), part(fast.y), part(fast.vx), part(fast.vy), dt_s, rng_fast);
      reference::predict(motion, part(slow.x), part(slow.y), part(slow.vx), part(slow.vy), dt_s,
                         rng_slow);
    }
    for (std::size_t i = 0; i < fast.x.size(); ++i) {
      ASSERT_EQ(bits(fast.x[i]), bits(slow.x[i])) << "state " << i << " step " << step;
      ASSERT_EQ(bits(fast.y[i]), bits(slow.y[i])) << "state " << i << " step " << step;
      ASSERT_EQ(bits(fast.vx[i]), bits(slow.vx[i])) << "state " << i << " step " << step;
      ASSERT_EQ(bits(fast.vy[i]), bits(slow.vy[i])) << "state " << i << " step " << step;
    }
  }
  EXPECT_EQ(rng_fast(), rng_slow());
  EXPECT_EQ(bits(rng_fast.normal()), bits(rng_slow.normal()));
}

std::vector<Polygon> mixed_obstacles() {
  return {square(20.0, 20.0, 40.0, 40.0),
          Polygon({{60, 10}, {90, 10}, {90, 20}, {70, 20}, {70, 50}, {60, 50}}),
          Polygon({{10, 70}, {90, 71}, {10, 72}}),
          square(0.0, 90.0, 30.0, 100.0),  // against two walls
          square(40.0, 40.0, 45.0, 45.0),  // boxes sharing a corner with the first square's
          Polygon({{80, 80}, {95, 85}, {90, 95}, {82, 92}, {78, 86}})};
}

TEST(FreeMotion, FastPathMatchesTheFullAlgorithmBitForBit) {
  const std::vector<Polygon> no_fly = mixed_obstacles();
  const FreeMotion motion{15.0, 10.0, Box{{0.0, 0.0}, {100.0, 100.0}}, &no_fly};
  expect_same_as_reference(motion, 21, 300);

  // The test reaches both paths: many moves clear of every box, many that are not.
  Rng setup(21);
  const FreeStates s = varied_states(motion, 2000, setup);
  int clear = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const Vec2 a(s.x[i], s.y[i]), b = a + 0.1 * Vec2(s.vx[i], s.vy[i]);
    bool touches = !(b.x() > 0.0 && b.x() < 100.0 && b.y() > 0.0 && b.y() < 100.0);
    for (const Polygon& polygon : no_fly) {
      const Box& box = polygon.bounds();
      touches = touches ||
                (std::max(a.x(), b.x()) >= box.min.x() && std::min(a.x(), b.x()) <= box.max.x() &&
                 std::max(a.y(), b.y()) >= box.min.y() && std::min(a.y(), b.y()) <= box.max.y());
    }
    clear += touches ? 0 : 1;
  }
  EXPECT_GT(clear, 500);
  EXPECT_LT(clear, 1800);
}

TEST(FreeMotion, FastPathMatchesWithoutObstaclesAndWithTooManyForIt) {
  const Box bounds{{0.0, 0.0}, {100.0, 100.0}};
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, nullptr}, 31, 100);
  const std::vector<Polygon> none;
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, &none}, 32, 100);
  // 25 small squares: more than the fast path's local box array holds, so the full algorithm.
  std::vector<Polygon> many;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      many.push_back(square(8.0 + 18.0 * c, 8.0 + 18.0 * r, 14.0 + 18.0 * c, 14.0 + 18.0 * r));
    }
  }
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, &many}, 33, 100);
  many.resize(16);  // exactly as many as it holds
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, &many}, 34, 100);
}

TEST(FreeMotion, FastPathMatchesOnClusteredBatchesThatSeeOnlySomeObstacles) {
  // Clouds of 50 states a few metres across, each predicted on its own, as the particle filters
  // do: the fast path then keeps only the obstacles near each cloud.
  const std::vector<Polygon> no_fly = mixed_obstacles();
  const Box bounds{{0.0, 0.0}, {100.0, 100.0}};
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, &no_fly}, 41, 200, 4.0, 50);
  expect_same_as_reference(FreeMotion{3.0, 0.5, bounds, &no_fly}, 42, 200, 2.0, 50);
  // Batches that do not line up with the clouds, and slow agents in a field of 25 obstacles.
  expect_same_as_reference(FreeMotion{15.0, 10.0, bounds, &no_fly}, 43, 100, 4.0, 37);
  std::vector<Polygon> many;
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 5; ++c) {
      many.push_back(square(8.0 + 18.0 * c, 8.0 + 18.0 * r, 14.0 + 18.0 * c, 14.0 + 18.0 * r));
    }
  }
  expect_same_as_reference(FreeMotion{3.0, 1.0, bounds, &many}, 44, 200, 3.0, 50);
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

// A prior σ of 1e155 once drew such a position: every offset overflowed, no link was chosen, and
// project_onto_roads read links_[-1].
TEST(RoadMotion, AnAbsurdlyFarOrNonFinitePositionStillProjectsOntoALink) {
  const RoadNetwork roads = tee_network();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const Vec2& p : {Vec2(1e155, 1e155), Vec2(-1e300, 5.0), Vec2(nan, 0.0)}) {
    const RoadState state = project_onto_roads(roads, p, {0.0, 0.0}, 3.0);
    ASSERT_GE(state.link, 0);
    ASSERT_LT(state.link, 3);
    EXPECT_GE(state.distance_m, 0.0);
    EXPECT_LE(state.distance_m, roads.link(state.link).length_m);
  }
}

}  // namespace
}  // namespace aloft
