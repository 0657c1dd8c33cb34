// The control of layering_build_refuses_an_upper_include: a source on aloft_geometry may include
// geometry's headers and core's, the part below it.
#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"

int layering_probe_lower_include() {
  aloft::Rng rng(1);
  const aloft::Vec2 point(1.0, 2.0);
  return static_cast<int>(point.x()) + static_cast<int>(rng() & 1U);
}
