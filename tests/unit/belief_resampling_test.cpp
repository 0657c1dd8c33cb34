// Effective sample size, systematic resampling and subsampling (lib/belief/resampling.*,
// particle_set.*).
#include "aloft/belief/particle_filter.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/belief/resampling.hpp"
#include "aloft/core/random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace aloft {
namespace {

ParticleSet random_free_set(std::size_t n, Rng& rng) {
  ParticleSet set;
  set.motion = MotionKind::free;
  set.resize(n);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    set.x[i] = rng.uniform(0.0, 100.0);
    set.y[i] = rng.uniform(0.0, 100.0);
    set.vx[i] = static_cast<double>(i);  // tags each particle, to trace copies
    set.vy[i] = -static_cast<double>(i);
    set.weight[i] = rng.uniform() * rng.uniform();  // uneven, like a posterior
    total += set.weight[i];
  }
  for (double& w : set.weight) w /= total;
  return set;
}

TEST(BeliefEffectiveSampleSize, MatchesKishFormula) {
  const std::vector<double> equal(8, 0.125);
  EXPECT_DOUBLE_EQ(effective_sample_size(equal), 8.0);
  const std::vector<double> one_hot{0.0, 1.0, 0.0};
  EXPECT_DOUBLE_EQ(effective_sample_size(one_hot), 1.0);
  const std::vector<double> halves{0.5, 0.25, 0.25};  // 1 / (1/4 + 1/16 + 1/16) = 8/3
  EXPECT_DOUBLE_EQ(effective_sample_size(halves), 8.0 / 3.0);
  const std::vector<double> unnormalised{2.0, 2.0, 0.0, 0.0};  // (4)² / 8 = 2
  EXPECT_DOUBLE_EQ(effective_sample_size(unnormalised), 2.0);
  EXPECT_EQ(effective_sample_size(std::vector<double>{}), 0.0);
  EXPECT_EQ(effective_sample_size(std::vector<double>{0.0, 0.0}), 0.0);
}

TEST(BeliefSystematicIndices, EachParticleFloorOrCeilOfItsShareAndSorted) {
  Rng rng(11);
  const ParticleSet set = random_free_set(500, rng);
  for (const std::size_t m :
       {std::size_t{1}, std::size_t{7}, std::size_t{500}, std::size_t{1999}}) {
    std::vector<std::size_t> picks(m);
    systematic_indices(set.weight, rng.uniform(), picks);
    std::vector<int> counts(set.size(), 0);
    for (std::size_t j = 0; j < m; ++j) {
      ASSERT_LT(picks[j], set.size());
      if (j > 0) {
        ASSERT_LE(picks[j - 1], picks[j]) << "indices must come out sorted (one sweep)";
      }
      ++counts[picks[j]];
    }
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double share = static_cast<double>(m) * set.weight[i];
      // 1e-9 absorbs the rounding of the cumulative sum at interval ends.
      EXPECT_GE(counts[i], std::floor(share - 1e-9)) << "particle " << i << ", M = " << m;
      EXPECT_LE(counts[i], std::ceil(share + 1e-9)) << "particle " << i << ", M = " << m;
    }
  }
}

TEST(BeliefSystematicIndices, ZeroWeightParticlesAreNeverPicked) {
  const std::vector<double> weights{0.0, 0.5, 0.0, 0.0, 0.5, 0.0};
  for (const double u0 : {0.0, 0.3, 0.999999}) {
    std::vector<std::size_t> picks(10);
    systematic_indices(weights, u0, picks);
    for (const std::size_t i : picks) EXPECT_TRUE(i == 1 || i == 4) << "picked " << i;
  }
}

