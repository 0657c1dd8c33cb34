// Random simple polygons for the geometry tests' cross-checks. Header-only test support.
#pragma once

#include "aloft/core/random.hpp"
#include "aloft/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace aloft::test_support {

// Star-shaped about `center` with strictly increasing vertex angles, hence simple: 3 to
// 3 + extra_vertices − 1 vertices at radii in [0.3, 1] × max_radius_m.
inline Polygon random_star(Rng& rng, const Vec2& center, double max_radius_m, int extra_vertices) {
  const int n = 3 + static_cast<int>(rng.below(static_cast<std::uint64_t>(extra_vertices)));
  std::vector<double> angles;
  for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
  std::sort(angles.begin(), angles.end());
  std::vector<Vec2> vertices;
  for (double angle : angles) {
    const double radius = rng.uniform(0.3 * max_radius_m, max_radius_m);
    vertices.push_back(center + radius * Vec2(std::cos(angle), std::sin(angle)));
  }
  return Polygon(vertices);
}

}  // namespace aloft::test_support
