#include "aloft/planning/path_planner.hpp"

#include "aloft/geometry/collision_world.hpp"
#include "aloft/geometry/segment.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <string>
#include <utility>

namespace aloft {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Nodes sit this far beyond the margin so that FCL's tolerance (≈ 1e-6 m) never decides the
// edges along an inflated outline, which run exactly at this distance from the obstacle.
constexpr double kNodeRelativeOffset = 1e-3;
constexpr double kNodeAbsoluteOffset_m = 1e-4;

double cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// The outward normal of an edge with direction `t` of a counter-clockwise polygon.
Vec2 outward_normal(const Vec2& t) { return {t.y(), -t.x()}; }

// The direction of travel, counter-clockwise round a circle, at the point at angle `angle_rad`.
Vec2 travel_direction(double angle_rad) { return {-std::sin(angle_rad), std::cos(angle_rad)}; }

bool boxes_overlap(const Box& u, const Box& v) {
  return u.min.x() <= v.max.x() && v.min.x() <= u.max.x() && u.min.y() <= v.max.y() &&
         v.min.y() <= u.max.y();
}

Box grown(const Box& box, double by_m) {
  return {box.min - Vec2(by_m, by_m), box.max + Vec2(by_m, by_m)};
}

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

// The exit search of a start inside the margin (path_planner.hpp): rings of kExitDirections
// candidates, kExitRings of them kExitRingsPerMargin apart per margin beyond the nearest possible.
constexpr int kExitDirections = 32;
constexpr int kExitRings = 17;
constexpr double kExitRingsPerMargin = 8.0;
// An exit segment may come this much (relative) nearer to an obstacle than its start, for rounding:
// a segment straight away from the nearest wall starts exactly at that distance.
constexpr double kExitClearanceSlack = 1e-9;

// Unit rotations (cos, sin) in search order: 0, +step, −step, +2·step, …, π.
const std::array<Vec2, kExitDirections>& exit_rotations() {
  static const std::array<Vec2, kExitDirections> rotations = [] {
    std::array<Vec2, kExitDirections> table;
    const double step_rad = 2.0 * std::numbers::pi / kExitDirections;
    for (int i = 0; i < kExitDirections; ++i) {
      const int turns = (i + 1) / 2;
      const double angle_rad = (i % 2 == 1 ? turns : -turns) * step_rad;
      table[i] = {std::cos(angle_rad), std::sin(angle_rad)};
    }
    return table;
  }();
  return rotations;
}

Vec2 rotated(const Vec2& v, const Vec2& rotation) {
  return {rotation.x() * v.x() - rotation.y() * v.y(), rotation.y() * v.x() + rotation.x() * v.y()};
}

// A roadmap node and the two directions of the inflated outline leaving it (towards its
// neighbours on the outline). Zero directions: no outline to be tangent to (a node on the bounds).
struct Node {
  Vec2 position;
  int polygon = 0;  // whose outline the node is on
  Vec2 outline_back{0.0, 0.0};
  Vec2 outline_forward{0.0, 0.0};
};

// A line from the node towards `other` can be part of a shortest path only when it supports the
// inflated outline at the node: both outline directions on the same side of it. A direction within
// kTangentTolerance (relative) of the line counts as on it, so that the outline's own pieces, which
// lie along the line up to rounding, are kept.
constexpr double kTangentTolerance = 1e-9;

bool is_tangent(const Node& node, const Vec2& other) {
  const Vec2 direction = other - node.position;
  const double tolerance = kTangentTolerance * direction.norm();
  const double back = cross(direction, node.outline_back);
  const double forward = cross(direction, node.outline_forward);
  return !((back > tolerance && forward < -tolerance) ||
           (back < -tolerance && forward > tolerance));
}

void validate_input(const Mission& mission, double margin_m, const PathPlannerOptions& options) {
  if (!std::isfinite(margin_m) || margin_m < 0.0)
    throw std::invalid_argument("PathPlanner: safety_margin_m must be finite and >= 0, got " +
                                std::to_string(margin_m));
  const Box& b = mission.bounds;
  if (!b.min.allFinite() || !b.max.allFinite() || !(b.max.x() > b.min.x()) ||
      !(b.max.y() > b.min.y()))
    throw std::invalid_argument(
        "PathPlanner: mission bounds must be finite with max > min on both axes");
  const double step = options.max_corner_step_rad;
  if (!(step > 0.0 && step <= std::numbers::pi))
    throw std::invalid_argument("PathPlanner: max_corner_step_rad must be in (0, pi], got " +
                                std::to_string(step));
}

std::vector<Polygon> validated_no_fly(const Mission& mission) {
  std::vector<Polygon> polygons;
  for (std::size_t i = 0; i < mission.obstacles.size(); ++i) {
    const Obstacle& obstacle = mission.obstacles[i];
    if (!obstacle.no_fly) continue;
    if (auto problem = Polygon::validate(obstacle.polygon.vertices()))
      throw std::invalid_argument("PathPlanner: obstacle " + std::to_string(i) + ": " + *problem);
    polygons.push_back(obstacle.polygon);
  }
  return polygons;
}

// The inflated outline of one polygon at radius `offset_m`: the circumscribed chain's nodes at
// convex vertices, and (for `ring`) the full closed outline including the tangent points and the
// mitred points at reflex vertices, used to find where the outline crosses the bounds.
struct Outline {
  std::vector<Node> nodes;
  std::vector<Vec2> ring;
  double reach_m = 0.0;  // no point of the outline is farther than this from the polygon
};

Outline inflate(const Polygon& polygon, double offset_m, double max_step_rad) {
  Outline outline;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& v = polygon.vertex(i);
    const Vec2 in = (v - polygon.vertex((i + n - 1) % n)).normalized();
    const Vec2 out = (polygon.edge_end(i) - v).normalized();
    const Vec2 n_in = outward_normal(in);
    const Vec2 n_out = outward_normal(out);
    const double turn_rad = std::atan2(cross(in, out), in.dot(out));
    if (turn_rad <= 0.0) {
      // Reflex (or straight): where the two offset edges meet.
      outline.ring.push_back(v + offset_m * (n_in + n_out) / (1.0 + n_in.dot(n_out)));
      continue;
    }
    const int pieces = std::max(1, static_cast<int>(std::ceil(turn_rad / max_step_rad)));
    const double piece_rad = turn_rad / pieces;
    const double node_radius_m = offset_m / std::cos(0.5 * piece_rad);
    outline.reach_m = std::max(outline.reach_m, node_radius_m);
    const double first_rad = std::atan2(n_in.y(), n_in.x());
    outline.ring.push_back(v + offset_m * n_in);
    for (int j = 0; j < pieces; ++j) {
      const double angle_rad = first_rad + (j + 0.5) * piece_rad;
      Node node;
      node.position = v + node_radius_m * Vec2(std::cos(angle_rad), std::sin(angle_rad));
      node.outline_back = -travel_direction(angle_rad - 0.5 * piece_rad);
      node.outline_forward = travel_direction(angle_rad + 0.5 * piece_rad);
      outline.nodes.push_back(node);
      outline.ring.push_back(node.position);
    }
    outline.ring.push_back(v + offset_m * n_out);
  }
  return outline;
}

