#include "aloft/planning/planning_context.hpp"

namespace aloft {
PlanningContext::PlanningContext(const Mission& mission, const PlannerParameters& parameters)
    : mission_(mission),
      no_fly_(no_fly_polygons(mission_)),
      sight_(sight_blocking_polygons(mission_)),
      observation_(mission_.sensor),
      path_planner_(mission_, parameters.safety_margin_m) {
  motions_.reserve(mission_.agents.size());
  for (const AgentSpec& agent : mission_.agents) {
    motions_.push_back(make_agent_motion(agent, mission_, &no_fly_));
  }
}

}  // namespace aloft
