// Checks of positions in arriving messages against the mission's world, shared by the decoders.
#pragma once

#include "aloft/world/scenario.hpp"

#include <cmath>

namespace aloft::bridge {

// A position may lie this far outside the world's bounds (rounding at the edge).
inline constexpr double kWorldTolerance_m = 1e-6;

inline bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

inline bool inside_world(const Vec2& p, const Mission& mission) {
  const Box& b = mission.bounds;
  return p.x() >= b.min.x() - kWorldTolerance_m && p.x() <= b.max.x() + kWorldTolerance_m &&
         p.y() >= b.min.y() - kWorldTolerance_m && p.y() <= b.max.y() + kWorldTolerance_m;
}

}  // namespace aloft::bridge
