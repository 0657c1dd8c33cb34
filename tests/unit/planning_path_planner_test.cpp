// PathPlanner: shortest collision-free paths with a safety margin. Lengths are checked against
// the analytic optimum in hand-made worlds and against an exact reference (below) in the random
// worlds of the paper's family; every returned segment is re-checked with FCL and with exact 2D
// distances, independently of the planner's own checks.
#include "aloft/planning/path_planner.hpp"

#include "aloft/core/random.hpp"
#include "aloft/geometry/collision_world.hpp"
#include "aloft/geometry/segment.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <string>

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kMargin_m = 2.0;
// The planner's nodes sit at r' = margin·(1 + 1e-3) + 1e-4 m (path_planner.hpp).
constexpr double kNodeRadius_m = kMargin_m * (1.0 + 1e-3) + 1e-4;

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

Mission mission_with(std::vector<Polygon> polygons, Box bounds = {{-100, -100}, {100, 100}}) {
  Mission mission;
  mission.bounds = bounds;
  for (Polygon& polygon : polygons) mission.obstacles.push_back({std::move(polygon), true, true});
  return mission;
}

std::vector<Polygon> no_fly_of(const Mission& mission) {
  std::vector<Polygon> polygons;
  for (const Obstacle& obstacle : mission.obstacles)
    if (obstacle.no_fly) polygons.push_back(obstacle.polygon);
  return polygons;
}

double exact_distance(const Polygon& polygon, const Vec2& a, const Vec2& b) {
  if (polygon.contains(a) || polygon.contains(b)) return 0.0;
  double best = kInfinity;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    best =
        std::min(best, distance_segment_to_segment(a, b, polygon.vertex(i), polygon.edge_end(i)));
  return best;
}

double exact_distance(const std::vector<Polygon>& polygons, const Vec2& a, const Vec2& b) {
  double best = kInfinity;
  for (const Polygon& polygon : polygons) best = std::min(best, exact_distance(polygon, a, b));
  return best;
}

double polyline_length(const std::vector<Vec2>& points) {
  double length_m = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length_m += (points[i] - points[i - 1]).norm();
  return length_m;
}

// Every segment at least the margin from every no_fly polygon, by FCL (with 1e-5 m of slack for
// its ≈ 1e-6 m solver tolerance) and by exact distances (1e-9 m of rounding), inside the bounds,
// from a to b, and the length the path reports.
void expect_valid(const Mission& mission, const CollisionWorld& collision, const Path& path,
                  const Vec2& a, const Vec2& b) {
  ASSERT_GE(path.waypoints.size(), 2u);
  EXPECT_EQ(path.waypoints.front(), a);
  EXPECT_EQ(path.waypoints.back(), b);
  EXPECT_NEAR(path.length_m, polyline_length(path.waypoints), 1e-9 * (1.0 + path.length_m));
  for (const Vec2& p : path.waypoints) EXPECT_TRUE(mission.bounds.contains(p)) << p.transpose();
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const Vec2& p = path.waypoints[i - 1];
    const Vec2& q = path.waypoints[i];
    EXPECT_TRUE(collision.is_segment_free(p, q, kMargin_m - 1e-5))
        << "segment " << i << ": " << p.transpose() << " -> " << q.transpose();
    EXPECT_GE(exact_distance(collision.polygons(), p, q), kMargin_m - 1e-9)
        << "segment " << i << ": " << p.transpose() << " -> " << q.transpose();
  }
}

// The exact shortest path among the obstacles inflated by the margin (rounded corners), inside
// the bounds. A shortest path is made of straight pieces tangent to the circles of radius margin
// round the convex vertices, and arcs of those circles; this graph holds every such piece: all
// bitangents between circles, tangents from a and b, and the arcs between consecutive tangent
// points of a circle. Pieces are accepted with 1e-9 relative slack and arcs are checked at 0.5°
// samples; both only relax the problem, so the result is a lower bound on the true optimum.
class ExactReference {
 public:
  ExactReference(const Mission& mission, double margin_m)
      : polygons_(no_fly_of(mission)), bounds_(mission.bounds), radius_m_(margin_m) {
    for (const Polygon& polygon : polygons_) {
      const std::size_t n = polygon.size();
      for (std::size_t i = 0; i < n; ++i) {
        const Vec2& v = polygon.vertex(i);
        if (orientation(polygon.vertex((i + n - 1) % n), v, polygon.edge_end(i)) > 0.0)
          circles_.push_back({v, {}});
      }
    }
    for (std::size_t i = 0; i < circles_.size(); ++i)
      for (std::size_t j = i + 1; j < circles_.size(); ++j) add_bitangents(i, j);
    for (std::size_t c = 0; c < circles_.size(); ++c) {
      std::sort(circles_[c].points.begin(), circles_[c].points.end());
      link_arcs(c);
    }
  }

