#include "aloft/geometry/polygon.hpp"

#include "aloft/geometry/segment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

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

std::string edge_pair(const char* what, std::size_t i, std::size_t j) {
  return std::string(what) + ": edges " + std::to_string(i) + " and " + std::to_string(j);
}

// Adjacent edges (far_first, shared) and (shared, far_second) fold back when they run along the
// same line on the same side of the shared vertex; a straight angle (opposite sides) is fine.
bool folds_back(const Vec2& far_first, const Vec2& shared, const Vec2& far_second) {
  return orientation(far_first, shared, far_second) == 0.0 &&
         (far_first - shared).dot(far_second - shared) > 0.0;
}

std::optional<std::string> check_edges(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    if (folds_back(a, b, v[(i + 2) % n]))
      return edge_pair("adjacent edges fold back over each other", i, (i + 1) % n);
    // Edges i and j (j > i) that are not neighbours must not share any point.
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (segments_touch(a, b, v[j], v[(j + 1) % n]))
        return edge_pair("the polygon intersects itself", i, j);
    }
  }
  return std::nullopt;
}

enum class Location { outside, boundary, inside };

// Crossing-number test with the boundary detected first, in one pass over the edges.
Location locate(const std::vector<Vec2>& v, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, n = v.size(), j = n - 1; i < n; j = i++) {
    const Vec2& a = v[i];
    const Vec2& b = v[j];
    if (on_segment(a, b, p)) return Location::boundary;
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x_cross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < x_cross) inside = !inside;
    }
  }
  return inside ? Location::inside : Location::outside;
}

// Closed triangle abc (counter-clockwise) contains p.
bool triangle_contains(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& p) {
  return orientation(a, b, p) >= 0.0 && orientation(b, c, p) >= 0.0 && orientation(c, a, p) >= 0.0;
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
  // Edges before area, so a symmetric bow-tie (signed area 0) is reported as what it is.
  if (auto problem = check_edges(v)) return problem;
  if (signed_area(v) == 0.0) return "the polygon has zero area";
  return std::nullopt;
}

bool Polygon::contains(const Vec2& p) const {
  return bounds_.contains(p) && locate(vertices_, p) != Location::outside;
}

bool Polygon::contains_strictly(const Vec2& p) const {
  return bounds_.contains(p) && locate(vertices_, p) == Location::inside;
}

double Polygon::distance_to_boundary(const Vec2& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0, n = vertices_.size(); i < n; ++i) {
    best = std::min(best, distance_point_to_segment(p, vertices_[i], edge_end(i)));
  }
  return best;
}

double Polygon::distance(const Vec2& p) const {
  return contains(p) ? 0.0 : distance_to_boundary(p);
}

std::vector<std::array<std::size_t, 3>> Polygon::triangulate() const {
  const std::size_t n = vertices_.size();
  if (n < 3) throw std::invalid_argument("triangulate: a polygon needs at least 3 vertices");
  std::vector<std::size_t> ring(n);
  std::iota(ring.begin(), ring.end(), std::size_t{0});
  std::vector<std::array<std::size_t, 3>> triangles;
  triangles.reserve(n - 2);
  const auto& v = vertices_;

  // An ear: a convex corner whose closed triangle holds no other remaining vertex, so cutting it
  // off leaves a simple polygon.
  const auto is_ear = [&](std::size_t k) {
    const std::size_t m = ring.size();
    const std::size_t prev = ring[(k + m - 1) % m], cur = ring[k], next = ring[(k + 1) % m];
    if (orientation(v[prev], v[cur], v[next]) <= 0.0) return false;
    for (std::size_t other : ring) {
      if (other == prev || other == cur || other == next) continue;
      if (triangle_contains(v[prev], v[cur], v[next], v[other])) return false;
    }
    return true;
  };

  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    std::size_t cut = m;
    for (std::size_t k = 0; k < m && cut == m; ++k) {
      if (is_ear(k)) cut = k;
    }
    if (cut < m) {
      triangles.push_back({ring[(cut + m - 1) % m], ring[cut], ring[(cut + 1) % m]});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(cut));
      continue;
    }
    // No ear: a remaining straight-angle vertex lies on the edge joining its neighbours, so it can
    // go without changing the region.
    for (std::size_t k = 0; k < m && cut == m; ++k) {
      if (orientation(v[ring[(k + m - 1) % m]], v[ring[k]], v[ring[(k + 1) % m]]) == 0.0) cut = k;
    }
    if (cut == m)
      throw std::invalid_argument("triangulate: no ear found; the polygon is not simple");
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(cut));
  }
  if (orientation(v[ring[0]], v[ring[1]], v[ring[2]]) > 0.0)
    triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

}  // namespace aloft
