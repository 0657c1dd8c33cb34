#include "aloft/planning/planning_context.hpp"

namespace aloft {
namespace {

std::vector<Polygon> no_fly_polygons(const Mission& mission) {
  std::vector<Polygon> polygons;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.no_fly) polygons.push_back(obstacle.polygon);
  }
  return polygons;
}

std::vector<Polygon> sight_polygons(const Mission& mission) {
  std::vector<Polygon> polygons;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.blocks_sight) polygons.push_back(obstacle.polygon);
  }
  return polygons;
}

}  // namespace

PlanningContext::PlanningContext(const Mission& mission, const PlannerParameters& parameters)
    : mission_(mission),
      no_fly_(no_fly_polygons(mission_)),
      sight_(sight_polygons(mission_)),
      observation_(mission_.sensor),
      path_planner_(mission_, parameters.safety_margin_m) {
  motions_.reserve(mission_.agents.size());
  for (const AgentSpec& agent : mission_.agents) {
    motions_.push_back(make_agent_motion(agent, mission_, &no_fly_));
  }
}

}  // namespace aloft
