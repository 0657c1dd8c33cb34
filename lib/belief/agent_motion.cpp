#include "aloft/belief/agent_motion.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

void require_rate(const AgentSpec& agent, const char* field, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument("agent '" + agent.id + "': " + field + " = " +
                                std::to_string(value) + " must be a finite number >= 0");
  }
}

}  // namespace

void AgentMotion::predict(ParticleSet& particles, double dt_s, Rng& rng) const {
  if (kind == MotionKind::road) {
    road.predict(particles.link, particles.distance_m, particles.speed_mps, particles.direction,
                 dt_s, rng);
    particles.refresh_road_positions(*road.roads);
  } else {
    free.predict(particles.x, particles.y, particles.vx, particles.vy, dt_s, rng);
  }
}

AgentMotion make_agent_motion(const AgentSpec& agent, const Mission& mission,
                              const std::vector<Polygon>* no_fly) {
  require_rate(agent, "max_speed", agent.max_speed_mps);
  require_rate(agent, "accel_sigma", agent.accel_sigma);
  AgentMotion motion;
  motion.kind = agent.motion;
  motion.free.max_speed_mps = agent.max_speed_mps;
  motion.free.accel_sigma = agent.accel_sigma;
  motion.free.bounds = mission.bounds;
  motion.free.no_fly = no_fly;
  motion.road.max_speed_mps = agent.max_speed_mps;
  motion.road.accel_sigma = agent.accel_sigma;
  motion.road.roads = &mission.roads;
  if (agent.motion == MotionKind::road && mission.roads.empty()) {
    throw std::invalid_argument("agent '" + agent.id +
                                "' moves on the roads but the mission has no road links");
  }
  return motion;
}

}  // namespace aloft
