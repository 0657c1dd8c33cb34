// The random world family of the paper's experiments (§7, MODEL.md §1, §10): 2 dangers, 1 OT,
// 2 finish areas, 4–8 obstacles, a road network of 6–12 nodes. One seed, one world; every world
// is valid (passes validate_scenario), its start is free and every finish area is reachable.
#pragma once

#include "aloft/world/scenario.hpp"

#include <cstdint>

namespace aloft {

struct RandomWorldOptions {
  int dangers = 2;
  int targets = 1;
  int finish_areas = 2;
  int min_obstacles = 4;
  int max_obstacles = 8;
  int min_road_nodes = 6;
  int max_road_nodes = 12;
};

Scenario make_random_world(std::uint64_t seed, const RandomWorldOptions& options = {});

}  // namespace aloft
