#include "aloft/planning/finish_reflex.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace aloft {

Vec2 goal_inside(const Box& area, const Vec2& p, double inset_m) {
  const Vec2 size = area.size();
  const double inset_x = std::min(inset_m, 0.5 * size.x());
  const double inset_y = std::min(inset_m, 0.5 * size.y());
  const Box inner{{area.min.x() + inset_x, area.min.y() + inset_y},
                  {area.max.x() - inset_x, area.max.y() - inset_y}};
  return inner.clamp(p);
}

std::optional<FinishReflex> finish_reflex(const PlanningContext& context, const Vec2& vehicle,
                                          double time_s, double inset_m) {
  const Mission& mission = context.mission();
  std::optional<FinishReflex> best;
  for (const FinishArea& area : mission.finish_areas) {
    if (!area.area.contains(vehicle)) continue;
    if (!best || area.reward > best->value) best = FinishReflex{true, Path{}, area.reward};
  }
  if (best) return best;
  const double time_left_s = mission.duration_s - time_s;
  for (const FinishArea& area : mission.finish_areas) {
    std::optional<Path> path =
        context.path_planner().plan(vehicle, goal_inside(area.area, vehicle, inset_m));
    if (!path) continue;
    const double flight_s = path->length_m / mission.vehicle.speed_mps;
    if (flight_s > time_left_s) continue;
    const double value = area.reward - mission.time_cost_per_s * flight_s;
    if (!best || value > best->value) best = FinishReflex{false, std::move(*path), value};
  }
  return best;
}

}  // namespace aloft
