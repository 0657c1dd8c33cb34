// Point selection (docs/model.md §5): the expected utility of a point over a belief subsample, and
// the choice of N_pg points one at a time by random-restart hill climbing. Pure functions; any
// thread, each call with its own Rng.
//
// Each function comes in two forms: one on a PlanningContext (what the planner calls), and one on
// the pieces it reads (mission, sight blockers, a FlightSpace), so that tests and tools can use a
// hand-built world or an exact stand-in for the path planner.
#pragma once

#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

namespace aloft {

// The belief terms of U(p) (docs/model.md §5.1) averaged over the particles: dangers' U_do,
// unclassified targets' U_ot, and the finish-area term U_fa when p is in an area and the agent has
// not finished. `particles` is parallel to mission.agents (each a subsample, equally or unequally
// weighted: the mean is weighted). The diversity penalty is not included: it depends on the points
// already chosen.
//
// Per particle at distance d from p:
// - danger, when its line of sight to p is clear: U_do = −C_max · max(0, 1 − d / C_R). This is
//   docs/model.md's form (§5.1) of the paper's (1): equal to it for C_max ≥ 0, and it attracts
//   towards a followed target (C_max < 0), where (1) as printed is always 0.
// - unclassified target, when d < Cl_R and its line of sight to p is clear:
//   U_ot = R_cl · (1 − d / Cl_R). The paper's (2) does not mention sight; aloft requires it because
//   classification only progresses while the target is visible (docs/model.md §2), so a target
//   behind a building is worth nothing from here.
// - plus R_fa for every finish area containing p (closed box) while progress.finished is false;
//   this term does not depend on the particles.
// Sight is the sight blockers' rule (line_of_sight.hpp), with no camera range or field of view: it
// is the danger that sees the agent, and the search's camera is a circle (§6.1). Sight is tested
// only for particles inside the radius, which the distance check decides on squared distances.
//
// Throws std::invalid_argument (naming the agent) when `particles` or progress.classified is not
// parallel to mission.agents, a set is empty, its arrays disagree in size or its weights do not sum
// to a positive finite number, or p is not finite.
double expected_point_utility(const Mission& mission, const SightBlockers& sight_blockers,
                              std::span<const ParticleSet> particles,
                              const MissionProgress& progress, const Vec2& p);
double expected_point_utility(const PlanningContext& context,
                              std::span<const ParticleSet> particles,
                              const MissionProgress& progress, const Vec2& p);

// U_p: the diversity penalty of p against the points already selected, with §5.1's exception (no
// penalty for a point inside a finish area when no selected point is inside one):
// U_p = −P_div · Σ_i max(0, 1 − |p − p_i| / r_div).
double diversity_penalty(std::span<const FinishArea> finish_areas,
                         const PlannerParameters& parameters, std::span<const Vec2> selected,
                         const Vec2& p);
double diversity_penalty(const PlanningContext& context, const PlannerParameters& parameters,
                         std::span<const Vec2> selected, const Vec2& p);

// Where the vehicle may be planned to, as point selection asks it: the PathPlanner during flight
// (`is_free`, and `plan(from, to)` having an answer), an exact stand-in in tests.
struct FlightSpace {
  std::function<bool(const Vec2&)> is_free;
  std::function<bool(const Vec2& from, const Vec2& to)> is_reachable;
};

struct PointSelectionResult {
  std::vector<Vec2> points;                  // at most n_pg; free and reachable from the start
  std::uint64_t utility_evaluations = 0;     // the paper's first counted operation (§7.1)
  std::uint64_t utility_particle_terms = 0;  // Σ over them of the particles averaged (all agents)
};

// Chooses parameters.n_pg points, one at a time, each by random-restart hill climbing
// (hill_climb_restarts restarts from random free points) on expected_point_utility +
// diversity_penalty over the neighbourhood of §5.1 (5, 10, 20 m in 8 directions, plus the nearest
// point of the nearest finish area). Only points that the path planner can reach from `start`
// count. Every evaluation of the utility at one point is counted once.
//
// The choices the paper leaves open (docs/model.md records them):
// - a restart point is drawn uniformly in the bounds until it is free (at most
//   kMaxFreeDraws draws; a restart that finds none is skipped);
// - a climb is steepest ascent: all free neighbours are evaluated and the best (the first in
//   neighbourhood order on a tie) is taken when it is strictly better than the current point;
//   at most kMaxClimbSteps moves, a guard that a strictly increasing climb never needs in practice;
// - the finish-area neighbour is Box::clamp of p into the nearest area (nearest by |p − clamp|, the
//   first in mission order on a tie), moved kFinishInset_m further inside along each clamped axis
//   (half the side when the area is thinner than two insets), so it is strictly inside and stays so
//   under small path-following error. A point already inside an area has no such neighbour (it
//   would be itself);
// - with parameters.one_point_per_finish_area (aloft's, not the paper's), the objective leaves
//   out the R_fa of every area that already holds a selected point: finishing is worth the same
//   anywhere in an area, so one node stands for it. Without it, in a kilometre world where most
//   of the map is flat, every climb from a flat start takes the finish-area neighbour and all
//   n_pg points end in areas (large-industrial: 7 of 7 in the 140-point area, no target ever
//   classified even with free thought);
// - reachability is the costly check (one path planned), so it is asked only of the climbs' end
//   points: best first, until one is reachable. A round whose end points are all unreachable adds
//   no point, so fewer than n_pg points come back only when that happens (or no free point is
//   found). A start the flight space reaches nothing from gives an empty result; with the
//   PathPlanner that is a start it cannot leave (a start inside the margin leaves it first,
//   path_planner.hpp).
// Deterministic given the Rng. Throws std::invalid_argument for a negative n_pg, fewer than one
// restart, a non-finite start, bounds of no area, or particles/progress that
// expected_point_utility refuses.
inline constexpr int kMaxFreeDraws = 1000;
inline constexpr int kMaxClimbSteps = 200;
inline constexpr double kFinishInset_m = 1.0;

// The finish-area neighbour of p described above, or nothing when p is inside an area or there are
// none.
std::optional<Vec2> finish_area_neighbour(std::span<const FinishArea> finish_areas, const Vec2& p);

PointSelectionResult select_points(const Mission& mission, const SightBlockers& sight_blockers,
                                   const FlightSpace& flight_space,
                                   const PlannerParameters& parameters,
                                   std::span<const ParticleSet> particles,
                                   const MissionProgress& progress, const Vec2& start, Rng& rng);

// The planner's form: free and reachable as the context's PathPlanner says. Defined here, inline,
// so that code using only the pieces above does not need the path planner linked in.
inline PointSelectionResult select_points(const PlanningContext& context,
                                          const PlannerParameters& parameters,
                                          std::span<const ParticleSet> particles,
                                          const MissionProgress& progress, const Vec2& start,
                                          Rng& rng) {
  const PathPlanner& planner = context.path_planner();
  const FlightSpace flight_space{
      [&planner](const Vec2& p) { return planner.is_free(p); },
      [&planner](const Vec2& from, const Vec2& to) { return planner.plan(from, to).has_value(); }};
  return select_points(context.mission(), context.sight_blockers(), flight_space, parameters,
                       particles, progress, start, rng);
}

}  // namespace aloft
