#include "aloft/geometry/line_of_sight.hpp"

#include <algorithm>

namespace aloft {
namespace {

// Whether segment ab meets the interior of `polygon`, for the cases with a zero orientation. A
// proper crossing of an edge decides at once; otherwise the segment is cut at every boundary
// contact (an edge end on ab; ab's own ends are cuts already) and the midpoint of each piece is
// tested: between cuts a piece touches no boundary, so it is wholly inside or wholly outside.
bool meets_interior_exact(const Polygon& polygon, const Vec2& a, const Vec2& b) {
  std::vector<double> cuts{0.0, 1.0};
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& c = polygon.vertex(i);
    const Vec2& d = polygon.edge_end(i);
    const double o1 = orientation(a, b, c);
    const double o2 = orientation(a, b, d);
    const double o3 = orientation(c, d, a);
    const double o4 = orientation(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
      return true;
    if (length_sq == 0.0 || o1 != 0.0) continue;
    const double t = (c - a).dot(ab) / length_sq;
    if (t > 0.0 && t < 1.0) cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    if (polygon.contains_strictly(a + mid * ab)) return true;
  }
  return false;
}

}  // namespace

SightBlockers::SightBlockers(std::vector<Polygon> polygons) : polygons_(std::move(polygons)) {
  first_edge_.push_back(0);
  for (const Polygon& polygon : polygons_) {
    const Box& box = polygon.bounds();
    bounds_.push_back({box.min.x(), box.min.y(), box.max.x(), box.max.y()});
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i <= n; ++i) {
      const Vec2& c = polygon.vertex(i % n);
      x_.push_back(c.x());
      y_.push_back(c.y());
      if (i == n) break;
      const Vec2& d = polygon.edge_end(i);
      // Same rounding as orientation(c, d, p), so both paths see the same signs.
      dx_.push_back(d.x() - c.x());
      dy_.push_back(d.y() - c.y());
    }
    first_edge_.push_back(dx_.size());
  }
}

// One pass over polygon k's edges with no data-dependent branch, so the compiler can keep it in
// registers: o1, o2 are the sides of the edge's ends against line ab, o3, o4 the sides of a and b
// against the edge's line. Proper crossings, exact zeros and the crossing number of a (a ray
// from a towards +x) are accumulated as flags.
SightBlockers::Verdict SightBlockers::scan(std::size_t k, const Vec2& a, const Vec2& b) const {
  const double ax = a.x(), ay = a.y(), bx = b.x(), by = b.y();
  const double abx = bx - ax, aby = by - ay;
  const std::size_t begin = first_edge_[k], end = first_edge_[k + 1];
  const double* x = x_.data() + k;  // vertex i + k is the start of edge i
  const double* y = y_.data() + k;
  bool proper = false, zero = false, parity = false;
  for (std::size_t i = begin; i < end; ++i) {
    const double cx = x[i], cy = y[i], dx = x[i + 1], dy = y[i + 1];
    const double ex = dx_[i], ey = dy_[i];
    const double o1 = abx * (cy - ay) - aby * (cx - ax);
    const double o2 = abx * (dy - ay) - aby * (dx - ax);
    const double o3 = ex * (ay - cy) - ey * (ax - cx);
    const double o4 = ex * (by - cy) - ey * (bx - cx);
    // Products of orientations of metre-scale coordinates cannot underflow to zero.
    proper |= (o1 * o2 < 0.0) & (o3 * o4 < 0.0);
    zero |= (o1 == 0.0) | (o2 == 0.0) | (o3 == 0.0) | (o4 == 0.0);
    parity ^= ((cy > ay) != (dy > ay)) & ((o3 > 0.0) == (ey > 0.0));
  }
  if (proper) return Verdict::blocked;
  if (zero) return Verdict::degenerate;
  // No contact with the boundary at all: ab is wholly inside or wholly outside, as a is.
  return parity ? Verdict::blocked : Verdict::outside;
}

bool SightBlockers::clear(const Vec2& a, const Vec2& b) const {
  const double min_x = std::min(a.x(), b.x()), max_x = std::max(a.x(), b.x());
  const double min_y = std::min(a.y(), b.y()), max_y = std::max(a.y(), b.y());
  for (std::size_t k = 0, count = bounds_.size(); k < count; ++k) {
    const Bounds& box = bounds_[k];
    if (max_x < box.min_x || min_x > box.max_x || max_y < box.min_y || min_y > box.max_y) continue;
    switch (scan(k, a, b)) {
      case Verdict::outside: break;
      case Verdict::blocked: return false;
      case Verdict::degenerate:
        if (meets_interior_exact(polygons_[k], a, b)) return false;
        break;
    }
  }
  return true;
}

}  // namespace aloft