  // The shortest length from a to b, +infinity when there is none; a and b must be free.
  double shortest(const Vec2& a, const Vec2& b) {
    if (segment_ok(a, b)) return (b - a).norm();
    const std::size_t base_nodes = positions_.size();
    std::vector<std::size_t> base_degree(base_nodes);
    for (std::size_t i = 0; i < base_nodes; ++i) base_degree[i] = edges_[i].size();
    const int start = add_node(a, -1, 0.0);
    const int goal = add_node(b, -1, 0.0);
    std::vector<std::pair<std::size_t, std::pair<double, int>>> added;
    for (const int end : {start, goal}) {
      for (std::size_t c = 0; c < circles_.size(); ++c) add_point_tangents(end, c, added);
    }
    std::sort(added.begin(), added.end());
    for (std::size_t k = 0; k < added.size();) {
      std::vector<std::pair<double, int>> on_circle;
      const std::size_t c = added[k].first;
      for (; k < added.size() && added[k].first == c; ++k) on_circle.push_back(added[k].second);
      link_query_arcs(c, on_circle, start);
    }
    const double result = dijkstra(start, goal);
    // Back to the world's graph for the next query.
    positions_.resize(base_nodes);
    edges_.resize(base_nodes);
    for (std::size_t i = 0; i < base_nodes; ++i) edges_[i].resize(base_degree[i]);
    return result;
  }

 private:
  struct Circle {
    Vec2 center;
    std::vector<std::pair<double, int>> points;  // (angle in [0, 2π), node), sorted by angle
  };

  // Polygons whose bounding box, grown by the radius, meets the box of p and q (the others are
  // farther than the radius from the segment pq).
  bool may_reach(const Polygon& polygon, const Vec2& p, const Vec2& q) const {
    const Box& box = polygon.bounds();
    return std::min(p.x(), q.x()) <= box.max.x() + radius_m_ &&
           std::max(p.x(), q.x()) >= box.min.x() - radius_m_ &&
           std::min(p.y(), q.y()) <= box.max.y() + radius_m_ &&
           std::max(p.y(), q.y()) >= box.min.y() - radius_m_;
  }
  bool point_ok(const Vec2& p) const {
    if (!bounds_.contains(p)) return false;
    for (const Polygon& polygon : polygons_) {
      if (!may_reach(polygon, p, p)) continue;
      if (polygon.contains(p) || polygon.distance_to_boundary(p) < radius_m_ * (1.0 - 1e-9))
        return false;
    }
    return true;
  }
  bool segment_ok(const Vec2& p, const Vec2& q) const {
    if (!point_ok(p) || !point_ok(q)) return false;
    for (const Polygon& polygon : polygons_) {
      if (may_reach(polygon, p, q) && exact_distance(polygon, p, q) < radius_m_ * (1.0 - 1e-9))
        return false;
    }
    return true;
  }

  int add_node(const Vec2& p, int circle, double angle_rad) {
    positions_.push_back(p);
    edges_.emplace_back();
    const int node = static_cast<int>(positions_.size()) - 1;
    if (circle >= 0) circles_[circle].points.emplace_back(angle_rad, node);
    return node;
  }
  void add_edge(int i, int j, double length_m) {
    edges_[i].emplace_back(j, length_m);
    edges_[j].emplace_back(i, length_m);
  }
  static double wrap(double angle_rad) {
    const double wrapped = std::fmod(angle_rad, 2.0 * kPi);
    return wrapped < 0.0 ? wrapped + 2.0 * kPi : wrapped;
  }
  Vec2 on_circle(std::size_t c, double angle_rad) const {
    return circles_[c].center + radius_m_ * Vec2(std::cos(angle_rad), std::sin(angle_rad));
  }

  // A straight piece from circle i at angle α to circle j at angle β, when it is free.
  void add_piece(std::size_t i, double alpha_rad, std::size_t j, double beta_rad) {
    const Vec2 p = on_circle(i, alpha_rad);
    const Vec2 q = on_circle(j, beta_rad);
    if (!segment_ok(p, q)) return;
    const int u = add_node(p, static_cast<int>(i), wrap(alpha_rad));
    const int v = add_node(q, static_cast<int>(j), wrap(beta_rad));
    add_edge(u, v, (q - p).norm());
  }