TEST(BeliefResample, WeightedMeanKeptWithinMonteCarloError) {
  // Systematic resampling is unbiased (each count has expectation N w_i). Per axis, the multinomial
  // sd of a resampled mean is σ_mult = sqrt(Σ w (x − μ)² / N) (≈ 15 m / √500 = 0.67 m here), and
  // systematic resampling does no worse; so over 200 resamplings the average error per axis has
  // sd ≤ σ_mult / √200; tolerance 5 of those. Each single resampling stays within 5 σ_mult per
  // axis.
  Rng rng(5);
  AgentSpec agent;
  agent.id = "t";
  agent.prior = {{50.0, 50.0}, 15.0};
  Mission mission;
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  FilterOptions options;
  double bias_x = 0.0, bias_y = 0.0, sigma_sum_x = 0.0, sigma_sum_y = 0.0;
  constexpr int kTrials = 200;
  for (int trial = 0; trial < kTrials; ++trial) {
    ParticleFilter filter(agent, motion, options, rng);
    // Uneven weights through a detection-free update with a camera seeing part of the cloud.
    const ObservationModel model{SensorSpec{}};
    filter.update(model, Camera({50.0, 50.0}, 0.0, 1.5, 20.0), SightBlockers{}, std::nullopt);
    const PositionMoments before = position_moments(filter.particles());
    const double n = static_cast<double>(options.particles);
    const double sigma_x = std::sqrt(before.covariance(0, 0) / n);
    const double sigma_y = std::sqrt(before.covariance(1, 1) / n);
    sigma_sum_x += sigma_x;
    sigma_sum_y += sigma_y;
    filter.resample(rng);
    const PositionMoments after = position_moments(filter.particles());
    EXPECT_NEAR(after.mean.x(), before.mean.x(), 5.0 * sigma_x);
    EXPECT_NEAR(after.mean.y(), before.mean.y(), 5.0 * sigma_y);
    bias_x += after.mean.x() - before.mean.x();
    bias_y += after.mean.y() - before.mean.y();
    for (const double w : filter.particles().weight) ASSERT_EQ(w, 1.0 / 500.0);
    EXPECT_EQ(filter.effective_sample_size(), 500.0);
  }
  const double root_trials = std::sqrt(static_cast<double>(kTrials));
  EXPECT_NEAR(bias_x / kTrials, 0.0, 5.0 * sigma_sum_x / kTrials / root_trials);
  EXPECT_NEAR(bias_y / kTrials, 0.0, 5.0 * sigma_sum_y / kTrials / root_trials);
}

TEST(BeliefSubsample, SizesWeightsAndCopiesAreRight) {
  Rng rng(21);
  const ParticleSet set = random_free_set(500, rng);
  for (const std::size_t n :
       {std::size_t{1}, std::size_t{2}, std::size_t{5}, std::size_t{500}, std::size_t{2000}}) {
    const ParticleSet sample = subsample(set, n, rng);
    ASSERT_EQ(sample.size(), n);
    ASSERT_EQ(sample.x.size(), n);
    ASSERT_EQ(sample.vx.size(), n);
    EXPECT_TRUE(sample.link.empty());
    for (std::size_t j = 0; j < n; ++j) {
      EXPECT_DOUBLE_EQ(sample.weight[j], 1.0 / static_cast<double>(n));
      // The tag says which particle was copied; its position must have come with it.
      const auto source = static_cast<std::size_t>(sample.vx[j]);
      ASSERT_LT(source, set.size());
      EXPECT_EQ(sample.x[j], set.x[source]);
      EXPECT_EQ(sample.y[j], set.y[source]);
      EXPECT_EQ(sample.vy[j], set.vy[source]);
    }
  }
}

TEST(BeliefSubsample, DeterministicGivenTheRng) {
  Rng make(3);
  const ParticleSet set = random_free_set(500, make);
  Rng a(77), b(77), c(78);
  const ParticleSet first = subsample(set, 5, a);
  const ParticleSet again = subsample(set, 5, b);
  const ParticleSet other = subsample(set, 5, c);
  EXPECT_EQ(first.x, again.x);
  EXPECT_EQ(first.y, again.y);
  EXPECT_EQ(first.vx, again.vx);
  // Two different u0 pick different particles unless every one of 5 evenly spaced points stays in
  // the same weight interval, which with 500 uneven weights happens only for nearly equal u0.
  EXPECT_NE(first.vx, other.vx);
}

TEST(BeliefSubsample, RoadStatesAreCopiedWhole) {
  ParticleSet set;
  set.motion = MotionKind::road;
  set.resize(3);
  set.link = {0, 1, 2};
  set.distance_m = {1.0, 2.0, 3.0};
  set.speed_mps = {0.5, 1.5, 2.5};
  set.direction = {1, -1, 1};
  set.x = {10.0, 20.0, 30.0};
  set.y = {-1.0, -2.0, -3.0};
  set.weight = {0.0, 1.0, 0.0};
  Rng rng(1);
  const ParticleSet sample = subsample(set, 4, rng);
  ASSERT_EQ(sample.size(), 4u);
  EXPECT_TRUE(sample.vx.empty());
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(sample.link[j], 1);
    EXPECT_EQ(sample.distance_m[j], 2.0);
    EXPECT_EQ(sample.speed_mps[j], 1.5);
    EXPECT_EQ(sample.direction[j], -1);
    EXPECT_EQ(sample.x[j], 20.0);
    EXPECT_EQ(sample.y[j], -2.0);
  }
}

TEST(BeliefSubsample, RejectsEmptyInputAndZeroSize) {
  Rng rng(1);
  ParticleSet empty;
  EXPECT_THROW(subsample(empty, 3, rng), std::invalid_argument);
  const ParticleSet set = random_free_set(4, rng);
  EXPECT_THROW(subsample(set, 0, rng), std::invalid_argument);
}

}  // namespace
}  // namespace aloft
