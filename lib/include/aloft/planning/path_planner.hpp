// PathPlanner: collision-free shortest paths between any two free points of a mission's world,
// keeping `safety_margin_m` from every no_fly obstacle (MODEL.md §6). Built once per mission (the
// roadmap over the static obstacles), then immutable: `plan` is const and any thread may call it.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/world/scenario.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace aloft {

struct Path {
  std::vector<Vec2> waypoints;  // from the start point to the goal point, both included
  double length_m = 0.0;
};

struct PathPlannerStatistics {
  int roadmap_nodes = 0;
  int roadmap_edges = 0;
};

class PathPlanner {
 public:
  // Throws std::invalid_argument for a negative or non-finite margin.
  PathPlanner(const Mission& mission, double safety_margin_m);
  ~PathPlanner();
  PathPlanner(PathPlanner&&) noexcept;
  PathPlanner& operator=(PathPlanner&&) noexcept;

  // A point the vehicle may be planned to: inside the bounds and at least the margin from every
  // no_fly obstacle.
  bool is_free(const Vec2& p) const;
  // The shortest path from a to b found on the roadmap, every segment at least the margin from
  // every no_fly obstacle and inside the bounds; nothing when a or b is not free or no path exists.
  std::optional<Path> plan(const Vec2& a, const Vec2& b) const;

  double safety_margin_m() const;
  PathPlannerStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aloft
