// SightBlockers: exact 2D line of sight against the `blocks_sight` obstacles of a world.
// Built once per mission, then immutable; `clear` is const and safe to call from any thread.
//
// Rule (decides touching and collinear cases the same way everywhere): the sight line from a to b
// is blocked exactly when the closed segment ab meets the *interior* of a blocking polygon.
// Grazing a vertex or running along an edge does not block; an endpoint strictly inside a
// polygon does. A zero-length segment is blocked exactly when its point is strictly inside.
//
// "Exact" means exact sign tests on double orientations (the formula of `orientation`), which
// settle every case whose inputs are representable, such as vertices and sight lines on a
// grid. The fast path answers whenever no orientation is exactly zero; a zero sends that polygon
// to a slower path that cuts the segment at its boundary contacts.
#pragma once

#include "aloft/geometry/polygon.hpp"

#include <cstdint>
#include <vector>

namespace aloft {

class SightBlockers {
 public:
  SightBlockers() = default;
  // The polygons should pass Polygon::validate; an invalid one gives unspecified (but memory-safe)
  // answers near its defects.
  explicit SightBlockers(std::vector<Polygon> polygons);

  bool clear(const Vec2& a, const Vec2& b) const;
  const std::vector<Polygon>& polygons() const { return polygons_; }

 private:
  // Polygon k owns edges [first_edge_[k], first_edge_[k + 1]) of the flattened arrays; edge i runs
  // from (x_[i], y_[i]) by (dx_[i], dy_[i]), and x_/y_ repeat each polygon's first vertex after
  // its last, so the end of edge i is vertex i + k + 1.
  struct Bounds {
    double min_x, min_y, max_x, max_y;
  };
  enum class Verdict : std::uint8_t { outside, blocked, degenerate };
  Verdict scan(std::size_t k, const Vec2& a, const Vec2& b) const;

  std::vector<Polygon> polygons_;
  std::vector<Bounds> bounds_;
  std::vector<std::size_t> first_edge_;
  std::vector<double> x_, y_, dx_, dy_;
};

}  // namespace aloft