  // Equal radii: two outer tangents (normal ±w) and, when the circles are apart, two inner ones.
  void add_bitangents(std::size_t i, std::size_t j) {
    const Vec2 delta = circles_[j].center - circles_[i].center;
    const double distance_m = delta.norm();
    const double axis_rad = std::atan2(delta.y(), delta.x());
    for (const double side : {1.0, -1.0})
      add_piece(i, axis_rad + side * kPi / 2, j, axis_rad + side * kPi / 2);
    if (distance_m <= 2.0 * radius_m_) return;
    const double beta_rad = std::acos(2.0 * radius_m_ / distance_m);
    for (const double side : {1.0, -1.0})
      add_piece(i, axis_rad + side * beta_rad, j, axis_rad + side * beta_rad + kPi);
  }

  // The two tangents from a free point (node `end`) to circle c; their points are recorded in
  // `added` (circle, angle, node) for linking by arcs.
  void add_point_tangents(int end, std::size_t c,
                          std::vector<std::pair<std::size_t, std::pair<double, int>>>& added) {
    const Vec2 p = positions_[end];
    const Vec2 delta = p - circles_[c].center;
    const double distance_m = delta.norm();
    if (distance_m <= radius_m_) return;
    const double toward_rad = std::atan2(delta.y(), delta.x());
    const double spread_rad = std::acos(radius_m_ / distance_m);
    for (const double side : {1.0, -1.0}) {
      const double angle_rad = wrap(toward_rad + side * spread_rad);
      const Vec2 q = on_circle(c, angle_rad);
      if (!segment_ok(p, q)) continue;
      const int node = static_cast<int>(positions_.size());
      positions_.push_back(q);
      edges_.emplace_back();
      add_edge(end, node, (q - p).norm());
      added.push_back({c, {angle_rad, node}});
    }
  }

  // Arcs between consecutive points of circle c, among the world's points and the query's, that
  // involve at least one of the query's (the world's own arcs are already there).
  void link_query_arcs(std::size_t c, const std::vector<std::pair<double, int>>& query_points,
                       int first_query_node) {
    std::vector<std::pair<double, int>> points = circles_[c].points;
    points.insert(points.end(), query_points.begin(), query_points.end());
    std::sort(points.begin(), points.end());
    for (std::size_t k = 0; k < points.size() && points.size() > 1; ++k) {
      const auto& from = points[k];
      const auto& to = points[(k + 1) % points.size()];
      if (from.second >= first_query_node || to.second >= first_query_node)
        link_arc(c, from.first, from.second, to.first, to.second);
    }
  }

  // The arc counter-clockwise from angle α (node u) to β (node v), when every sample is free.
  void link_arc(std::size_t c, double alpha_rad, int u, double beta_rad, int v) {
    const double sweep_rad = wrap(beta_rad - alpha_rad);
    const int samples = static_cast<int>(std::ceil(sweep_rad / (0.5 * kPi / 180.0)));
    for (int s = 1; s < samples; ++s) {
      if (!point_ok(on_circle(c, alpha_rad + sweep_rad * s / samples))) return;
    }
    add_edge(u, v, radius_m_ * sweep_rad);
  }
  void link_arcs(std::size_t c) {
    const auto& points = circles_[c].points;
    for (std::size_t k = 0; k < points.size() && points.size() > 1; ++k) {
      const auto& from = points[k];
      const auto& to = points[(k + 1) % points.size()];
      link_arc(c, from.first, from.second, to.first, to.second);
    }
  }

  double dijkstra(int start, int goal) const {
    std::vector<double> distance(positions_.size(), kInfinity);
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    distance[start] = 0.0;
    open.emplace(0.0, start);
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (u == goal) return d;
      if (d > distance[u]) continue;
      for (const auto& [v, length_m] : edges_[u]) {
        if (d + length_m < distance[v]) {
          distance[v] = d + length_m;
          open.emplace(distance[v], v);
        }
      }
    }
    return kInfinity;
  }

  std::vector<Polygon> polygons_;
  Box bounds_;
  double radius_m_;
  std::vector<Circle> circles_;
  std::vector<Vec2> positions_;
  std::vector<std::vector<std::pair<int, double>>> edges_;
};

// The arc-and-tangent length from p round the circle (centre c, radius r) to the tangent point at
// `arrive_rad`, going clockwise from p's upper tangent point; used for the analytic square case.
double tangent_and_arc_m(const Vec2& p, const Vec2& c, double r, double arrive_rad) {
  const Vec2 delta = p - c;
  const double d = delta.norm();
  const double tangent_rad = std::atan2(delta.y(), delta.x()) - std::acos(r / d);
  double arc_rad = std::remainder(tangent_rad - arrive_rad, 2.0 * kPi);
  return std::sqrt(d * d - r * r) + r * std::abs(arc_rad);
}

