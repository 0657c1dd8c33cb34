#include "bench_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aloft::bench {
namespace {

// Outlines in the unit square [0, 1]^2, scaled and turned by `place`.
std::vector<Vec2> convex_outline(Rng& rng) {
  const int n = 3 + static_cast<int>(rng.below(6));
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
  std::sort(angles.begin(), angles.end());
  std::vector<Vec2> v;
  for (double angle : angles) v.emplace_back(0.5 + 0.5 * std::cos(angle), 0.5 + 0.5 * std::sin(angle));
  return v;
}

std::vector<Vec2> star_outline(Rng& rng) {
  const int n = 6 + static_cast<int>(rng.below(7));
  std::vector<Vec2> v;
  for (int i = 0; i < n; ++i) {
    const double angle = 2.0 * std::numbers::pi * (i + rng.uniform(-0.3, 0.3)) / n;
    const double radius = rng.uniform(0.2, 0.5);
    v.emplace_back(0.5 + radius * std::cos(angle), 0.5 + radius * std::sin(angle));
  }
  return v;
}

std::vector<Vec2> l_outline(Rng& rng) {
  const double t = rng.uniform(0.3, 0.6);
  return {{0, 0}, {1, 0}, {1, t}, {t, t}, {t, 1}, {0, 1}};
}

std::vector<Vec2> u_outline(Rng& rng) {
  const double t = rng.uniform(0.2, 0.35);
  return {{0, 0}, {1, 0}, {1, 1}, {1 - t, 1}, {1 - t, t}, {t, t}, {t, 1}, {0, 1}};
}

Polygon place(const std::vector<Vec2>& unit, double size_m, double angle, const Vec2& center) {
  const double c = std::cos(angle), s = std::sin(angle);
  std::vector<Vec2> v;
  for (const Vec2& p : unit) {
    const Vec2 local = (p - Vec2(0.5, 0.5)) * size_m;
    v.push_back(center + Vec2(c * local.x() - s * local.y(), s * local.x() + c * local.y()));
  }
  return Polygon(v);
}

bool boxes_overlap(const Box& a, const Box& b) {
  return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() &&
         b.min.y() <= a.max.y();
}

}  // namespace

std::vector<Polygon> random_obstacles(Rng& rng) {
  const std::size_t count = 4 + rng.below(5);
  std::vector<Polygon> polygons;
  while (polygons.size() < count) {
    std::vector<Vec2> unit;
    switch (rng.below(4)) {
      case 0: unit = convex_outline(rng); break;
      case 1: unit = star_outline(rng); break;
      case 2: unit = l_outline(rng); break;
      default: unit = u_outline(rng); break;
    }
    const double size_m = rng.uniform(10.0, 40.0);
    const Vec2 center(rng.uniform(20.0, kWorldSize_m - 20.0), rng.uniform(20.0, kWorldSize_m - 20.0));
    Polygon polygon = place(unit, size_m, rng.uniform(0.0, 2.0 * std::numbers::pi), center);
    if (Polygon::validate(polygon.vertices())) continue;
    const bool overlaps = std::any_of(polygons.begin(), polygons.end(), [&](const Polygon& other) {
      return boxes_overlap(other.bounds(), polygon.bounds());
    });
    if (!overlaps) polygons.push_back(std::move(polygon));
  }
  return polygons;
}

std::vector<Vec2> random_points(Rng& rng, std::size_t count) {
  std::vector<Vec2> points;
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    points.emplace_back(rng.uniform(0.0, kWorldSize_m), rng.uniform(0.0, kWorldSize_m));
  return points;
}

}  // namespace aloft::bench
