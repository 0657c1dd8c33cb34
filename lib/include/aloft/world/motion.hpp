// The external agents' motion models of docs/model.md §2, shared by the truth simulator (one state
// per agent) and the particle filters (hundreds of states per agent per tick). Batch, structure of
// arrays: the caller owns the state arrays; a model only borrows them for one `predict` call.
// A model is a small immutable value that points at mission data (bounds, obstacles, roads) it
// does not own; that data must outlive it. `predict` is const and allocation-free; any thread may
// call it concurrently on disjoint states, each with its own Rng.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "aloft/core/random.hpp"
#include "aloft/geometry/polygon.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/world/road_network.hpp"

namespace aloft {

// Free motion: a velocity random walk in the plane, particle = (x, y, vx, vy).
//
// One `predict(dt)` of one state, in this order:
//  1. Velocity: each component gets an independent N(0, σ_a² dt) increment; then, if the speed
//     exceeds v_max, the velocity is scaled back onto the circle |v| = v_max (the direction kept).
//  2. Position: the straight move p → p + v dt, as a billiard ball. The move is cut at the first
//     wall of `bounds` or edge of a `no_fly` polygon that it crosses inwards (into the polygon, out
//     of the bounds); the rest of the move is mirrored across that wall's or edge's line and the
//     velocity reflected across it (v ← v − 2 (v·n) n, so the speed is kept); this repeats for at
//     most kMaxBounces walls per step. Moving along an edge, or crossing it outwards, is no hit.
//  3. Guard: if bounces remain after kMaxBounces, or the end point is outside the bounds or
//     inside (boundary included) a no_fly polygon, the state reverts to its previous position
//     with the (new) velocity reversed. This keeps the invariant below even in corner cases.
// Invariant: a state that starts inside the bounds and outside (not on) every no_fly polygon
// ends so, every step. States that start invalid are the caller's bug and are left as they come.
// Fast path: a move whose end stays strictly inside the bounds and whose bounding box meets no
// no_fly polygon's bounding box skips step 2's search and step 3's test, which cannot change it
// there; the result and the draws are the same as without this shortcut, bit for bit.
struct FreeMotion {
  static constexpr int kMaxBounces = 4;

  double max_speed_mps = 3.0;  // v_max
  double accel_sigma = 0.5;    // σ_a, m/s²
  Box bounds;
  const std::vector<Polygon>* no_fly = nullptr;  // may be null: no obstacles

  // All four spans have the same length; element i is state i.
  void predict(std::span<double> x, std::span<double> y, std::span<double> vx, std::span<double> vy,
               double dt_s, Rng& rng) const;

  // A position that a state may occupy: in the bounds, outside every no_fly polygon.
  bool is_valid_position(const Vec2& p) const;
};

// Road motion: particle = (link, distance along the link from its `from` node, speed, direction),
// direction +1 running from `from` to `to`, −1 back.
//
// One `predict(dt)` of one state, in this order:
//  1. Speed: an N(0, σ_a² dt) increment, then clamped to [0, v_max].
//  2. Move the distance speed·dt along the link in its direction. Reaching the link's end node, the
//     state turns onto a link drawn uniformly among the OTHER links at that node, entering it from
//     that node (direction away from it), and carries on with the leftover distance, across as
//     many nodes as the step needs. At a dead end (no other link) it U-turns on the same link.
//     Each node crossing draws one Rng::below, except at dead ends (none).
//  3. At most kMaxNodeCrossings per step (a guard against zero-length links); the rest of the
//     move is dropped.
// Invariant: 0 ≤ distance ≤ link length and direction ∈ {−1, +1}, given a valid starting state.
struct RoadMotion {
  static constexpr int kMaxNodeCrossings = 64;

  double max_speed_mps = 3.0;          // v_max
  double accel_sigma = 0.5;            // σ_a, m/s²
  const RoadNetwork* roads = nullptr;  // required, non-empty

  void predict(std::span<int> link, std::span<double> distance_m, std::span<double> speed_mps,
               std::span<std::int8_t> direction, double dt_s, Rng& rng) const;

  // Where a road state is in the plane.
  Vec2 position(int link, double distance_m) const {
    return roads->point_on_link(link, distance_m);
  }
};

// A road state for an agent at `position` moving with `velocity` (docs/model.md §4, §2): the
// nearest point of the roads; speed |velocity| clamped to [0, v_max]; direction the one along the
// link closer to the velocity (+1 when the velocity is zero or perpendicular).
struct RoadState {
  int link = 0;
  double distance_m = 0.0;
  double speed_mps = 0.0;
  std::int8_t direction = 1;
};
RoadState project_onto_roads(const RoadNetwork& roads, const Vec2& position, const Vec2& velocity,
                             double max_speed_mps);

}  // namespace aloft
