// Built on aloft_geometry, this source includes a planning header: it must not compile, since
// geometry's include path holds only geometry's headers and those below (lib/layers.txt).
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/plan.hpp"

int layering_probe_upper_include() { return 0; }
