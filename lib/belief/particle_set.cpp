#include "aloft/belief/particle_set.hpp"

#include "aloft/belief/resampling.hpp"

#include <stdexcept>

namespace aloft {

void ParticleSet::resize(std::size_t n) {
  const bool road = motion == MotionKind::road;
  x.resize(n);
  y.resize(n);
  vx.resize(road ? 0 : n);
  vy.resize(road ? 0 : n);
  link.resize(road ? n : 0);
  distance_m.resize(road ? n : 0);
  speed_mps.resize(road ? n : 0);
  direction.resize(road ? n : 0);
  weight.resize(n);
}

void ParticleSet::copy_state(const ParticleSet& source, std::size_t from, std::size_t to) {
  x[to] = source.x[from];
  y[to] = source.y[from];
  if (motion == MotionKind::road) {
    link[to] = source.link[from];
    distance_m[to] = source.distance_m[from];
    speed_mps[to] = source.speed_mps[from];
    direction[to] = source.direction[from];
  } else {
    vx[to] = source.vx[from];
    vy[to] = source.vy[from];
  }
}

void ParticleSet::refresh_road_positions(const RoadNetwork& roads) {
  if (motion != MotionKind::road) return;
  for (std::size_t i = 0, n = size(); i < n; ++i) {
    const Vec2 p = roads.point_on_link(link[i], distance_m[i]);
    x[i] = p.x();
    y[i] = p.y();
  }
}

void ParticleSet::set_uniform_weights() {
  const double share = empty() ? 0.0 : 1.0 / static_cast<double>(size());
  for (double& w : weight) w = share;
}

PositionMoments position_moments(const ParticleSet& particles) {
  PositionMoments moments;
  double total = 0.0, sum_x = 0.0, sum_y = 0.0;
  for (std::size_t i = 0, n = particles.size(); i < n; ++i) {
    const double w = particles.weight[i];
    total += w;
    sum_x += w * particles.x[i];
    sum_y += w * particles.y[i];
  }
  if (!(total > 0.0)) return moments;
  moments.mean = {sum_x / total, sum_y / total};
  // Second pass about the mean: no cancellation between large raw moments.
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (std::size_t i = 0, n = particles.size(); i < n; ++i) {
    const double w = particles.weight[i];
    const double dx = particles.x[i] - moments.mean.x();
    const double dy = particles.y[i] - moments.mean.y();
    xx += w * dx * dx;
    xy += w * dx * dy;
    yy += w * dy * dy;
  }
  moments.covariance << xx / total, xy / total, xy / total, yy / total;
  return moments;
}

ParticleSet subsample(const ParticleSet& particles, std::size_t n, Rng& rng) {
  if (particles.empty()) throw std::invalid_argument("subsample: the particle set is empty");
  if (n == 0) throw std::invalid_argument("subsample: the subsample size must be positive");
  std::vector<std::size_t> picks(n);
  systematic_indices(particles.weight, rng.uniform(), picks);
  ParticleSet result;
  result.motion = particles.motion;
  result.resize(n);
  for (std::size_t j = 0; j < n; ++j) result.copy_state(particles, picks[j], j);
  result.set_uniform_weights();
  return result;
}

}  // namespace aloft
