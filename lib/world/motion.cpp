#include "aloft/world/motion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aloft {
namespace {

double cross(const Vec2& p, const Vec2& q) { return p.x() * q.y() - p.y() * q.x(); }

// The first wall or edge that the move a → b crosses inwards. `polygon` −1 means a wall of the
// bounds; `edge` then numbers the wall (0 left, 1 right, 2 bottom, 3 top).
struct Hit {
  double t = std::numeric_limits<double>::infinity();  // fraction of the move
  Vec2 normal{0.0, 0.0};                               // unit
  int polygon = -2;
  int edge = -1;
};

bool same_wall(const Hit& a, int polygon, int edge) {
  return a.polygon == polygon && a.edge == edge;
}

void consider(Hit& best, double t, const Vec2& normal, int polygon, int edge) {
  if (t >= 0.0 && t <= 1.0 && t < best.t) best = {t, normal, polygon, edge};
}

void find_wall_hit(const Box& bounds, const Vec2& a, const Vec2& b, const Hit& last, Hit& best) {
  const Vec2 r = b - a;
  if (b.x() < bounds.min.x() && r.x() < 0.0 && !same_wall(last, -1, 0))
    consider(best, (bounds.min.x() - a.x()) / r.x(), {1.0, 0.0}, -1, 0);
  if (b.x() > bounds.max.x() && r.x() > 0.0 && !same_wall(last, -1, 1))
    consider(best, (bounds.max.x() - a.x()) / r.x(), {1.0, 0.0}, -1, 1);
  if (b.y() < bounds.min.y() && r.y() < 0.0 && !same_wall(last, -1, 2))
    consider(best, (bounds.min.y() - a.y()) / r.y(), {0.0, 1.0}, -1, 2);
  if (b.y() > bounds.max.y() && r.y() > 0.0 && !same_wall(last, -1, 3))
    consider(best, (bounds.max.y() - a.y()) / r.y(), {0.0, 1.0}, -1, 3);
}

bool move_overlaps(const Box& box, const Vec2& a, const Vec2& b) {
  return std::max(a.x(), b.x()) >= box.min.x() && std::min(a.x(), b.x()) <= box.max.x() &&
         std::max(a.y(), b.y()) >= box.min.y() && std::min(a.y(), b.y()) <= box.max.y();
}

// Polygons are stored counter-clockwise, so edge s = d − c has the outward normal (s.y, −s.x);
// the move r enters across it exactly when r · (s.y, −s.x) = cross(r, s) < 0.
void find_edge_hit(const std::vector<Polygon>& polygons, const Vec2& a, const Vec2& b,
                   const Hit& last, Hit& best) {
  const Vec2 r = b - a;
  for (int k = 0, count = static_cast<int>(polygons.size()); k < count; ++k) {
    const Polygon& polygon = polygons[k];
    if (!move_overlaps(polygon.bounds(), a, b)) continue;
    for (int e = 0, n = static_cast<int>(polygon.size()); e < n; ++e) {
      const Vec2& c = polygon.vertex(e);
      const Vec2 s = polygon.edge_end(e) - c;
      const double denominator = cross(r, s);
      if (denominator >= 0.0 || same_wall(last, k, e)) continue;
      const Vec2 ca = c - a;
      const double t = cross(ca, s) / denominator;
      const double u = cross(ca, r) / denominator;
      if (u < 0.0 || u > 1.0) continue;
      consider(best, t, Vec2(s.y(), -s.x()) / s.norm(), k, e);
    }
  }
}

// FreeMotion::predict's fast path. Its test must be exact, not merely likely: a move it passes
// must be one on which the bounce search finds no hit and the end point is valid, so that skipping
// them changes nothing.
//
// One batch's states sit in a small region, and each moves at most about v_max dt, so only the
// no_fly polygons near the batch matter: the batch's `reach` is the bounding box of its start
// points grown by a margin, and only the bounding boxes of polygons that overlap it are kept, in a
// small array on the stack (structure of arrays, so the test is a short branch-free loop). A move
// that the fast path takes must lie inside the reach (checked exactly, move by move, so the margin
// need not bound the move's rounding); a polygon box left out is then disjoint from the move's box.
class FastPath {
 public:
  static constexpr int kCapacity = 16;