// The most a circumscribed chain of k pieces over a corner of exterior angle θ adds to a path
// wrapping it, against the arc of radius `margin`: r'(2k·tan(θ/2k) − θ) for the chain itself plus
// (r' − margin)·θ for its larger radius.
double corner_excess_m(double turn_rad, double step_rad) {
  const int pieces = std::max(1, static_cast<int>(std::ceil(turn_rad / step_rad)));
  return kNodeRadius_m * (2.0 * pieces * std::tan(turn_rad / (2.0 * pieces)) - turn_rad) +
         (kNodeRadius_m - kMargin_m) * turn_rad;
}

TEST(PathPlanner, StraightWhenNothingIsInTheWay) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const PathPlanner planner(mission, kMargin_m);
  const auto path = planner.plan({-50, 50}, {50, 50});
  ASSERT_TRUE(path);
  EXPECT_EQ(path->waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(path->length_m, 100.0);
}

TEST(PathPlanner, RoundsOneSquareWithinTheDerivedCornerError) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const CollisionWorld collision(no_fly_of(mission));
  const Vec2 a{-30, 0}, b{30, 0};
  // Optimum: tangent from a to the circle round (−10, 10), its arc up to the top (π/2), the
  // offset edge y = 12 over 20 m, and the mirror image down to b.
  const double optimum_m = 2.0 * tangent_and_arc_m(a, {-10, 10}, kMargin_m, kPi / 2) + 20.0;
  for (const double step_rad : {kPi / 8, kPi / 2}) {
    SCOPED_TRACE("step " + std::to_string(step_rad));
    const PathPlanner planner(mission, kMargin_m, {step_rad});
    const auto path = planner.plan(a, b);
    ASSERT_TRUE(path);
    expect_valid(mission, collision, *path, a, b);
    // The path wraps two 90° corners (each at most fully).
    const double tolerance_m = 2.0 * corner_excess_m(kPi / 2, step_rad);
    EXPECT_GE(path->length_m, optimum_m - 1e-9);
    EXPECT_LE(path->length_m, optimum_m + tolerance_m);
  }
  // The exact reference agrees with the analytic optimum (it is the test's yardstick below).
  ExactReference reference(mission, kMargin_m);
  EXPECT_NEAR(reference.shortest(a, b), optimum_m, 1e-9);
}

TEST(PathPlanner, LeavesAUShapedBuildingByItsOpening) {
  // Outer 0..30 x 0..30, cup 10..30 x 10..20 open to +x.
  const Polygon u({{0, 0}, {30, 0}, {30, 10}, {10, 10}, {10, 20}, {30, 20}, {30, 30}, {0, 30}});
  const Mission mission = mission_with({u});
  const CollisionWorld collision(no_fly_of(mission));
  const PathPlanner planner(mission, kMargin_m);
  const Vec2 a{20, 15}, b{-10, 15};
  const auto path = planner.plan(a, b);
  ASSERT_TRUE(path);
  expect_valid(mission, collision, *path, a, b);
  double max_x = -kInfinity;
  for (const Vec2& p : path->waypoints) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 30.0);  // out through the opening, not through the base
  // Lower bound: via the bare corners (30, 20), (30, 30), (0, 30), ignoring the margin.
  const double via_corners_m = (Vec2(30, 20) - a).norm() + 10.0 + 30.0 + (b - Vec2(0, 30)).norm();
  EXPECT_GT(path->length_m, via_corners_m);
  ExactReference reference(mission, kMargin_m);
  EXPECT_LE(path->length_m, 1.02 * reference.shortest(a, b));
}

TEST(PathPlanner, NoPathThroughAGapNarrowerThanTwiceTheMargin) {
  const Box bounds{{0, 0}, {100, 100}};
  // A wall across the whole world at x = 49..51 with a gap at y = 48.5..51.5 (3 m < 2 · 2 m).
  const Mission narrow =
      mission_with({rectangle(49, 0, 51, 48.5), rectangle(49, 51.5, 51, 100)}, bounds);
  const PathPlanner planner(narrow, kMargin_m);
  EXPECT_TRUE(planner.is_free({20, 50}));
  EXPECT_FALSE(planner.plan({20, 50}, {80, 50}));
  EXPECT_FALSE(planner.plan({80, 90}, {20, 10}));
  // A 5 m gap (> 4 m) lets the straight line through.
  const Mission wide =
      mission_with({rectangle(49, 0, 51, 47.5), rectangle(49, 52.5, 51, 100)}, bounds);
  const auto path = PathPlanner(wide, kMargin_m).plan({20, 50}, {80, 50});
  ASSERT_TRUE(path);
  EXPECT_DOUBLE_EQ(path->length_m, 60.0);
}

