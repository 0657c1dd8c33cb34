// Point selection (MODEL.md §5.1): the expected utility of a point over a belief subsample, and
// the choice of N_pg points one at a time by random-restart hill climbing. Pure functions; any
// thread, each call with its own Rng.
#pragma once

#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/planning_context.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace aloft {

// The belief terms of U(p) (MODEL.md §5.1) averaged over the particles: dangers' U_do, unclassified
// targets' U_ot, and the finish-area term U_fa when p is in an area and the agent has not finished.
// `particles` is parallel to mission.agents (each a subsample, equally or unequally weighted: the
// mean is weighted). The diversity penalty is not included: it depends on the points already chosen.
double expected_point_utility(const PlanningContext& context, std::span<const ParticleSet> particles,
                              const MissionProgress& progress, const Vec2& p);

// U_p: the diversity penalty of p against the points already selected, with §5.1's exception (no
// penalty for a point inside a finish area when no selected point is inside one).
double diversity_penalty(const PlanningContext& context, const PlannerParameters& parameters,
                         std::span<const Vec2> selected, const Vec2& p);

struct PointSelectionResult {
  std::vector<Vec2> points;               // at most n_pg; free and reachable from the start
  std::uint64_t utility_evaluations = 0;  // the paper's first counted operation (§7.1)
};

// Chooses parameters.n_pg points, one at a time, each by random-restart hill climbing
// (hill_climb_restarts restarts from random free points) on expected_point_utility +
// diversity_penalty over the neighbourhood of §5.1 (5, 10, 20 m in 8 directions, plus the nearest
// point of the nearest finish area). Only points that the path planner can reach from `start`
// count. Every evaluation of the utility at one point is counted once.
PointSelectionResult select_points(const PlanningContext& context,
                                   const PlannerParameters& parameters,
                                   std::span<const ParticleSet> particles,
                                   const MissionProgress& progress, const Vec2& start, Rng& rng);

}  // namespace aloft
