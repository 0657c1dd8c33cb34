// The estimator against the truth simulator (lib/sim): seeded episodes with a scripted camera
// sweep, checking that the belief's 2σ region holds the truth as often as a calibrated filter's.
#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/sim/simulator.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace aloft {
namespace {

constexpr double kTick_s = 0.1;
constexpr double kChiSquare2Dof95 = 5.991;  // P(χ²₂ ≤ 5.991) = 0.95: the Gaussian 2σ region in 2D

// A 200 m world with one building, one free observation target starting at rest, the UAV hovering
// at the centre. The prior is honest: its mean is the truth plus N(0, σ²) per axis, σ = 15 m.
Scenario sweep_scenario(std::uint64_t seed) {
  Rng rng(seed ^ 0xA5A5);
  Scenario scenario;
  scenario.seed = seed;
  Mission& mission = scenario.mission;
  mission.name = "belief-sweep";
  mission.duration_s = 1000.0;
  mission.vehicle.start = {100.0, 100.0};
  mission.obstacles.push_back({Polygon({{120, 120}, {135, 120}, {135, 135}, {120, 135}}), true, true});
  const Vec2 truth(rng.uniform(70.0, 130.0), rng.uniform(55.0, 85.0));
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.motion = MotionKind::free;
  target.max_speed_mps = 2.0;
  target.prior = {truth + 15.0 * Vec2(rng.normal(), rng.normal()), 15.0};
  mission.agents.push_back(target);
  scenario.truth.push_back({truth, Vec2::Zero()});
  return scenario;
}

struct Coverage {
  int visible_ticks = 0;
  int covered_ticks = 0;
};

// One episode of episode_s: the camera turns at 0.5 rad/s (a full sweep every 12.6 s) while the UAV
// hovers; every sensor frame goes to the estimator. A visible tick is one where the truth was
// visible to that frame's camera; it is covered when the truth's squared Mahalanobis distance
// from the belief's mean, under its covariance, is at most the χ²₂ 95 % quantile.
Coverage run_episode(std::uint64_t seed, double episode_s, const FilterOptions& options) {
  Simulator simulator(sweep_scenario(seed));
  Rng estimator_rng(seed + 1000);
  Estimator estimator(simulator.mission(), estimator_rng, options);
  Coverage coverage;
  Command command;
  double last_frame_s = 0.0;
  const auto ticks = static_cast<int>(episode_s / kTick_s + 0.5);
  for (int k = 1; k <= ticks; ++k) {
    command.sequence = static_cast<std::uint64_t>(k);
    command.action = Action::hover;
    command.camera_heading_rad = 0.5 * (k - 1) * kTick_s;
    const StepResult step = simulator.step(kTick_s, command);
    for (const SensorFrame& frame : step.frames) {
      estimator.tick(frame.time_s - last_frame_s, frame.camera, frame.detections, estimator_rng);
      last_frame_s = frame.time_s;
    }
    if (step.frames.empty()) continue;
    const Camera& camera = step.frames.back().camera;
    const Vec2 truth = simulator.agent_position(0);
    if (!camera.visible(truth, simulator.sight_blockers())) continue;
    const PositionMoments moments = position_moments(estimator.filter(0).particles());
    const Vec2 error = truth - moments.mean;
    const double distance_sq = error.dot(moments.covariance.inverse() * error);
    ++coverage.visible_ticks;
    if (distance_sq <= kChiSquare2Dof95) ++coverage.covered_ticks;
  }
  return coverage;
}

TEST(BeliefEpisode, TruthInsideTwoSigmaRegionOnNinetyPercentOfVisibleTicks) {
  // 200 seeds × 30 s at 10 Hz, 500 particles. A calibrated Gaussian posterior would cover 95 %;
  // the bar is 90 % over all visible ticks pooled (≥ 10⁴ of them, so the sampling sd of the pooled
  // fraction, even with ticks correlated over a sweep of ~40, is about 1 %).
  FilterOptions options;
  Coverage total;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Coverage coverage = run_episode(seed, 30.0, options);
    total.visible_ticks += coverage.visible_ticks;
    total.covered_ticks += coverage.covered_ticks;
  }
  ASSERT_GT(total.visible_ticks, 10000);
  const double fraction = static_cast<double>(total.covered_ticks) / total.visible_ticks;
  RecordProperty("coverage", std::to_string(fraction));
  std::printf("visible ticks %d, covered %.4f\n", total.visible_ticks, fraction);
  EXPECT_GE(fraction, 0.90);
}

}  // namespace
}  // namespace aloft
