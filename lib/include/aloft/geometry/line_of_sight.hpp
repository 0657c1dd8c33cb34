// SightBlockers: exact 2D line of sight against the `blocks_sight` obstacles of a world.
// Built once per mission, then immutable; `clear` is const and safe to call from any thread.
//
// Rule (decides touching and collinear cases the same way everywhere): the sight line from a to b
// is blocked exactly when the closed segment ab meets the *interior* of a blocking polygon.
// Grazing a vertex or running along an edge does not block; an endpoint strictly inside a
// polygon does.
#pragma once

#include "aloft/geometry/polygon.hpp"

#include <vector>

namespace aloft {

class SightBlockers {
 public:
  SightBlockers() = default;
  explicit SightBlockers(std::vector<Polygon> polygons);

  bool clear(const Vec2& a, const Vec2& b) const;
  const std::vector<Polygon>& polygons() const { return polygons_; }

 private:
  std::vector<Polygon> polygons_;
};

}  // namespace aloft