TEST(PathPlanner, SqueezesBetweenAnObstacleAndTheEdgeOfTheWorld) {
  // A wall from the top down to y = 2.05: only a 2.05 m strip along the bottom edge is open, wider
  // than the margin but narrower than where the corner's chain nodes sit (2.04 m along the
  // bisector from (49, 2.05) is outside the bounds).
  const Box bounds{{0, 0}, {100, 100}};
  const Mission mission = mission_with({rectangle(49, 2.05, 51, 100)}, bounds);
  const CollisionWorld collision(no_fly_of(mission));
  const PathPlanner planner(mission, kMargin_m);
  const Vec2 a{20, 50}, b{80, 50};
  const auto path = planner.plan(a, b);
  ASSERT_TRUE(path);
  expect_valid(mission, collision, *path, a, b);
  ExactReference reference(mission, kMargin_m);
  const double optimum_m = reference.shortest(a, b);
  EXPECT_GE(path->length_m, optimum_m - 1e-9);
  EXPECT_LE(path->length_m, 1.02 * optimum_m);
}

TEST(PathPlanner, NoPathOutOfAnEnclosure) {
  // A closed ring of four walls round 30..70 x 30..70.
  const Mission mission = mission_with({rectangle(28, 28, 72, 30), rectangle(70, 30, 72, 72),
                                        rectangle(28, 70, 70, 72), rectangle(28, 30, 30, 70)});
  const PathPlanner planner(mission, kMargin_m);
  EXPECT_FALSE(planner.plan({50, 50}, {-50, -50}));
  EXPECT_FALSE(planner.plan({-50, -50}, {50, 50}));
  const auto inside = planner.plan({40, 40}, {60, 60});
  ASSERT_TRUE(inside);
  EXPECT_NEAR(inside->length_m, std::sqrt(800.0), 1e-9);
}

TEST(PathPlanner, NothingWhenAnEndIsNotFree) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const PathPlanner planner(mission, kMargin_m);
  const Vec2 free{-50, 0};
  for (const Vec2& bad : {Vec2(0, 0), Vec2(10, 0), Vec2(11.5, 0), Vec2(101, 0),
                          Vec2(std::nan(""), 0), Vec2(kInfinity, 0)}) {
    EXPECT_FALSE(planner.is_free(bad)) << bad.transpose();
    EXPECT_FALSE(planner.plan(free, bad)) << bad.transpose();
  }
  // As a start, only a point inside the margin (11.5, 0) has a way out (tested below); inside or
  // on the obstacle, outside the bounds or not finite: nothing.
  for (const Vec2& bad : {Vec2(0, 0), Vec2(10, 0), Vec2(10, 10), Vec2(-3, 10), Vec2(101, 0),
                          Vec2(101, 101), Vec2(std::nan(""), 0), Vec2(kInfinity, 0)})
    EXPECT_FALSE(planner.plan(bad, free)) << bad.transpose();
  EXPECT_TRUE(planner.is_free({12.0, 0}));   // exactly the margin away counts as free
  EXPECT_TRUE(planner.is_free({100, 100}));  // the bounds are closed
}

TEST(PathPlanner, AFreeStartGetsTheSamePathAsBefore) {
  // Recorded from the planner before starts inside the margin were planned (the free case must
  // not change): round the square from west to east over its south side.
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const PathPlanner planner(mission, kMargin_m);
  const std::vector<Vec2> expected{{-30, 0},
                                   {-11.134098549145479, -11.697298424081694},
                                   {-10.398242450730812, -12.0021},
                                   {10.398242450730814, -12.0021},
                                   {11.134098549145479, -11.697298424081694},
                                   {30, 0}};
  const auto path = planner.plan({-30, 0}, {30, 0});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->waypoints.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_DOUBLE_EQ(path->waypoints[i].x(), expected[i].x()) << i;
    EXPECT_DOUBLE_EQ(path->waypoints[i].y(), expected[i].y()) << i;
  }
  EXPECT_DOUBLE_EQ(path->length_m, 66.785356676318230);
}

