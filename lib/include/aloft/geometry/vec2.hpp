// Vec2 and Box: the 2D point and axis-aligned rectangle every part of aloft speaks in (metres).
#pragma once

#include <Eigen/Core>

#include <algorithm>

namespace aloft {

using Vec2 = Eigen::Vector2d;

// z of the cross product (b - a) x (c - a): > 0 when a, b, c turn counter-clockwise.
inline double orientation(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

// Axis-aligned rectangle, closed: points on the border are inside.
struct Box {
  Vec2 min{0.0, 0.0};
  Vec2 max{0.0, 0.0};

  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  bool contains(const Box& other) const { return contains(other.min) && contains(other.max); }
  Vec2 center() const { return 0.5 * (min + max); }
  Vec2 size() const { return max - min; }
  double area() const { return size().x() * size().y(); }
  // The point of the box nearest to p (p itself when inside).
  Vec2 clamp(const Vec2& p) const {
    return {std::clamp(p.x(), min.x(), max.x()), std::clamp(p.y(), min.y(), max.y())};
  }
};

}  // namespace aloft
