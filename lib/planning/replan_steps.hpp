// The steps every replan shares (planner.cpp, compute_aware.cpp): checking its input, drawing the
// subsamples and the problem of a finished episode. Internal to libaloft.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/problem.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <vector>

namespace aloft::replan_steps {

// Stream ids for Rng::split: one engine for point selection, one for the search.
inline constexpr std::uint64_t kSelectionStream = 0x5E1EC7;
inline constexpr std::uint64_t kSearchStream = 0x5EA6C4;

// Throws std::invalid_argument ("replan: …") as replan documents.
void check_input(const Mission& mission, const PlannerParameters& parameters,
                 const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
                 const MissionProgress& progress);

// n particles per agent, drawn by weight (particle_set.hpp's subsample).
std::vector<ParticleSet> subsample_all(const BeliefSnapshot& belief, int n, Rng& rng);

// The problem of the agent's node alone.
Problem lone_node(const Vec2& agent_position);

}  // namespace aloft::replan_steps
