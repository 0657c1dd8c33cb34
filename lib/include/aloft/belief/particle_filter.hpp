// ParticleFilter: the SIR particle filter of one external agent (docs/model.md §4). It owns its
// particles and a scratch set for resampling (both sized once, so a tick never allocates) and
// borrows the agent's motion model, whose mission data must outlive it. It owns nothing random:
// every draw comes from the Rng passed to each call. Single-threaded: the estimator's thread drives
// it; other threads read copies (BeliefSnapshot).
//
// A tick is predict → update → resample_if_degenerate, the Estimator's order.
//
// Why regularise: resampling copies the likely particles, and the motion model separates copies
// only by σ_a dt^1.5 ≈ 2 cm a tick, so under a run of detections the cloud collapses onto a few
// distinct points and its covariance underestimates the posterior (in belief_episode_test, with
// 500 particles, the free agent's truth was inside the 2σ region on 71 % of visible ticks; 94 %
// with 8000 particles; 95 % with the kernel and 500). The kernel keeps the
// cloud's mean and covariance in expectation and restores diversity (Liu & West's shrinkage,
// Musso et al.'s regularised particle filter).
#pragma once

#include "aloft/belief/agent_motion.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/world/camera.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/scenario.hpp"

#include <cstddef>
#include <optional>
#include <vector>

namespace aloft {

struct FilterOptions {
  std::size_t particles = 500;  // per agent, the paper's figure
  // Resample when the effective sample size falls below this fraction of the particle count.
  double resample_fraction = 0.5;
  // Free priors: Gaussian draws that land outside the bounds or in a no_fly polygon are redrawn at
  // most this many times; then the particle takes the valid point nearest the prior mean.
  int max_prior_redraws = 32;
  // After each resampling, move the particles by a shrinkage kernel (see `regularise`), so that
  // copies of one particle separate. false gives docs/model.md §4's plain SIR filter.
  bool regularise = true;
};

class ParticleFilter {
 public:
  // Initialised from agent.prior (docs/model.md §4): positions N(mean, σ² I), σ = prior.sigma_m.
  //  - Free agents: invalid draws are redrawn (see FilterOptions). Velocity starts at zero: the
  //    prior says nothing of it, the truth of a scenario starts at rest by default, and the random
  //    walk spreads the velocities by σ_a √t within the first seconds.
  //  - Road agents: each draw is projected onto the roads (project_onto_roads, speed 0); since the
  //    prior gives no heading, the direction is +1 or −1 with probability 1/2 each.
  // Throws std::invalid_argument naming the agent for a non-finite prior, σ < 0, zero particles
  // or a resample fraction outside [0, 1].
  ParticleFilter(const AgentSpec& agent, const AgentMotion& motion, const FilterOptions& options,
                 Rng& rng);

  // A filter over given particles, e.g. a snapshot's subsample that the planner's search carries
  // forward: N is their count (options.particles is ignored) and their weights are renormalised.
  // Throws std::invalid_argument naming the agent when the set is empty, its motion kind differs
  // from the motion model's, or its arrays disagree in length.
  ParticleFilter(const AgentSpec& agent, const AgentMotion& motion, ParticleSet particles,
                 const FilterOptions& options);

  void predict(double dt_s, Rng& rng);
  // Weighs with the tick's detection of this agent (nothing: not detected) and renormalises.
  // Returns false when the observation contradicted every particle (weights reset uniform).
  bool update(const ObservationModel& model, const Camera& camera, const SightBlockers& blockers,
              const std::optional<Vec2>& detection);
  // Systematic resampling when the effective sample size is below resample_fraction · N; returns
  // whether it resampled.
  bool resample_if_degenerate(Rng& rng);
  // Systematic resampling now: one uniform draw, one O(N) pass, weights 1/N afterwards.
  void resample(Rng& rng);
  // The shrinkage kernel on equally weighted particles: with Silverman's bandwidth for 2D,
  // h = N^(−1/6), and a = √(1 − h²), each free particle's position p becomes
  // a p + (1 − a) μ + h L z (μ, L Lᵀ = Σ the cloud's position mean and covariance, z ~ N(0, I)),
  // which keeps μ and Σ in expectation; a move that would leave the bounds or enter a no_fly
  // polygon is not made. A road particle's distance along its link moves by h σ z, σ² = tr(Σ)/2,
  // clamped to the link. Velocities and speeds are kept. No-op for a degenerate Σ.
  void regularise(Rng& rng);

  const ParticleSet& particles() const { return particles_; }
  const AgentSpec& agent() const { return agent_; }
  double effective_sample_size() const { return effective_sample_size_; }

 private:
  void initialise_free(Rng& rng);
  void initialise_road(Rng& rng);
  Vec2 nearest_valid_to_prior_mean() const;

  AgentSpec agent_;
  AgentMotion motion_;
  FilterOptions options_;
  ParticleSet particles_;
  ParticleSet scratch_;                 // resampling target, swapped with particles_
  std::vector<std::size_t> indices_;    // resampling picks
  double effective_sample_size_ = 0.0;  // of the current weights
};

}  // namespace aloft
