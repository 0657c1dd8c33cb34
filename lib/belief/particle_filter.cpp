#include "aloft/belief/particle_filter.hpp"

#include "aloft/belief/observation_update.hpp"
#include "aloft/belief/resampling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace aloft {
namespace {

[[noreturn]] void reject(const AgentSpec& agent, const std::string& what) {
  throw std::invalid_argument("agent '" + agent.id + "': " + what);
}

void check_options(const AgentSpec& agent, const FilterOptions& options) {
  if (options.particles == 0) reject(agent, "the filter needs at least one particle");
  if (!(options.resample_fraction >= 0.0 && options.resample_fraction <= 1.0)) {
    reject(agent, "resample_fraction = " + std::to_string(options.resample_fraction) +
                      " must lie in [0, 1]");
  }
  if (options.max_prior_redraws < 0) reject(agent, "max_prior_redraws must be >= 0");
}

void check_prior(const AgentSpec& agent) {
  const GaussianPrior& prior = agent.prior;
  if (!prior.mean.allFinite()) reject(agent, "prior.mean is not finite");
  if (!(prior.sigma_m >= 0.0) || !std::isfinite(prior.sigma_m)) {
    reject(agent, "prior.sigma = " + std::to_string(prior.sigma_m) + " must be finite and >= 0");
  }
}

}  // namespace

ParticleFilter::ParticleFilter(const AgentSpec& agent, const AgentMotion& motion,
                               const FilterOptions& options, Rng& rng)
    : agent_(agent), motion_(motion), options_(options) {
  check_options(agent_, options_);
  check_prior(agent_);
  particles_.motion = scratch_.motion = motion_.kind;
  particles_.resize(options_.particles);
  scratch_.resize(options_.particles);
  indices_.resize(options_.particles);
  if (motion_.kind == MotionKind::road) {
    initialise_road(rng);
  } else {
    initialise_free(rng);
  }
  particles_.set_uniform_weights();
  effective_sample_size_ = static_cast<double>(particles_.size());
}

ParticleFilter::ParticleFilter(const AgentSpec& agent, const AgentMotion& motion,
                               ParticleSet particles, const FilterOptions& options)
    : agent_(agent), motion_(motion), options_(options), particles_(std::move(particles)) {
  const std::size_t n = particles_.size();
  options_.particles = n;
  check_options(agent_, options_);
  if (particles_.motion != motion_.kind)
    reject(agent_, "the particles' motion kind is not the model's");
  const bool road = motion_.kind == MotionKind::road;
  const bool consistent =
      particles_.x.size() == n && particles_.y.size() == n &&
      particles_.vx.size() == (road ? 0 : n) && particles_.vy.size() == (road ? 0 : n) &&
      particles_.link.size() == (road ? n : 0) && particles_.distance_m.size() == (road ? n : 0) &&
      particles_.speed_mps.size() == (road ? n : 0) &&
      particles_.direction.size() == (road ? n : 0);
  if (!consistent) reject(agent_, "the particle set's arrays disagree in length");
  scratch_.motion = motion_.kind;
  scratch_.resize(n);
  indices_.resize(n);
  effective_sample_size_ = normalise_weights(particles_.weight).effective_sample_size;
}

void ParticleFilter::initialise_free(Rng& rng) {
  const GaussianPrior& prior = agent_.prior;
  std::optional<Vec2> fallback;  // found only if some particle needs it
  for (std::size_t i = 0, n = particles_.size(); i < n; ++i) {
    Vec2 p = prior.mean;
    bool valid = false;
    for (int attempt = 0; attempt <= options_.max_prior_redraws && !valid; ++attempt) {
      p = prior.mean + prior.sigma_m * Vec2(rng.normal(), rng.normal());
      valid = motion_.free.is_valid_position(p);
    }
    if (!valid) {
      if (!fallback) fallback = nearest_valid_to_prior_mean();
      p = *fallback;
    }
    particles_.x[i] = p.x();
    particles_.y[i] = p.y();
    particles_.vx[i] = 0.0;
    particles_.vy[i] = 0.0;
  }
}

void ParticleFilter::initialise_road(Rng& rng) {
  const GaussianPrior& prior = agent_.prior;
  const RoadNetwork& roads = *motion_.road.roads;
  for (std::size_t i = 0, n = particles_.size(); i < n; ++i) {
    const Vec2 p = prior.mean + prior.sigma_m * Vec2(rng.normal(), rng.normal());
    const RoadState state = project_onto_roads(roads, p, Vec2::Zero(), motion_.road.max_speed_mps);
    particles_.link[i] = state.link;
    particles_.distance_m[i] = state.distance_m;
    particles_.speed_mps[i] = state.speed_mps;
    particles_.direction[i] = rng.bernoulli(0.5) ? std::int8_t{1} : std::int8_t{-1};
  }
  particles_.refresh_road_positions(roads);
}

