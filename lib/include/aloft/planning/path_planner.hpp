// PathPlanner: collision-free shortest paths between any two free points of a mission's world,
// keeping `safety_margin_m` from every no_fly obstacle (docs/model.md §6). Built once per mission
// (the roadmap over the static obstacles), then immutable: `plan` is const, any thread may call it.
//
// The roadmap is a reduced visibility graph of the obstacles inflated by the margin, not the
// paper's PRM: in a 2D polygonal world it gives the shortest paths up to a derived bound instead
// of a sampling-dependent detour: on the same maps a query takes ≈ 5 µs against ≈ 350 µs for a
// query on OMPL's PRM roadmap (12 ms through its solve()), and its paths are within 0.15 % of the
// optimum where PRM's are 2.5 % longer on average (docs/benchmarks-path-planner.md).
// - Nodes: round each convex vertex v of a no_fly polygon, where the exterior angle is θ, the
//   rounded inflation (a circular arc of radius r about v) is replaced by k = ⌈θ / step⌉ straight
//   pieces tangent to the circle of radius r' = margin·(1 + 1e-3) + 0.1 mm; the k corners of that
//   circumscribed chain, at distance r' / cos(θ / 2k) from v, are the nodes (step = π/8 by default:
//   a path wrapping a 90° corner pays at most r'·(2k·tan(θ/2k) − θ) = 4.1 cm for r' = 2 m; one
//   node per corner, on its bisector, made short paths up to 6.6 % longer). Where
//   the inflated outline leaves the world bounds, its crossings with them are nodes too (a path
//   squeezing between an obstacle and the edge of the world bends there). Nodes closer than the
//   margin to another obstacle, or outside the bounds, are dropped. Reflex vertices get no node: a
//   shortest path never bends at one. A gap between two obstacles wider than 2·margin but
//   narrower than about 2·r'/cos(step/2) (4.08 m for a 2 m margin) may be missed where a path
//   must bend inside it.
// - Edges: between two nodes when the line through them is tangent to the inflated outline at both
//   (the only edges a shortest path can use) and the segment is free with the margin, checked with
//   FCL (CollisionWorld::is_segment_free).
// - Query (`plan`): the straight segment a–b when it is free; otherwise a and b are joined to the
//   nodes they see along a tangent line (to every node they see of an obstacle they are within
//   the outline of), and A* (Euclidean heuristic) finds the shortest path. The
//   query's segment checks use exact 2D segment–polygon distances with a bounding-box cull (4–12x
//   faster than FCL here, docs/benchmarks.md), as does `is_free`. Both decide "free" as distance
//   ≥ margin; FCL's answer differs only within about 1e-6 m of the margin.
// - A start inside the margin: a real vehicle strays into it (an autopilot cutting a corner within
//   its acceptance radius, tracking error, wind), and a planner that refused such a start would
//   leave it hovering there for the rest of the mission, every replan offering nothing. So when
//   `a` is not free but lies in the bounds and strictly outside every no_fly polygon, `plan` first
//   leaves the margin by one straight exit segment a → a' and then plans from a' as from any free
//   point. The exit a' is the first free candidate, in this order, whose segment from a never comes
//   nearer to any obstacle than a already is (so it touches none): radii r0 + k·margin/8,
//   k = 0..16, where r0 = margin − d(a) plus the nodes' extra offset (d(a): a's distance to the
//   nearest obstacle; no free point is nearer than margin − d(a)), and at each radius 32
//   directions at 11.25° steps, starting straight away from the nearest obstacle point and
//   alternating counter-clockwise, clockwise. Beside one wall the first candidate is the nearest
//   free point itself. At most 17 × 32 candidates (each an exact point check, and a segment check
//   when free), so the work is bounded: a query from inside the margin takes ≈ 10 µs against
//   5.6 µs from a free start, 16 µs when every candidate fails (aloft-microbench,
//   BM_PathPlannerQueryFromInsideTheMargin*). The exit depends on a alone, not on b. No exit in
//   reach, an `a` inside or on an obstacle, or outside the bounds: nothing, as before. A free `a`
//   is planned exactly as it always was.
// Every path stays inside the world bounds: all its points are, and the bounds are convex.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/world/scenario.hpp"

#include <memory>
#include <numbers>
#include <optional>
#include <vector>

namespace aloft {

struct Path {
  std::vector<Vec2> waypoints;  // from the start point to the goal point, both included
  double length_m = 0.0;
};

struct PathPlannerStatistics {
  int roadmap_nodes = 0;
  int roadmap_edges = 0;  // undirected
};

struct PathPlannerOptions {
  // The largest angle of a convex corner's rounded inflation one straight piece of the roadmap
  // replaces (`step` above). Smaller: shorter paths round corners, more nodes, slower queries.
  double max_corner_step_rad = std::numbers::pi / 8.0;
};

class PathPlanner {
 public:
  // Throws std::invalid_argument for a negative or non-finite margin, bounds that are not a
  // finite box of positive area, an invalid no_fly polygon (naming it) or a corner step outside
  // (0, π].
  PathPlanner(const Mission& mission, double safety_margin_m);
  PathPlanner(const Mission& mission, double safety_margin_m, const PathPlannerOptions& options);
  ~PathPlanner();
  PathPlanner(PathPlanner&&) noexcept;
  PathPlanner& operator=(PathPlanner&&) noexcept;

  // A point the vehicle may be planned to: inside the bounds and at least the margin from every
  // no_fly obstacle.
  bool is_free(const Vec2& p) const;
  // The shortest path from a to b found on the roadmap, every segment at least the margin from
  // every no_fly obstacle and inside the bounds; nothing when b is not free or no path exists.
  // When a is inside the margin (not free, but in the bounds and outside every no_fly polygon), the
  // path is a, then the exit a' described above, then the path from a': only its first segment
  // lies partly inside the margin, and it is never nearer to an obstacle than a is. Nothing when a
  // is otherwise not free or has no exit.
  std::optional<Path> plan(const Vec2& a, const Vec2& b) const;

  double safety_margin_m() const;
  PathPlannerStatistics statistics() const;
  // The roadmap's nodes, for pictures and tests.
  const std::vector<Vec2>& roadmap_nodes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aloft
