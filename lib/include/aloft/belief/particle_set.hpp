// ParticleSet: the weighted particles of one external agent (docs/model.md §2, §4), structure of
// arrays so the motion model and the observation update stream through them. A plain value: whoever
// holds one owns it (a ParticleFilter its live set, a BeliefSnapshot a frozen copy, the planner its
// subsamples). Not synchronised; share it across threads only as const (e.g. inside a snapshot).
//
// Free agents use (x, y, vx, vy). Road agents use (link, distance_m, speed_mps, direction) and keep
// (x, y) as the cached plane position of (link, distance_m), refreshed by whoever moves them, so
// every consumer reads positions the same way for both kinds.
#pragma once

#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/world/road_network.hpp"
#include "aloft/world/scenario.hpp"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aloft {

struct ParticleSet {
  MotionKind motion = MotionKind::free;

  // Plane positions, both kinds.
  std::vector<double> x, y;
  // Free agents only (empty for road agents).
  std::vector<double> vx, vy;
  // Road agents only (empty for free agents).
  std::vector<int> link;
  std::vector<double> distance_m;
  std::vector<double> speed_mps;
  std::vector<std::int8_t> direction;

  // Normalised: non-negative, summing to 1 (up to rounding).
  std::vector<double> weight;

  std::size_t size() const { return weight.size(); }
  bool empty() const { return weight.empty(); }

  // Sizes every array the motion kind uses to n (contents unspecified) and clears the others.
  // Does not shrink capacity, so a set resized to the same n again never allocates.
  void resize(std::size_t n);

  // Particle `from` of `source` (same motion kind) into slot `to` of this set; the weight is not
  // copied (the caller decides it).
  void copy_state(const ParticleSet& source, std::size_t from, std::size_t to);

  // Recomputes (x, y) of road particles from (link, distance_m). No-op for free particles.
  void refresh_road_positions(const RoadNetwork& roads);

  void set_uniform_weights();
};

// Weighted mean and covariance of the particles' plane positions. The covariance is the weighted
// second central moment Σ w_i (p_i − μ)(p_i − μ)ᵀ (weights normalised; no small-sample
// correction, since the weights are not frequencies).
struct PositionMoments {
  Vec2 mean{0.0, 0.0};
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
};
PositionMoments position_moments(const ParticleSet& particles);

// N particles drawn from `particles` by systematic resampling (one uniform from `rng`, then N
// evenly spaced points on the weights' cumulative sum), equally weighted 1/N. The planner's
// N_pfs / N_pps subsamples (docs/model.md §4; paper §7.1): deterministic given the Rng's state, and
// each particle appears floor(N w_i) or ceil(N w_i) times. Requires a non-empty set and n > 0.
ParticleSet subsample(const ParticleSet& particles, std::size_t n, Rng& rng);

}  // namespace aloft