// Where segment pq crosses the border of `bounds`, pulled exactly onto it.
void add_border_crossings(const Vec2& p, const Vec2& q, const Box& bounds,
                          std::vector<Vec2>& crossings) {
  for (int axis = 0; axis < 2; ++axis) {
    for (const double wall : {bounds.min[axis], bounds.max[axis]}) {
      const double dp = p[axis] - wall;
      const double dq = q[axis] - wall;
      if (!((dp < 0.0 && dq > 0.0) || (dp > 0.0 && dq < 0.0))) continue;
      Vec2 crossing = p + (dp / (dp - dq)) * (q - p);
      crossing[axis] = wall;
      const int other = 1 - axis;
      if (crossing[other] < bounds.min[other] || crossing[other] > bounds.max[other]) continue;
      crossings.push_back(crossing);
    }
  }
}

}  // namespace

struct PathPlanner::Impl {
  double margin_m = 0.0;
  Box bounds;
  std::vector<Polygon> no_fly;
  std::vector<Box> no_fly_boxes;  // each polygon's bounding box grown by the margin
  // A free point nearer than this to polygon k may lie inside its inflated outline (between the
  // rounded inflation and the circumscribed chains), where the tangent rule does not hold.
  std::vector<double> outline_reach_m;
  CollisionWorld collision;  // FCL: every roadmap edge is decided here
  std::vector<Node> nodes;
  std::vector<Vec2> node_positions;
  // Adjacency in compressed rows: node i's neighbours are targets[first[i] .. first[i + 1]).
  std::vector<int> first;
  std::vector<int> targets;
  std::vector<double> lengths_m;

