#include "aloft/world/scenario.hpp"

namespace aloft {
namespace {

std::vector<Polygon> polygons_where(const Mission& mission, bool Obstacle::*flag) {
  std::vector<Polygon> polygons;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.*flag) polygons.push_back(obstacle.polygon);
  }
  return polygons;
}

}  // namespace

std::vector<Polygon> no_fly_polygons(const Mission& mission) {
  return polygons_where(mission, &Obstacle::no_fly);
}

std::vector<Polygon> sight_blocking_polygons(const Mission& mission) {
  return polygons_where(mission, &Obstacle::blocks_sight);
}

}  // namespace aloft
