// Greedy camera pointing (docs/model.md §8, paper §6.2): of N candidate headings (every 360°/N),
// the one whose footprint holds the most relevance of the belief's particles. Pure functions on
// borrowed data; they own nothing and any thread may call them.
//
// Relevance of a particle with weight w at distance d from the vehicle, counted for a candidate
// when the particle is in that candidate's view (range V_max, ±fov/2, Camera's closed footprint)
// and the vehicle has line of sight to it:
// - danger:                     w · |C_max| · exp(−d · ln 10 / C_R)   (10 % at C_R)
// - unclassified target (OT):   w · R_cl    · exp(−d · ln 10 / Cl_R)
// - classified target:          0
// |C_max|, not C_max: a followed target (C_max < 0) is something the agent wants to keep in view
// as much as a danger is something it wants to watch, and a negative term would turn the camera
// away from it. Weights are the snapshot's (normalised per agent), so each agent counts with its
// full weight whatever its particle count.
//
// Ties: a compact cluster lies inside many overlapping footprints (a point is seen by the 9
// candidates within ±45°), so the summed relevance alone has a plateau. Candidates within a
// relative 1e-9 of the best are tied; among them the one with the largest centring score
// Σ relevance · cos(angle off the axis) wins (it looks straight at the cluster), and what is still
// tied (again within 1e-9) goes to the lowest index. Deterministic, and with nothing in view at
// all it is index 0.
//
// Cost: each particle's offset, distance and bearing are computed once, its line of sight tested
// once (only when within range), and it is added to the candidates within ±fov/2 of its bearing
// (plus one either side, checked by Camera's own cosine test, so the result is exactly what
// `Camera(vehicle, heading(k), fov, V_max).visible(p)` says).
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/world/scenario.hpp"

#include <vector>

namespace aloft {

struct CameraPointingOptions {
  int candidate_count = 36;  // headings k · 2π / candidate_count, k = 0 … candidate_count − 1
  // ≥ 0: count only this agent's particles, classified or not (classify: the camera on the
  // target). −1: every danger and every unclassified target.
  int only_agent = -1;
};

struct CameraChoice {
  int index = 0;             // candidate index; −1 when the heading is not a candidate (fallback)
  double heading_rad = 0.0;  // counter-clockwise from +x, in [0, 2π)
  double relevance = 0.0;    // summed relevance in view at that heading
};

// Heading of candidate k of n: k · 2π / n.
double candidate_heading_rad(int index, int candidate_count);

// The summed relevance of every candidate heading, for tests and monitors. `classified` is
// parallel to mission.agents (may be empty: nothing classified). Throws std::invalid_argument
// (naming what) for a non-finite vehicle position, a belief or `classified` not parallel to
// mission.agents, a particle set whose arrays disagree in size, a non-positive or non-finite
// C_R / Cl_R of an agent that counts, a camera range or fov that is not positive and finite, a
// candidate count < 1 or an only_agent out of range.
std::vector<double> camera_heading_relevance(const Vec2& vehicle, const BeliefSnapshot& belief,
                                             const Mission& mission,
                                             const std::vector<bool>& classified,
                                             const SightBlockers& blockers,
                                             const CameraPointingOptions& options = {});

// The greedy choice described above. Same errors as camera_heading_relevance.
CameraChoice choose_camera_heading(const Vec2& vehicle, const BeliefSnapshot& belief,
                                   const Mission& mission, const std::vector<bool>& classified,
                                   const SightBlockers& blockers,
                                   const CameraPointingOptions& options = {});

// The camera on one target while classifying it: the candidate maximising that target's relevance
// alone; when none of its particles is visible from any candidate (relevance 0 everywhere, e.g.
// all beyond V_max or behind a building), the bearing of its weighted mean position instead
// (index −1), so the camera is on the target the moment it shows up; `fallback_heading_rad` when
// the mean is the vehicle's own position. Same errors as camera_heading_relevance, plus a target
// out of range.
CameraChoice target_camera_heading(const Vec2& vehicle, const BeliefSnapshot& belief,
                                   const Mission& mission, int target,
                                   const SightBlockers& blockers, double fallback_heading_rad,
                                   int candidate_count = 36);

}  // namespace aloft