  bool point_free(const Vec2& p, double clearance_m) const;
  std::vector<char> outlines_near(const Vec2& p) const;
  bool may_use(const Node& node, const Vec2& p, const std::vector<char>& near) const {
    return near[node.polygon] || is_tangent(node, p);
  }
  bool segment_free(const Vec2& a, const Vec2& b) const;
  void add_nodes(double max_step_rad);
  void add_edges();
  std::optional<Path> search(const Vec2& a, const Vec2& b) const;
  std::optional<Path> plan_between_free(const Vec2& a, const Vec2& b) const;
  std::optional<Vec2> exit_point(const Vec2& a) const;
  bool exit_segment_clear(const Vec2& a, const Vec2& p, double clearance_sq) const;
};

// Exact 2D: p is outside every no_fly polygon (the boundary is not free) and at least
// `clearance_m` from each.
bool PathPlanner::Impl::point_free(const Vec2& p, double clearance_m) const {
  const double clearance_sq = clearance_m * clearance_m;
  for (std::size_t k = 0; k < no_fly.size(); ++k) {
    const Polygon& polygon = no_fly[k];
    if (!grown(polygon.bounds(), clearance_m).contains(p)) continue;
    if (polygon.contains(p)) return false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (squared_distance_point_to_segment(p, polygon.vertex(i), polygon.edge_end(i)) <
          clearance_sq)
        return false;
    }
  }
  return true;
}

// Exact 2D: segment ab stays at least the margin from every obstacle. Both ends must already be
// free, so a segment that enters a polygon crosses its boundary (distance 0).
bool PathPlanner::Impl::segment_free(const Vec2& a, const Vec2& b) const {
  const Box span{a.cwiseMin(b), a.cwiseMax(b)};
  const double margin_sq = margin_m * margin_m;
  for (std::size_t k = 0; k < no_fly.size(); ++k) {
    if (!boxes_overlap(span, no_fly_boxes[k])) continue;
    const Polygon& polygon = no_fly[k];
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const double d_sq =
          squared_distance_segment_to_segment(a, b, polygon.vertex(i), polygon.edge_end(i));
      if (d_sq < margin_sq || d_sq == 0.0) return false;
    }
  }
  return true;
}

// Exact 2D: segment ap stays at least sqrt(clearance_sq) from every obstacle (clearance_sq > 0, so
// it touches none).
bool PathPlanner::Impl::exit_segment_clear(const Vec2& a, const Vec2& p,
                                           double clearance_sq) const {
  const Box span = grown({a.cwiseMin(p), a.cwiseMax(p)}, std::sqrt(clearance_sq));
  for (const Polygon& polygon : no_fly) {
    if (!boxes_overlap(span, polygon.bounds())) continue;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (squared_distance_segment_to_segment(a, p, polygon.vertex(i), polygon.edge_end(i)) <
          clearance_sq)
        return false;
    }
  }
  return true;
}

// The exit of a start inside the margin (path_planner.hpp), or nothing. `a` is finite, in the
// bounds and not free.
std::optional<Vec2> PathPlanner::Impl::exit_point(const Vec2& a) const {
  // The nearest obstacle point; only polygons within the margin can hold it, since a is not free.
  double nearest_sq = kInfinity;
  Vec2 nearest = a;
  for (std::size_t k = 0; k < no_fly.size(); ++k) {
    const Polygon& polygon = no_fly[k];
    if (!no_fly_boxes[k].contains(a)) continue;
    if (polygon.contains(a)) return std::nullopt;  // inside or on an obstacle: no way out
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 q = closest_point_on_segment(a, polygon.vertex(i), polygon.edge_end(i));
      const double d_sq = (a - q).squaredNorm();
      if (d_sq < nearest_sq) {
        nearest_sq = d_sq;
        nearest = q;
      }
    }
  }
  if (!(nearest_sq > 0.0) || !(nearest_sq < kInfinity)) return std::nullopt;
  const double nearest_m = std::sqrt(nearest_sq);
  const Vec2 away = (a - nearest) / nearest_m;
  // As far beyond the margin as the roadmap's nodes, so that rounding never makes a' not free.
  const double extra_m = margin_m * kNodeRelativeOffset + kNodeAbsoluteOffset_m;
  const double first_radius_m = std::max(0.0, margin_m - nearest_m) + extra_m;
  const double ring_step_m = margin_m / kExitRingsPerMargin;
  const double clearance_sq = nearest_sq * (1.0 - kExitClearanceSlack);
  for (int ring = 0; ring < kExitRings; ++ring) {
    const double radius_m = first_radius_m + ring * ring_step_m;
    for (const Vec2& rotation : exit_rotations()) {
      const Vec2 p = a + radius_m * rotated(away, rotation);
      if (!bounds.contains(p) || !point_free(p, margin_m)) continue;
      if (exit_segment_clear(a, p, clearance_sq)) return p;
    }
  }
  return std::nullopt;
}

