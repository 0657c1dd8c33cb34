#include "aloft/geometry/segment.hpp"

#include <algorithm>
#include <cmath>

namespace aloft {

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return orientation(a, b, p) == 0.0 && p.x() >= std::min(a.x(), b.x()) &&
         p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_cross_properly(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  return ((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0));
}

bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_cross_properly(a, b, c, d)) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

double squared_distance_point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).squaredNorm();
}

// Exact: 0 when the closed segments touch; otherwise the nearest pair involves an endpoint of one
// of them.
double squared_distance_segment_to_segment(const Vec2& a, const Vec2& b, const Vec2& c,
                                           const Vec2& d) {
  if (segments_touch(a, b, c, d)) return 0.0;
  return std::min(
      {squared_distance_point_to_segment(a, c, d), squared_distance_point_to_segment(b, c, d),
       squared_distance_point_to_segment(c, a, b), squared_distance_point_to_segment(d, a, b)});
}

double distance_point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  return std::sqrt(squared_distance_point_to_segment(p, a, b));
}

double distance_segment_to_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  return std::sqrt(squared_distance_segment_to_segment(a, b, c, d));
}

}  // namespace aloft
