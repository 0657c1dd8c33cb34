// AgentMotion: the shared motion model of one external agent (world/motion.hpp), chosen by its
// motion kind and applied to a whole ParticleSet. It adds no model of its own: free particles go
// through FreeMotion::predict, road particles through RoadMotion::predict and then get their cached
// plane positions refreshed. A small immutable value that points at mission data (bounds, no_fly
// polygons, roads) it does not own; that data must outlive it. Const; any thread, each with its own
// Rng and its own ParticleSet.
#pragma once

#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/polygon.hpp"
#include "aloft/world/motion.hpp"
#include "aloft/world/scenario.hpp"

#include <vector>

namespace aloft {

struct AgentMotion {
  MotionKind kind = MotionKind::free;
  FreeMotion free;  // used when kind == free; its bounds and no_fly also define valid positions
  RoadMotion road;  // used when kind == road

  // Moves every particle of `particles` (whose motion kind must be `kind`) by dt_s.
  void predict(ParticleSet& particles, double dt_s, Rng& rng) const;
};

// The motion of `agent` in `mission`. `no_fly` holds the mission's no_fly polygons; it and the
// mission's roads must outlive the result. Throws std::invalid_argument naming the agent when a
// road agent has no roads or a speed or σ_a is not a finite non-negative number.
AgentMotion make_agent_motion(const AgentSpec& agent, const Mission& mission,
                              const std::vector<Polygon>* no_fly);

}  // namespace aloft