// A path from a start inside the margin: its first segment goes from a to a free exit and comes
// no nearer to any obstacle than a is (so touches none); the rest is a valid path from the exit.
void expect_leaves_the_margin(const Mission& mission, const CollisionWorld& collision,
                              const PathPlanner& planner, const Path& path, const Vec2& a,
                              const Vec2& b) {
  ASSERT_FALSE(planner.is_free(a));
  ASSERT_GE(path.waypoints.size(), 3u);
  EXPECT_EQ(path.waypoints.front(), a);
  const Vec2 exit = path.waypoints[1];
  EXPECT_TRUE(planner.is_free(exit)) << exit.transpose();
  EXPECT_GE(collision.clearance(exit), kMargin_m - 1e-6) << exit.transpose();
  const double start_clearance_m = exact_distance(collision.polygons(), a, a);
  EXPECT_GT(start_clearance_m, 0.0);
  EXPECT_GE(exact_distance(collision.polygons(), a, exit), start_clearance_m * (1.0 - 1e-9))
      << a.transpose() << " -> " << exit.transpose();
  EXPECT_TRUE(collision.is_segment_free(a, exit, 0.0));
  EXPECT_NEAR(path.length_m, polyline_length(path.waypoints), 1e-9 * (1.0 + path.length_m));
  const Path rest{{path.waypoints.begin() + 1, path.waypoints.end()},
                  path.length_m - (exit - a).norm()};
  expect_valid(mission, collision, rest, exit, b);
}

TEST(PathPlanner, AStartInsideTheMarginBesideAWallLeavesItStraightAway) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const CollisionWorld collision(no_fly_of(mission));
  const PathPlanner planner(mission, kMargin_m);
  ExactReference reference(mission, kMargin_m);
  for (const double from_wall_m : {0.3, 1.7}) {
    SCOPED_TRACE("from the wall " + std::to_string(from_wall_m));
    const Vec2 a{10.0 + from_wall_m, 3.0};
    // Straight out, at the nodes' distance beyond the margin (the nearest free point but 2.1 mm).
    const Vec2 expected_exit{10.0 + kNodeRadius_m, 3.0};
    for (const Vec2& b : {Vec2(50, 3), Vec2(-50, 0), Vec2(0, 60), Vec2(30, -40)}) {
      SCOPED_TRACE("to " + std::to_string(b.x()) + ", " + std::to_string(b.y()));
      const auto path = planner.plan(a, b);
      ASSERT_TRUE(path);
      expect_leaves_the_margin(mission, collision, planner, *path, a, b);
      EXPECT_NEAR(path->waypoints[1].x(), expected_exit.x(), 1e-9);
      EXPECT_NEAR(path->waypoints[1].y(), expected_exit.y(), 1e-9);
      // From the exit on, the planner's usual near-optimal path.
      const double rest_m = path->length_m - (expected_exit - a).norm();
      EXPECT_LE(rest_m, 1.02 * reference.shortest(expected_exit, b));
    }
    const auto out = planner.plan(a, {50, 3});
    ASSERT_TRUE(out);
    EXPECT_EQ(out->waypoints.size(), 3u);
    EXPECT_NEAR(out->length_m, 40.0 - from_wall_m, 1e-9);
  }
  // Near a convex corner the way out is along its diagonal, away from the vertex.
  const Vec2 a{11, 11};
  const auto path = planner.plan(a, {50, 50});
  ASSERT_TRUE(path);
  expect_leaves_the_margin(mission, collision, planner, *path, a, {50, 50});
  const Vec2 diagonal = (path->waypoints[1] - Vec2(10, 10)) / kNodeRadius_m;
  EXPECT_NEAR(diagonal.x(), std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(diagonal.y(), std::sqrt(0.5), 1e-9);
}

TEST(PathPlanner, AStartInsideTheMarginOfAReflexCornerOrANarrowGapFindsAWayOut) {
  const Box bounds{{0, 0}, {200, 200}};
  // default.yaml's L-shaped building: its inner corner at (125, 45).
  const Polygon l_building({{110, 30}, {150, 30}, {150, 45}, {125, 45}, {125, 70}, {110, 70}});
  const Mission l_mission = mission_with({l_building}, bounds);
  const CollisionWorld l_collision(no_fly_of(l_mission));
  const PathPlanner l_planner(l_mission, kMargin_m);
  // 1.5 m from both walls of the inner corner, 1.7 m from the bottom wall (as seen in flight),
  // and 0.3 m from the wall at x = 150.
  for (const Vec2& a : {Vec2(126.5, 46.5), Vec2(121.71, 28.28), Vec2(150.3, 40.0)}) {
    for (const Vec2& b : {Vec2(180, 180), Vec2(185, 15), Vec2(100, 100)}) {
      SCOPED_TRACE(std::to_string(a.x()) + ", " + std::to_string(a.y()) + " to " +
                   std::to_string(b.x()) + ", " + std::to_string(b.y()));
      const auto path = l_planner.plan(a, b);
      ASSERT_TRUE(path);
      expect_leaves_the_margin(l_mission, l_collision, l_planner, *path, a, b);
    }
  }
  // In a 3 m gap (narrower than 2 × margin, so nothing passes it) the way out is along the gap,
  // never nearer to its walls than the start.
  const Mission gap = mission_with({rectangle(49, 0, 51, 48.5), rectangle(49, 51.5, 51, 100)},
                                   {{0, 0}, {100, 100}});
  const CollisionWorld gap_collision(no_fly_of(gap));
  const PathPlanner gap_planner(gap, kMargin_m);
  const Vec2 a{50, 50};
  const auto west = gap_planner.plan(a, {20, 50});
  ASSERT_TRUE(west);
  expect_leaves_the_margin(gap, gap_collision, gap_planner, *west, a, {20, 50});
  // Out of the gap: 2 m from the walls' corners at (49, 48.5) and (49, 51.5).
  EXPECT_LE(west->waypoints[1].x(), 49.0 - std::sqrt(kMargin_m * kMargin_m - 1.5 * 1.5));
  EXPECT_GT(west->waypoints[1].x(), 49.0 - kMargin_m - 0.5);
  EXPECT_NEAR(west->waypoints[1].y(), 50.0, 1e-9);
}

