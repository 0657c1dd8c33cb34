#include "aloft/belief/estimator.hpp"

#include "aloft/belief/agent_motion.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aloft {
Estimator::Context::Context(const Mission& mission_in)
    : mission(mission_in),
      no_fly(no_fly_polygons(mission_in)),
      sight(sight_blocking_polygons(mission_in)),
      observation(mission_in.sensor) {}

Estimator::Estimator(const Mission& mission, Rng& rng, const FilterOptions& options)
    : context_(std::make_shared<const Context>(mission)) {
  filters_.reserve(context_->mission.agents.size());
  for (const AgentSpec& agent : context_->mission.agents) {
    const AgentMotion motion = make_agent_motion(agent, context_->mission, &context_->no_fly);
    filters_.emplace_back(agent, motion, options, rng);
  }
}

void Estimator::check_input(double dt_s, const Camera& camera,
                            std::span<const std::optional<Vec2>> detections) const {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
    std::ostringstream message;
    message << "Estimator::tick: dt_s = " << dt_s << " must be finite and >= 0";
    throw std::invalid_argument(message.str());
  }
  if (!camera.position().allFinite() || !std::isfinite(camera.heading_rad())) {
    std::ostringstream message;
    message << "Estimator::tick: the camera pose (" << camera.position().x() << ", "
            << camera.position().y() << ", heading " << camera.heading_rad()
            << " rad) is not finite";
    throw std::invalid_argument(message.str());
  }
  // Negations, so that NaN fails too.
  if (!(camera.range_m() >= 0.0) || !std::isfinite(camera.range_m()) ||
      !(camera.fov_rad() >= 0.0) || !std::isfinite(camera.fov_rad())) {
    std::ostringstream message;
    message << "Estimator::tick: the camera's range " << camera.range_m() << " m and field of view "
            << camera.fov_rad() << " rad must be finite and >= 0";
    throw std::invalid_argument(message.str());
  }
  if (detections.size() != filters_.size()) {
    std::ostringstream message;
    message << "Estimator::tick: " << detections.size() << " detection slots for "
            << filters_.size() << " agents";
    throw std::invalid_argument(message.str());
  }
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (detections[i] && !detections[i]->allFinite()) {
      std::ostringstream message;
      message << "Estimator::tick: the detection of agent '" << filters_[i].agent().id << "' at ("
              << detections[i]->x() << ", " << detections[i]->y() << ") is not finite";
      throw std::invalid_argument(message.str());
    }
  }
}

void Estimator::tick(double dt_s, const Camera& camera,
                     std::span<const std::optional<Vec2>> detections, Rng& rng) {
  check_input(dt_s, camera, detections);
  for (std::size_t i = 0; i < filters_.size(); ++i) {
    ParticleFilter& filter = filters_[i];
    filter.predict(dt_s, rng);
    if (!filter.update(context_->observation, camera, context_->sight, detections[i])) {
      ++counters_.contradicted_updates;
    }
    if (filter.resample_if_degenerate(rng)) ++counters_.resamples;
  }
  time_s_ += dt_s;
  ++counters_.ticks;
}

std::shared_ptr<const BeliefSnapshot> Estimator::snapshot() const {
  auto snapshot = std::make_shared<BeliefSnapshot>();
  snapshot->time_s = time_s_;
  snapshot->ticks = counters_.ticks;
  snapshot->agents.reserve(filters_.size());
  for (const ParticleFilter& filter : filters_) {
    AgentBelief& belief = snapshot->agents.emplace_back();
    belief.id = filter.agent().id;
    belief.kind = filter.agent().kind;
    belief.particles = filter.particles();
    belief.moments = position_moments(belief.particles);
    belief.effective_sample_size = filter.effective_sample_size();
  }
  return snapshot;
}

}  // namespace aloft