  // False when more than kCapacity polygons' boxes overlap the reach: no fast path then.
  bool gather(std::span<const double> x, std::span<const double> y, double margin,
              const std::vector<Polygon>* polygons) {
    double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x;
    double lo_y = lo_x, hi_y = hi_x;
    for (std::size_t i = 0, n = x.size(); i < n; ++i) {
      lo_x = std::min(lo_x, x[i]);
      hi_x = std::max(hi_x, x[i]);
      lo_y = std::min(lo_y, y[i]);
      hi_y = std::max(hi_y, y[i]);
    }
    // Unclamped speeds (v_max infinite or NaN) give an infinite or NaN margin: then the reach
    // holds everything or nothing, and either is correct.
    reach_.min = Vec2(lo_x - margin, lo_y - margin);
    reach_.max = Vec2(hi_x + margin, hi_y + margin);
    count_ = 0;
    if (polygons == nullptr) return true;
    for (const Polygon& polygon : *polygons) {
      const Box& box = polygon.bounds();
      if (!move_overlaps(box, reach_.min, reach_.max)) continue;
      if (count_ == kCapacity) return false;
      min_x_[count_] = box.min.x();
      min_y_[count_] = box.min.y();
      max_x_[count_] = box.max.x();
      max_y_[count_] = box.max.y();
      ++count_;
    }
    return true;
  }

  // The move a → b, with b strictly inside the bounds (so neither is NaN), lies in the reach and
  // overlaps (as move_overlaps) no kept box, hence no polygon's box.
  bool clear(const Vec2& a, const Vec2& b) const {
    const double lo_x = std::min(a.x(), b.x()), hi_x = std::max(a.x(), b.x());
    const double lo_y = std::min(a.y(), b.y()), hi_y = std::max(a.y(), b.y());
    bool blocked = !(lo_x >= reach_.min.x() && hi_x <= reach_.max.x() && lo_y >= reach_.min.y() &&
                     hi_y <= reach_.max.y());
    for (int k = 0; k < count_; ++k) {
      blocked |=
          (hi_x >= min_x_[k]) & (lo_x <= max_x_[k]) & (hi_y >= min_y_[k]) & (lo_y <= max_y_[k]);
    }
    return !blocked;
  }

 private:
  Box reach_;
  double min_x_[kCapacity], min_y_[kCapacity], max_x_[kCapacity], max_y_[kCapacity];
  int count_ = 0;
};

}  // namespace

bool FreeMotion::is_valid_position(const Vec2& p) const {
  if (!bounds.contains(p)) return false;
  if (no_fly == nullptr) return true;
  for (const Polygon& polygon : *no_fly) {
    if (polygon.contains(p)) return false;
  }
  return true;
}