// Per polygon: whether p is nearer to it than its outline's reach.
std::vector<char> PathPlanner::Impl::outlines_near(const Vec2& p) const {
  std::vector<char> near(no_fly.size(), 0);
  for (std::size_t k = 0; k < no_fly.size(); ++k) {
    if (!grown(no_fly[k].bounds(), outline_reach_m[k]).contains(p)) continue;
    near[k] = no_fly[k].distance(p) < outline_reach_m[k];
  }
  return near;
}

void PathPlanner::Impl::add_nodes(double max_step_rad) {
  const double offset_m = margin_m * (1.0 + kNodeRelativeOffset) + kNodeAbsoluteOffset_m;
  // Kept when at least half the extra offset clear of everything, so no other obstacle is
  // nearer than the margin to the node's outline pieces by more than rounding.
  const double keep_clearance_m = 0.5 * (margin_m + offset_m);
  auto keep = [&](const Node& node) {
    if (bounds.contains(node.position) && point_free(node.position, keep_clearance_m))
      nodes.push_back(node);
  };
  for (std::size_t k = 0; k < no_fly.size(); ++k) {
    const Outline outline = inflate(no_fly[k], offset_m, max_step_rad);
    outline_reach_m.push_back(outline.reach_m);
    for (Node node : outline.nodes) {
      node.polygon = static_cast<int>(k);
      keep(node);
    }
    std::vector<Vec2> crossings;
    for (std::size_t i = 0; i < outline.ring.size(); ++i)
      add_border_crossings(outline.ring[i], outline.ring[(i + 1) % outline.ring.size()], bounds,
                           crossings);
    for (const Vec2& crossing : crossings) keep(Node{crossing, static_cast<int>(k)});
  }
  node_positions.reserve(nodes.size());
  for (const Node& node : nodes) node_positions.push_back(node.position);
}

void PathPlanner::Impl::add_edges() {
  const int count = static_cast<int>(nodes.size());
  std::vector<std::vector<int>> neighbours(count);
  std::vector<std::vector<char>> near(count);
  for (int i = 0; i < count; ++i) near[i] = outlines_near(nodes[i].position);
  for (int i = 0; i < count; ++i) {
    for (int j = i + 1; j < count; ++j) {
      // A node lies on its own polygon's outline, never inside it: the tangent rule holds there.
      const bool same_outline = nodes[i].polygon == nodes[j].polygon;
      if (same_outline
              ? !is_tangent(nodes[i], nodes[j].position) || !is_tangent(nodes[j], nodes[i].position)
              : !may_use(nodes[i], nodes[j].position, near[j]) ||
                    !may_use(nodes[j], nodes[i].position, near[i]))
        continue;
      if (!collision.is_segment_free(nodes[i].position, nodes[j].position, margin_m)) continue;
      neighbours[i].push_back(j);
      neighbours[j].push_back(i);
    }
  }
  first.assign(1, 0);
  for (int i = 0; i < count; ++i) {
    for (const int j : neighbours[i]) {
      targets.push_back(j);
      lengths_m.push_back((nodes[j].position - nodes[i].position).norm());
    }
    first.push_back(static_cast<int>(targets.size()));
  }
}

