// The finish reflex: the plan that needs no thought — fly the planned path to the finish area of
// the best R_fa − c_t · (path length / v) that can still be reached in time, or finish at once when
// already inside one. It is the greedy baseline's whole policy (greedy_planner.hpp), in
// lib/planning so that a meta level may take it when thinking cannot pay
// (docs/results.md, "Why the large worlds are still below greedy"). Pure: reads the context;
// any thread.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/path_planner.hpp"
#include "aloft/planning/planning_context.hpp"

#include <optional>

namespace aloft {

struct FinishReflex {
  bool inside = false;  // the vehicle is inside a finish area: finish now (no path)
  Path path;            // otherwise: from the vehicle to the goal, its last waypoint
  double value = 0.0;   // R_fa of the area, less c_t · the flight's time
};

// The point of `area` nearest p, `inset_m` inside it (the middle along an axis thinner than
// 2 inset_m).
Vec2 goal_inside(const Box& area, const Vec2& p, double inset_m);

// The reflex from `vehicle` at mission time `time_s`; goals lie `inset_m` inside their areas (the
// executor's arrival tolerance and a margin, so that arrival is inside). Nothing when no finish
// area is reachable before the mission's end.
std::optional<FinishReflex> finish_reflex(const PlanningContext& context, const Vec2& vehicle,
                                          double time_s, double inset_m);

}  // namespace aloft
