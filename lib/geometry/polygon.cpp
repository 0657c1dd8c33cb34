#include "aloft/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace aloft {
namespace {

double signed_area(const std::vector<Vec2>& v) {
  double twice = 0.0;
  for (std::size_t i = 0, n = v.size(); i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    twice += a.x() * b.y() - b.x() * a.y();
  }
  return 0.5 * twice;
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return orientation(a, b, p) == 0.0 && p.x() >= std::min(a.x(), b.x()) &&
         p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
         p.y() <= std::max(a.y(), b.y());
}

// Closed segments ab and cd share at least one point.
bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace

Polygon::Polygon(std::vector<Vec2> vertices) : vertices_(std::move(vertices)) {
  area_ = signed_area(vertices_);
  if (area_ < 0.0) {
    std::reverse(vertices_.begin(), vertices_.end());
    area_ = -area_;
  }
  if (!vertices_.empty()) {
    bounds_.min = bounds_.max = vertices_.front();
    for (const Vec2& v : vertices_) {
      bounds_.min = bounds_.min.cwiseMin(v);
      bounds_.max = bounds_.max.cwiseMax(v);
    }
  }
}

std::optional<std::string> Polygon::validate(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  if (n < 3) return "a polygon needs at least 3 vertices, got " + std::to_string(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i].x()) || !std::isfinite(v[i].y()))
      return "vertex " + std::to_string(i) + " is not finite";
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (v[i] == v[j])
        return "vertices " + std::to_string(i) + " and " + std::to_string(j) + " coincide";
    }
  }
  if (std::abs(signed_area(v)) <= 0.0) return "the polygon has zero area";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const bool adjacent = (j == i + 1) || (i == 0 && j == n - 1);
      const Vec2& c = v[j];
      const Vec2& d = v[(j + 1) % n];
      if (adjacent) {
        // Adjacent edges share one vertex; they must not fold back over each other.
        const Vec2& shared = (j == i + 1) ? b : a;
        const Vec2& far_of_first = (j == i + 1) ? a : b;
        const Vec2& far_of_second = (j == i + 1) ? d : c;
        if (orientation(far_of_first, shared, far_of_second) == 0.0 &&
            (far_of_first - shared).dot(far_of_second - shared) > 0.0) {
          return "edges " + std::to_string(i) + " and " + std::to_string(j) + " overlap";
        }
        continue;
      }
      if (segments_touch(a, b, c, d)) {
        std::ostringstream message;
        message << "the polygon intersects itself: edges " << i << " and " << j << " meet";
        return message.str();
      }
    }
  }
  return std::nullopt;
}

bool Polygon::contains(const Vec2& p) const {
  if (!bounds_.contains(p)) return false;
  const std::size_t n = vertices_.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2& a = vertices_[i];
    const Vec2& b = vertices_[j];
    if (on_segment(a, b, p)) return true;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside;
}

bool Polygon::contains_strictly(const Vec2& p) const {
  if (!bounds_.contains(p)) return false;
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    if (on_segment(vertices_[i], edge_end(i), p)) return false;
  }
  return contains(p);
}

double Polygon::distance_to_boundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    best = std::min(best, distance_to_segment(p, vertices_[i], edge_end(i)));
  }
  return best;
}

}  // namespace aloft
