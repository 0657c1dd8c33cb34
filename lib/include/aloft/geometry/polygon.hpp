// Polygon: a simple polygon (convex or not), stored counter-clockwise, with its bounding box.
// Immutable after construction; validity is checked by `validate`, not by the constructor, so a
// loader can report every problem of a file instead of throwing at the first. Const queries are
// safe from any thread. Predicates use exact zero tests on double orientations: a point counts as
// on the boundary only when its orientation against an edge is exactly zero.
#pragma once

#include "aloft/geometry/vec2.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace aloft {

class Polygon {
 public:
  Polygon() = default;
  // Vertices in either winding; they are stored counter-clockwise. No closing duplicate vertex.
  explicit Polygon(std::vector<Vec2> vertices);

  const std::vector<Vec2>& vertices() const { return vertices_; }
  std::size_t size() const { return vertices_.size(); }
  const Vec2& vertex(std::size_t i) const { return vertices_[i]; }
  // Edge i runs from vertex(i) to vertex((i + 1) % size()).
  const Vec2& edge_end(std::size_t i) const { return vertices_[(i + 1) % vertices_.size()]; }
  const Box& bounds() const { return bounds_; }
  double area() const { return area_; }  // > 0 (counter-clockwise) for a valid polygon

  // Why the polygon is not a valid simple polygon (fewer than 3 vertices, non-finite or repeated
  // vertices, zero area, two edges that touch or cross other than at their shared vertex), or
  // nothing when it is valid.
  static std::optional<std::string> validate(const std::vector<Vec2>& vertices);

  // Point strictly inside (not on the boundary).
  bool contains_strictly(const Vec2& p) const;
  // Point inside or on the boundary.
  bool contains(const Vec2& p) const;
  // Distance from p to the nearest point of the boundary.
  double distance_to_boundary(const Vec2& p) const;
  // Distance from p to the closed polygon: 0 inside or on the boundary.
  double distance(const Vec2& p) const;

  // Ear-clipping triangulation: counter-clockwise triangles of vertex indices whose union is the
  // polygon. Assumes a valid polygon (see `validate`); concave ones are fine. A vertex at a
  // straight angle may be left out of every triangle (it lies on an edge of one). O(n^3) in the
  // worst case, meant for the small polygons of a mission, done once. Throws
  // std::invalid_argument when no ear exists, which only happens for a polygon that is not simple.
  std::vector<std::array<std::size_t, 3>> triangulate() const;

 private:
  std::vector<Vec2> vertices_;
  Box bounds_;
  double area_ = 0.0;
};

}  // namespace aloft