void FreeMotion::predict(std::span<double> x, std::span<double> y, std::span<double> vx,
                         std::span<double> vy, double dt_s, Rng& rng) const {
  if (!(dt_s > 0.0)) return;
  const double velocity_sigma = accel_sigma * std::sqrt(dt_s);
  const double max_speed_sq = max_speed_mps * max_speed_mps;
  const bool has_obstacles = no_fly != nullptr && !no_fly->empty();
  // The margin only needs to cover the typical move, |v| dt <= v_max dt (see FastPath).
  FastPath fast_path;
  const bool fast = fast_path.gather(x, y, 2.0 * max_speed_mps * dt_s, no_fly);

  for (std::size_t i = 0, n = x.size(); i < n; ++i) {
    Vec2 v(vx[i] + velocity_sigma * rng.normal(), vy[i] + velocity_sigma * rng.normal());
    const double speed_sq = v.squaredNorm();
    if (speed_sq > max_speed_sq) v *= max_speed_mps / std::sqrt(speed_sq);
    const Vec2 drawn_velocity = v;

    const Vec2 start(x[i], y[i]);
    Vec2 to = start + v * dt_s;
    // Fast path: an end point strictly inside the bounds crosses no wall inwards, and a move whose
    // bounding box meets no obstacle's bounding box crosses no edge, so the bounce search below
    // would find nothing; nor can the end point lie in the bounds of (hence in) a no_fly polygon.
    // The bounce search would leave `to` and `v` as they are: write them directly.
    const bool strictly_inside = to.x() > bounds.min.x() && to.x() < bounds.max.x() &&
                                 to.y() > bounds.min.y() && to.y() < bounds.max.y();
    if (!(fast && strictly_inside && fast_path.clear(start, to))) {
      Vec2 from = start;
      Hit last;
      bool settled = false;
      for (int bounce = 0; bounce <= kMaxBounces; ++bounce) {
        Hit hit;
        find_wall_hit(bounds, from, to, last, hit);
        if (has_obstacles) find_edge_hit(*no_fly, from, to, last, hit);
        if (hit.polygon == -2) {
          settled = true;
          break;
        }
        if (bounce == kMaxBounces) break;
        const Vec2 contact = from + hit.t * (to - from);
        to -= 2.0 * (to - contact).dot(hit.normal) * hit.normal;
        v -= 2.0 * v.dot(hit.normal) * hit.normal;
        from = contact;
        last = hit;
      }
      if (!settled || !is_valid_position(to)) {
        to = start;
        v = -drawn_velocity;
      }
    }
    x[i] = to.x();
    y[i] = to.y();
    vx[i] = v.x();
    vy[i] = v.y();
  }
}

void RoadMotion::predict(std::span<int> link, std::span<double> distance_m,
                         std::span<double> speed_mps, std::span<std::int8_t> direction, double dt_s,
                         Rng& rng) const {
  if (!(dt_s > 0.0)) return;
  const double speed_sigma = accel_sigma * std::sqrt(dt_s);
  for (std::size_t i = 0, n = link.size(); i < n; ++i) {
    const double speed = std::clamp(speed_mps[i] + speed_sigma * rng.normal(), 0.0, max_speed_mps);
    speed_mps[i] = speed;
    double remaining = speed * dt_s;
    int current = link[i];
    double distance = distance_m[i];
    std::int8_t heading = direction[i] >= 0 ? std::int8_t{1} : std::int8_t{-1};
    for (int crossings = 0;; ++crossings) {
      const RoadLink& road = roads->link(current);
      const double room = heading > 0 ? road.length_m - distance : distance;
      if (remaining <= room) {
        distance += heading > 0 ? remaining : -remaining;
        break;
      }
      remaining -= room;
      distance = heading > 0 ? road.length_m : 0.0;
      if (crossings == kMaxNodeCrossings) break;
      const int node = heading > 0 ? road.to : road.from;
      const std::vector<int>& here = roads->links_at(node);
      if (here.size() <= 1) {  // dead end: U-turn on the same link
        heading = static_cast<std::int8_t>(-heading);
        continue;
      }
      // The k-th link at the node, the current one skipped.
      std::size_t k = rng.below(here.size() - 1);
      for (std::size_t j = 0; j <= k && j < here.size(); ++j) {
        if (here[j] == current) ++k;
      }
      current = here[std::min(k, here.size() - 1)];
      const RoadLink& next = roads->link(current);
      heading = next.from == node ? std::int8_t{1} : std::int8_t{-1};
      distance = heading > 0 ? 0.0 : next.length_m;
    }
    link[i] = current;
    distance_m[i] = std::clamp(distance, 0.0, roads->link(current).length_m);
    direction[i] = heading;
  }
}

RoadState project_onto_roads(const RoadNetwork& roads, const Vec2& position, const Vec2& velocity,
                             double max_speed_mps) {
  const RoadNetwork::Projection projection = roads.project(position);
  const RoadLink& road = roads.link(projection.link);
  const Vec2 along = roads.node_position(road.to) - roads.node_position(road.from);
  RoadState state;
  state.link = projection.link;
  state.distance_m = projection.distance_m;
  state.speed_mps = std::clamp(velocity.norm(), 0.0, max_speed_mps);
  state.direction = velocity.dot(along) < 0.0 ? std::int8_t{-1} : std::int8_t{1};
  return state;
}

}  // namespace aloft
