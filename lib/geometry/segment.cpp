#include "aloft/geometry/segment.hpp"

#include <algorithm>

namespace aloft {

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return orientation(a, b, p) == 0.0 && p.x() >= std::min(a.x(), b.x()) &&
         p.x() <= std::max(a.x(), b.x()) && p.y() >= std::min(a.y(), b.y()) &&
         p.y() <= std::max(a.y(), b.y());
}

bool segments_touch(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double o1 = orientation(a, b, c);
  const double o2 = orientation(a, b, d);
  const double o3 = orientation(c, d, a);
  const double o4 = orientation(c, d, b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

double distance_point_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double length_sq = ab.squaredNorm();
  const double t = length_sq > 0.0 ? std::clamp((p - a).dot(ab) / length_sq, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double distance_segment_to_segment(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  if (segments_touch(a, b, c, d)) return 0.0;
  return std::min({distance_point_to_segment(a, c, d), distance_point_to_segment(b, c, d),
                   distance_point_to_segment(c, a, b), distance_point_to_segment(d, a, b)});
}

}  // namespace aloft
