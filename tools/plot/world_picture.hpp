// The world picture (the paper's Fig. 1): bounds, obstacles (no-fly and sight-blocking told
// apart), finish areas with their rewards, roads, agents at their prior means with their cost or
// classification radii and prior spread, and the start. Draws onto a Canvas; any thread, one
// canvas each.
#pragma once

#include "canvas.hpp"

#include "aloft/world/scenario.hpp"

#include <vector>

namespace aloft::plot {

// The colours, shared with the tests (which look for them in the pixels).
inline constexpr Rgb kBuilding{0.35, 0.35, 0.38};      // no-fly and sight-blocking
inline constexpr Rgb kNoFlyZone{0.85, 0.25, 0.25};     // no-fly only: outlined and hatched
inline constexpr Rgb kSightBlocker{0.62, 0.48, 0.30};  // sight-blocking only (overflown)
inline constexpr Rgb kFinishArea{0.30, 0.70, 0.35};
inline constexpr Rgb kRoad{0.75, 0.75, 0.75};
inline constexpr Rgb kDanger{0.85, 0.20, 0.15};
inline constexpr Rgb kTarget{0.15, 0.40, 0.85};
inline constexpr Rgb kStart{0.05, 0.05, 0.05};

// The map layers without furniture (other pictures draw on top of them).
void draw_world(Canvas& canvas, const Mission& mission);
// The obstacles alone, to draw again over a layer that must not hide them.
void draw_obstacles(Canvas& canvas, const Mission& mission);
// The legend rows of draw_world's layers.
std::vector<LegendEntry> world_legend();

// `aloft-plot world`: the whole picture, written by canvas.finish().
void world_picture(Canvas& canvas, const Mission& mission);

}  // namespace aloft::plot