TEST(PathPlanner, NothingWhenNoFreePointIsInReachOfAStartInsideTheMargin) {
  // The bottom of a slot 3 m wide and 12 m deep: the nearest free point is 11 m away, farther
  // than the exit search looks (r0 + 2 × margin).
  const Polygon slotted(
      {{0, 0}, {20, 0}, {20, 20}, {11.5, 20}, {11.5, 8}, {8.5, 8}, {8.5, 20}, {0, 20}});
  const Mission mission = mission_with({slotted});
  const PathPlanner planner(mission, kMargin_m);
  const Vec2 a{10, 9};
  ASSERT_FALSE(planner.is_free(a));
  EXPECT_FALSE(planner.plan(a, {-50, 50}));
  // Near its mouth the way out is up the slot.
  const auto path = planner.plan({10, 19}, {10, 50});
  ASSERT_TRUE(path);
  const CollisionWorld collision(no_fly_of(mission));
  expect_leaves_the_margin(mission, collision, planner, *path, {10, 19}, {10, 50});
}

TEST(PathPlanner, IgnoresObstaclesThatOnlyBlockSight) {
  Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  mission.obstacles[0].no_fly = false;
  const PathPlanner planner(mission, kMargin_m);
  const auto path = planner.plan({-50, 0}, {50, 0});
  ASSERT_TRUE(path);
  EXPECT_DOUBLE_EQ(path->length_m, 100.0);
  EXPECT_EQ(planner.statistics().roadmap_nodes, 0);
}

TEST(PathPlanner, RejectsBadInputNamingIt) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  auto message = [](const std::function<void()>& build) {
    try {
      build();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { PathPlanner(mission, -1.0); }).find("safety_margin_m"),
            std::string::npos);
  EXPECT_NE(message([&] { PathPlanner(mission, std::nan("")); }).find("safety_margin_m"),
            std::string::npos);
  EXPECT_NE(message([&] { PathPlanner(mission, 2.0, {0.0}); }).find("max_corner_step_rad"),
            std::string::npos);
  Mission flat = mission;
  flat.bounds = {{0, 0}, {100, 0}};
  EXPECT_NE(message([&] { PathPlanner(flat, 2.0); }).find("bounds"), std::string::npos);
  Mission bow_tie = mission;
  bow_tie.obstacles.push_back({Polygon({{0, 0}, {10, 10}, {10, 0}, {0, 10}}), true, true});
  EXPECT_NE(message([&] { PathPlanner(bow_tie, 2.0); }).find("obstacle 1"), std::string::npos);
}

TEST(PathPlanner, ZeroMarginStillAvoidsTheObstacles) {
  const Mission mission = mission_with({rectangle(-10, -10, 10, 10)});
  const PathPlanner planner(mission, 0.0);
  EXPECT_FALSE(planner.is_free({10, 0}));  // the boundary is not free
  const auto path = planner.plan({-30, 0}, {30, 0});
  ASSERT_TRUE(path);
  // Via the corners: 2 · |(−30, 0) − (−10, 10)| + 20, plus at most 1e-3 m of node offset.
  EXPECT_NEAR(path->length_m, 2.0 * std::sqrt(500.0) + 20.0, 1e-3);
  const CollisionWorld collision(no_fly_of(mission));
  for (std::size_t i = 1; i < path->waypoints.size(); ++i)
    EXPECT_TRUE(collision.is_segment_free(path->waypoints[i - 1], path->waypoints[i], 0.0));
}