// Deterministic search outwards from the prior mean (clamped into the bounds): rings 1 m apart,
// 64 bearings each, out to the bounds' diagonal. Only reached when a Gaussian draw failed
// max_prior_redraws + 1 times, i.e. when the prior sits mostly inside an obstacle or off the map.
Vec2 ParticleFilter::nearest_valid_to_prior_mean() const {
  const FreeMotion& free = motion_.free;
  const Vec2 centre = free.bounds.clamp(agent_.prior.mean);
  if (free.is_valid_position(centre)) return centre;
  const double reach_m = free.bounds.size().norm();
  constexpr int kBearings = 64;
  for (double radius_m = 1.0; radius_m <= reach_m; radius_m += 1.0) {
    for (int k = 0; k < kBearings; ++k) {
      const double bearing_rad = 2.0 * std::numbers::pi * k / kBearings;
      const Vec2 p =
          free.bounds.clamp(centre + radius_m * Vec2(std::cos(bearing_rad), std::sin(bearing_rad)));
      if (free.is_valid_position(p)) return p;
    }
  }
  reject(agent_, "no valid position for the prior: the bounds are covered by no_fly obstacles");
}

void ParticleFilter::predict(double dt_s, Rng& rng) { motion_.predict(particles_, dt_s, rng); }

bool ParticleFilter::update(const ObservationModel& model, const Camera& camera,
                            const SightBlockers& blockers, const std::optional<Vec2>& detection) {
  weigh_culled(model, camera, blockers, particles_.x, particles_.y, detection, particles_.weight);
  const NormalisedWeights normalised = normalise_weights(particles_.weight);
  effective_sample_size_ = normalised.effective_sample_size;
  return normalised.consistent;
}

bool ParticleFilter::resample_if_degenerate(Rng& rng) {
  const double threshold = options_.resample_fraction * static_cast<double>(particles_.size());
  if (!(effective_sample_size_ < threshold)) return false;
  resample(rng);
  if (options_.regularise) regularise(rng);
  return true;
}

void ParticleFilter::resample(Rng& rng) {
  systematic_indices(particles_.weight, rng.uniform(), indices_);
  const std::size_t n = particles_.size();
  const std::size_t* pick = indices_.data();
  // One gather per array, so each inner loop streams one source and one destination.
  const auto gather = [n, pick](const auto& from, auto& to) {
    for (std::size_t j = 0; j < n; ++j) to[j] = from[pick[j]];
  };
  gather(particles_.x, scratch_.x);
  gather(particles_.y, scratch_.y);
  if (particles_.motion == MotionKind::road) {
    gather(particles_.link, scratch_.link);
    gather(particles_.distance_m, scratch_.distance_m);
    gather(particles_.speed_mps, scratch_.speed_mps);
    gather(particles_.direction, scratch_.direction);
  } else {
    gather(particles_.vx, scratch_.vx);
    gather(particles_.vy, scratch_.vy);
  }
  std::swap(particles_, scratch_);
  particles_.set_uniform_weights();
  effective_sample_size_ = static_cast<double>(n);
}

}  // namespace aloft

namespace aloft {

void ParticleFilter::regularise(Rng& rng) {
  const std::size_t n = particles_.size();
  if (n < 2) return;
  const PositionMoments moments = position_moments(particles_);
  const Eigen::Matrix2d& covariance = moments.covariance;
  const double bandwidth = std::pow(static_cast<double>(n), -1.0 / 6.0);
  if (motion_.kind == MotionKind::road) {
    const double sigma_m = bandwidth * std::sqrt(0.5 * covariance.trace());
    if (!(sigma_m > 0.0)) return;
    const RoadNetwork& roads = *motion_.road.roads;
    for (std::size_t i = 0; i < n; ++i) {
      const double length_m = roads.link(particles_.link[i]).length_m;
      particles_.distance_m[i] =
          std::clamp(particles_.distance_m[i] + sigma_m * rng.normal(), 0.0, length_m);
    }
    particles_.refresh_road_positions(roads);
    return;
  }
  // Σ = L Lᵀ by hand (2 × 2); a cloud flat in some direction has nothing to spread along it.
  const double l11_sq = covariance(0, 0);
  if (!(l11_sq > 0.0)) return;
  const double l11 = std::sqrt(l11_sq);
  const double l21 = covariance(1, 0) / l11;
  const double l22_sq = covariance(1, 1) - l21 * l21;
  if (!(l22_sq > 0.0)) return;
  const double l22 = std::sqrt(l22_sq);
  const double keep = std::sqrt(1.0 - bandwidth * bandwidth);
  const Vec2 pull = (1.0 - keep) * moments.mean;
  for (std::size_t i = 0; i < n; ++i) {
    const double z1 = rng.normal();
    const double z2 = rng.normal();
    const Vec2 moved(keep * particles_.x[i] + pull.x() + bandwidth * l11 * z1,
                     keep * particles_.y[i] + pull.y() + bandwidth * (l21 * z1 + l22 * z2));
    if (!motion_.free.is_valid_position(moved)) continue;
    particles_.x[i] = moved.x();
    particles_.y[i] = moved.y();
  }
}

}  // namespace aloft
