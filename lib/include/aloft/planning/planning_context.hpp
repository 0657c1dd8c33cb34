// PlanningContext: what planning reads of a mission and never changes during it — the mission,
// its sight blockers, no-fly polygons, observation model, each agent's motion model and the path
// planner's roadmap. Built once per mission (the roadmap is the costly part), then immutable and
// shared by const reference or shared_ptr<const>: any thread may read it.
#pragma once

#include "aloft/belief/agent_motion.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/polygon.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/path_planner.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/scenario.hpp"

#include <memory>
#include <vector>

namespace aloft {

class PlanningContext {
 public:
  // Throws std::invalid_argument (naming what) for a mission the planner cannot use.
  PlanningContext(const Mission& mission, const PlannerParameters& parameters);
  PlanningContext(const PlanningContext&) = delete;
  PlanningContext& operator=(const PlanningContext&) = delete;

  const Mission& mission() const { return mission_; }
  const SightBlockers& sight_blockers() const { return sight_; }
  const std::vector<Polygon>& no_fly() const { return no_fly_; }
  const ObservationModel& observation_model() const { return observation_; }
  const AgentMotion& motion(std::size_t agent) const { return motions_[agent]; }
  const PathPlanner& path_planner() const { return path_planner_; }

 private:
  Mission mission_;
  std::vector<Polygon> no_fly_;
  SightBlockers sight_;
  ObservationModel observation_;
  std::vector<AgentMotion> motions_;  // point into mission_ and no_fly_: the class never moves
  PathPlanner path_planner_;
};

}  // namespace aloft