// A free point uniform in the bounds, by rejection.
Vec2 random_free_point(Rng& rng, const PathPlanner& planner, const Box& bounds) {
  for (;;) {
    const Vec2 p{rng.uniform(bounds.min.x(), bounds.max.x()),
                 rng.uniform(bounds.min.y(), bounds.max.y())};
    if (planner.is_free(p)) return p;
  }
}

TEST(PathPlanner, RandomWorldsGiveValidNearOptimalSymmetricPaths) {
  constexpr int kWorlds = 50;
  constexpr int kPairs = 200;
  int planned = 0, unreachable = 0;
  double worst_ratio = 0.0;
  for (int w = 0; w < kWorlds; ++w) {
    const Scenario scenario = make_random_world(5000 + w);
    const Mission& mission = scenario.mission;
    const CollisionWorld collision(no_fly_of(mission));
    const PathPlanner planner(mission, kMargin_m);
    ExactReference reference(mission, kMargin_m);
    Rng rng(77 + w);
    for (int k = 0; k < kPairs; ++k) {
      const Vec2 a = random_free_point(rng, planner, mission.bounds);
      const Vec2 b = random_free_point(rng, planner, mission.bounds);
      // is_free agrees with FCL's clearance (1e-6 m: FCL's tolerance).
      ASSERT_GE(collision.clearance(a), kMargin_m - 1e-6);
      const auto path = planner.plan(a, b);
      const double optimum_m = reference.shortest(a, b);
      SCOPED_TRACE("world " + std::to_string(5000 + w) + " pair " + std::to_string(k));
      ASSERT_EQ(path.has_value(), optimum_m < kInfinity)
          << a.transpose() << " -> " << b.transpose() << " optimum " << optimum_m;
      if (!path) {
        ++unreachable;
        continue;
      }
      ++planned;
      expect_valid(mission, collision, *path, a, b);
      // The reference is a lower bound and the path is valid, so it cannot be shorter.
      EXPECT_GE(path->length_m, optimum_m - 1e-6);
      EXPECT_LE(path->length_m, 1.02 * optimum_m) << a.transpose() << " -> " << b.transpose();
      worst_ratio = std::max(worst_ratio, path->length_m / std::max(optimum_m, 1e-12));
      if (k % 10 == 0) {
        const auto back = planner.plan(b, a);
        ASSERT_TRUE(back);
        EXPECT_NEAR(back->length_m, path->length_m, 1e-9 * (1.0 + path->length_m));
      }
    }
  }
  EXPECT_GT(planned, kWorlds * kPairs * 9 / 10);
  std::printf("planned %d, unreachable %d, worst length / optimum %.5f\n", planned, unreachable,
              worst_ratio);
}

// Starts inside the margin all over the random worlds: every way out found is valid, the rest of
// the path as well, and almost every such start has one (the rest stand in narrow gaps or pockets).
TEST(PathPlanner, RandomStartsInsideTheMarginLeaveItByValidPaths) {
  constexpr int kWorlds = 30;
  constexpr int kStarts = 100;
  int with_exit = 0, without = 0;
  for (int w = 0; w < kWorlds; ++w) {
    const Scenario scenario = make_random_world(7000 + w);
    const Mission& mission = scenario.mission;
    const CollisionWorld collision(no_fly_of(mission));
    const PathPlanner planner(mission, kMargin_m);
    Rng rng(91 + w);
    for (int k = 0; k < kStarts;) {
      const Vec2 a{rng.uniform(mission.bounds.min.x(), mission.bounds.max.x()),
                   rng.uniform(mission.bounds.min.y(), mission.bounds.max.y())};
      const double clearance_m = collision.clearance(a);
      if (!(clearance_m > 0.0 && clearance_m < kMargin_m) || planner.is_free(a)) continue;
      ++k;
      const Vec2 b = random_free_point(rng, planner, mission.bounds);
      SCOPED_TRACE("world " + std::to_string(7000 + w) + " start " + std::to_string(k));
      const auto path = planner.plan(a, b);
      const auto again = planner.plan(a, b);
      ASSERT_EQ(path.has_value(), again.has_value());
      if (!path) {
        ++without;
        continue;
      }
      EXPECT_EQ(path->waypoints, again->waypoints);
      // The way out does not depend on the goal.
      const auto elsewhere = planner.plan(a, random_free_point(rng, planner, mission.bounds));
      if (elsewhere) {
        EXPECT_EQ(elsewhere->waypoints[1], path->waypoints[1]);
      }
      ++with_exit;
      expect_leaves_the_margin(mission, collision, planner, *path, a, b);
    }
  }
  EXPECT_GT(with_exit, kWorlds * kStarts * 95 / 100);
  std::printf("starts inside the margin with a way out %d, without %d\n", with_exit, without);
}

}  // namespace
}  // namespace aloft
