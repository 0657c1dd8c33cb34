// CollisionWorld: the `no_fly` obstacles as FCL collision objects (polygons extruded into prisms),
// for the path planner and flight checks. Built once per mission, then immutable; the queries are
// const and safe to call from any thread. Point membership is exact 2D; the segment and clearance
// queries go through FCL (one OBBRSS BVH over the walls of all prisms z in [-1, 1], queried at
// z = 0), so they carry FCL's solver tolerance: a segment passing within about 1e-6 m of
// `margin_m` from an obstacle may be decided either way.
#pragma once

#include "aloft/geometry/polygon.hpp"

#include <memory>
#include <vector>

namespace aloft {

class CollisionWorld {
 public:
  CollisionWorld();  // empty: everything is free
  // Throws std::invalid_argument naming the polygon when one fails Polygon::validate.
  explicit CollisionWorld(std::vector<Polygon> no_fly);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  // Outside every no-fly polygon (the boundary counts as inside: not free).
  bool is_free(const Vec2& p) const;
  // Distance from p to the nearest no-fly obstacle; 0 inside one; +infinity when there are none.
  double clearance(const Vec2& p) const;
  // Every point of segment ab lies farther than margin_m from every no-fly obstacle
  // (margin_m = 0: the segment touches no obstacle). Throws std::invalid_argument for a negative
  // or non-finite margin.
  bool is_segment_free(const Vec2& a, const Vec2& b, double margin_m) const;

  const std::vector<Polygon>& polygons() const { return polygons_; }

 private:
  struct Impl;
  std::vector<Polygon> polygons_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aloft