// A* from a to b over the roadmap plus a's and b's tangent connections; a–b is known blocked.
std::optional<Path> PathPlanner::Impl::search(const Vec2& a, const Vec2& b) const {
  const int count = static_cast<int>(nodes.size());
  constexpr int kFromStart = -1;
  std::vector<double> cost_m(count, kInfinity);
  std::vector<double> to_goal_m(count, kInfinity);
  std::vector<int> parent(count, kFromStart);
  using Entry = std::pair<double, int>;  // (cost so far + straight distance to b, node)
  std::vector<Entry> storage;
  storage.reserve(4 * static_cast<std::size_t>(count));
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open(std::greater<>{},
                                                                      std::move(storage));
  const std::vector<char> near_a = outlines_near(a);
  const std::vector<char> near_b = outlines_near(b);
  for (int i = 0; i < count; ++i) {
    const Vec2& p = nodes[i].position;
    if (may_use(nodes[i], b, near_b) && segment_free(p, b)) to_goal_m[i] = (b - p).norm();
    if (may_use(nodes[i], a, near_a) && segment_free(a, p)) {
      cost_m[i] = (p - a).norm();
      open.emplace(cost_m[i] + (b - p).norm(), i);
    }
  }
  double best_m = kInfinity;
  int best_last = kFromStart;
  while (!open.empty()) {
    const auto [estimate_m, i] = open.top();
    open.pop();
    if (estimate_m >= best_m) break;  // the heuristic is consistent: nothing better remains
    if (estimate_m > cost_m[i] + (b - nodes[i].position).norm()) continue;  // stale entry
    if (cost_m[i] + to_goal_m[i] < best_m) {
      best_m = cost_m[i] + to_goal_m[i];
      best_last = i;
    }
    for (int e = first[i]; e < first[i + 1]; ++e) {
      const int j = targets[e];
      const double through_m = cost_m[i] + lengths_m[e];
      if (through_m >= cost_m[j]) continue;
      cost_m[j] = through_m;
      parent[j] = i;
      open.emplace(through_m + (b - nodes[j].position).norm(), j);
    }
  }
  if (best_last == kFromStart) return std::nullopt;
  Path path;
  path.waypoints.push_back(b);
  for (int i = best_last; i != kFromStart; i = parent[i])
    path.waypoints.push_back(nodes[i].position);
  path.waypoints.push_back(a);
  std::reverse(path.waypoints.begin(), path.waypoints.end());
  path.length_m = best_m;
  return path;
}

PathPlanner::PathPlanner(const Mission& mission, double safety_margin_m)
    : PathPlanner(mission, safety_margin_m, PathPlannerOptions{}) {}

PathPlanner::PathPlanner(const Mission& mission, double safety_margin_m,
                         const PathPlannerOptions& options)
    : impl_(std::make_unique<Impl>()) {
  validate_input(mission, safety_margin_m, options);
  impl_->margin_m = safety_margin_m;
  impl_->bounds = mission.bounds;
  impl_->no_fly = validated_no_fly(mission);
  for (const Polygon& polygon : impl_->no_fly)
    impl_->no_fly_boxes.push_back(grown(polygon.bounds(), safety_margin_m));
  impl_->collision = CollisionWorld(impl_->no_fly);
  impl_->add_nodes(options.max_corner_step_rad);
  impl_->add_edges();
}

PathPlanner::~PathPlanner() = default;
PathPlanner::PathPlanner(PathPlanner&&) noexcept = default;
PathPlanner& PathPlanner::operator=(PathPlanner&&) noexcept = default;

bool PathPlanner::is_free(const Vec2& p) const {
  return p.allFinite() && impl_->bounds.contains(p) && impl_->point_free(p, impl_->margin_m);
}

std::optional<Path> PathPlanner::Impl::plan_between_free(const Vec2& a, const Vec2& b) const {
  if (segment_free(a, b)) return Path{{a, b}, (b - a).norm()};
  return search(a, b);
}

std::optional<Path> PathPlanner::plan(const Vec2& a, const Vec2& b) const {
  if (!is_free(b)) return std::nullopt;
  if (is_free(a)) return impl_->plan_between_free(a, b);
  if (!a.allFinite() || !impl_->bounds.contains(a)) return std::nullopt;
  const std::optional<Vec2> exit = impl_->exit_point(a);
  if (!exit) return std::nullopt;
  const double exit_m = (*exit - a).norm();
  if (*exit == b) return Path{{a, b}, exit_m};
  std::optional<Path> rest = impl_->plan_between_free(*exit, b);
  if (!rest) return std::nullopt;
  rest->waypoints.insert(rest->waypoints.begin(), a);
  rest->length_m += exit_m;
  return rest;
}

double PathPlanner::safety_margin_m() const { return impl_->margin_m; }

PathPlannerStatistics PathPlanner::statistics() const {
  return {static_cast<int>(impl_->nodes.size()), static_cast<int>(impl_->targets.size() / 2)};
}

const std::vector<Vec2>& PathPlanner::roadmap_nodes() const { return impl_->node_positions; }

}  // namespace aloft
