#include "aloft/geometry/line_of_sight.hpp"

#include <algorithm>

namespace aloft {
namespace {

bool boxes_overlap(const Box& box, const Vec2& a, const Vec2& b) {
  return std::max(a.x(), b.x()) >= box.min.x() && std::min(a.x(), b.x()) <= box.max.x() &&
         std::max(a.y(), b.y()) >= box.min.y() && std::min(a.y(), b.y()) <= box.max.y();
}

// Whether segment ab meets the interior of `polygon`. A proper crossing of an edge decides at
// once; otherwise the segment is cut at every boundary contact and the midpoint of each piece is
// tested, which settles vertex grazes and collinear runs exactly.
bool meets_interior(const Polygon& polygon, const Vec2& a, const Vec2& b) {
  std::vector<double> cuts{0.0, 1.0};
  const Vec2 ab = b - a;
  for (std::size_t i = 0, n = polygon.size(); i < n; ++i) {
    const Vec2& c = polygon.vertex(i);
    const Vec2& d = polygon.edge_end(i);
    const double o1 = orientation(a, b, c);
    const double o2 = orientation(a, b, d);
    const double o3 = orientation(c, d, a);
    const double o4 = orientation(c, d, b);
    if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
      return true;
    const double length_sq = ab.squaredNorm();
    if (length_sq == 0.0) continue;
    // Contacts that are not proper crossings: an edge end on ab, or an end of ab on the edge.
    for (const Vec2* p : {&c, &d}) {
      if (orientation(a, b, *p) == 0.0) {
        const double t = (*p - a).dot(ab) / length_sq;
        if (t > 0.0 && t < 1.0) cuts.push_back(t);
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    if (polygon.contains_strictly(a + mid * ab)) return true;
  }
  return polygon.contains_strictly(a) || polygon.contains_strictly(b);
}

}  // namespace

SightBlockers::SightBlockers(std::vector<Polygon> polygons) : polygons_(std::move(polygons)) {}

bool SightBlockers::clear(const Vec2& a, const Vec2& b) const {
  for (const Polygon& polygon : polygons_) {
    if (boxes_overlap(polygon.bounds(), a, b) && meets_interior(polygon, a, b)) return false;
  }
  return true;
}

}  // namespace aloft
