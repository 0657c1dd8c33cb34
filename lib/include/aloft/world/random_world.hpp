// The random world family of the paper's experiments (§7, MODEL.md §1, §10): 2 dangers, 1 OT,
// 2 finish areas, 4–8 obstacles, a road network of 6–12 nodes. One seed, one world; every world
// is valid (passes validate_scenario), its start is free and every finish area is reachable.
// Pure functions of their arguments, no shared state: any thread may call them.
#pragma once

#include "aloft/geometry/vec2.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <vector>

namespace aloft {

// The knobs of the family; the defaults are the paper's (MODEL.md §1, §10). Sizes are bounding-box
// sides: an obstacle "10–40 m across" has both sides of its bounding box in [10, 40] m.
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
// world on any machine). Invalid draws are redrawn a bounded number of times; throws
// std::invalid_argument when `options` are inconsistent (naming the field), and
// std::runtime_error if no valid world was found (only possible with options far from the
// defaults).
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
// (≈ 0.3 ms for a default random world). Throws std::invalid_argument on bad options or bounds.
std::vector<bool> reachable_finish_areas(const Mission& mission,
                                         const ReachabilityOptions& options = {});

// Outside every no_fly obstacle of `obstacles` and at least clearance_m from each one's boundary.
bool has_flight_clearance(const std::vector<Obstacle>& obstacles, const Vec2& p,
                          double clearance_m);

}  // namespace aloft
