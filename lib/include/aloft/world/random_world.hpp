// The random world family of the paper's experiments (paper §7; docs/model.md §1, §10): 2 dangers,
// 1 OT, 2 finish areas, 4–8 obstacles, a road network of 6–12 nodes. One seed, one world; every
// world is valid (passes validate_scenario), its start is free and every finish area is reachable.
// Pure functions of their arguments, no shared state: any thread may call them.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <vector>

namespace aloft {

// The knobs of the family; the defaults are the paper's (docs/model.md §1, §10). Sizes are
// bounding-box sides: an obstacle "10–40 m across" has both sides of its bounding box in
// [10, 40] m.
struct RandomWorldOptions {
  int dangers = 2;
  int targets = 1;
  int finish_areas = 2;
  int min_obstacles = 4;
  int max_obstacles = 8;
  int min_road_nodes = 6;
  int max_road_nodes = 12;

  double world_size_m = 200.0;  // the world is [0, world_size_m]²
  double min_obstacle_size_m = 10.0;
  double max_obstacle_size_m = 40.0;
  double restricted_zone_probability = 0.25;  // the rest are buildings (no_fly + blocks_sight)
  double finish_size_m = 20.0;
  double min_finish_reward = 10.0;
  double max_finish_reward = 40.0;
  double road_agent_probability = 0.5;  // each agent moves on the roads, else freely
  double prior_sigma_m = 15.0;          // priors' means are truth + N(0, σ²) per axis
  double flight_clearance_m = 2.0;      // the start and every flight route keep this from no_fly
};

// Draws the world of `seed` (only from an aloft::Rng seeded with it: the same seed gives the same
// world on any machine), in this order; what the paper leaves open is chosen here:
// - obstacles: rectangles, L, T and U shapes (non-convex) and irregular convex 5–8-gons, at any
//   angle, their bounding boxes ≥ 5 m apart (so corridors stay open); each a building or, with
//   restricted_zone_probability, a restricted zone (no_fly only);
// - finish areas: ≥ 3 m from every obstacle's bounding box, ≥ 10 m from each other, all in one
//   flight component (ReachabilityOptions{1 m, flight_clearance_m});
// - start: in that component, with clearance ≥ flight_clearance_m + 0.76 m (so its own 1 m cell is
//   open) and ≥ 10 m from every finish area (finishing needs a flight);
// - roads: nodes "n1".. ≥ 3 m clear of no_fly and ≥ 20 m apart, joined by a minimum spanning tree
//   that takes links keeping 2 m from every obstacle first, then links through restricted zones
//   or near buildings, then (when no node set of 5 draws avoids it, about 1 world in 2000) through
//   buildings; then 1–3 short extra links that keep 2 m from obstacles, cross no road, pass ≥ 5 m
//   from other nodes and leave their nodes ≥ 25° from existing roads;
// - agents "d1", "d2", "t1": each on the roads (a uniform link, a uniform point on it) or free with
//   road_agent_probability, ≥ 1 m clear of no_fly, at rest; priors are truth + N(0, σ²) per axis
//   clamped into the world; everything else takes docs/model.md's defaults (OTs: v_max = 2 m/s).
// An element that cannot be placed in 200 draws makes the whole world be redrawn (up to 200
// times). About 0.2 ms per world. Throws std::invalid_argument when `options` are inconsistent
// (naming the field), and std::runtime_error if no valid world was found (only possible with
// options far from the defaults).
Scenario make_random_world(std::uint64_t seed, const RandomWorldOptions& options = {});

// Flight reachability on a grid, conservative (a "reachable" answer is always right; a very narrow
// gap may be missed). The bounds are cut into cells of about cell_m; a cell is open when its
// centre lies outside every no_fly polygon at a distance ≥ clearance_m from its boundary. Open
// 4-neighbours are joined: since clearance_m > cell_m / 2, the straight flight between their
// centres keeps ≥ clearance_m − cell_m / 2 > 0 from every no_fly obstacle. The start joins the
// open cells of its 3 × 3 neighbourhood it can fly to in a straight line without touching a no_fly
// polygon. A finish area is reachable when an open cell joined to the start has its centre in it.
struct ReachabilityOptions {
  double cell_m = 1.0;
  double clearance_m = 2.0;  // must exceed cell_m / 2
};

// One flag per finish area of `mission`: can the vehicle fly from mission.vehicle.start into it?
// Cost: one pass over the cells plus, per no_fly polygon, its cells near it times its edges
// (≈ 0.1 ms for a default random world). Throws std::invalid_argument on bad options or bounds.
std::vector<bool> reachable_finish_areas(const Mission& mission,
                                         const ReachabilityOptions& options = {});

// Outside every no_fly obstacle of `obstacles` and at least clearance_m from each one's boundary.
bool has_flight_clearance(const std::vector<Obstacle>& obstacles, const Vec2& p,
                          double clearance_m);

}  // namespace aloft
