// The estimator against the truth simulator (lib/sim): seeded episodes with a scripted camera
// sweep, checking that the belief's 95 % regions hold the truth about as often as a calibrated
// filter's would.
#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/sim/simulator.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cstdint>
#include <cstdio>
#include <string>

namespace aloft {
namespace {

constexpr double kTick_s = 0.1;
constexpr double kChiSquare2Dof95 = 5.991;  // P(χ²₂ ≤ 5.991) = 0.95: the Gaussian 2σ region in 2D

// A 200 m world with one building and a road network, the UAV hovering at its centre; a free
// observation target and a road danger, both starting at rest. Priors are honest: the mean is the
// truth plus N(0, σ²) per axis, σ = 15 m.
Scenario sweep_scenario(std::uint64_t seed) {
  Rng rng(seed ^ 0xA5A5);
  Scenario scenario;
  scenario.seed = seed;
  Mission& mission = scenario.mission;
  mission.name = "belief-sweep";
  mission.duration_s = 1000.0;
  mission.vehicle.start = {100.0, 100.0};
  mission.obstacles.push_back(
      {Polygon({{120, 120}, {135, 120}, {135, 135}, {120, 135}}), true, true});
  mission.roads = RoadNetwork({"w", "m", "e", "s", "n"},
                              {{20, 70}, {100, 70}, {180, 70}, {100, 10}, {100, 130}},
                              {{0, 1}, {1, 2}, {1, 3}, {1, 4}});

  const Vec2 target_truth(rng.uniform(70.0, 130.0), rng.uniform(55.0, 85.0));
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.motion = MotionKind::free;
  target.max_speed_mps = 2.0;
  target.prior = {target_truth + 15.0 * Vec2(rng.normal(), rng.normal()), 15.0};
  mission.agents.push_back(target);
  scenario.truth.push_back({target_truth, Vec2::Zero()});

  const Vec2 danger_truth(rng.uniform(60.0, 140.0), 70.0);  // on the east-west road
  AgentSpec danger;
  danger.id = "d1";
  danger.kind = AgentKind::danger;
  danger.motion = MotionKind::road;
  danger.prior = {danger_truth + 15.0 * Vec2(rng.normal(), rng.normal()), 15.0};
  mission.agents.push_back(danger);
  scenario.truth.push_back({danger_truth, Vec2::Zero()});
  return scenario;
}

struct Coverage {
  int visible_ticks = 0;
  int covered_ticks = 0;
  double fraction() const { return static_cast<double>(covered_ticks) / visible_ticks; }
};

// Free agent: the truth's squared Mahalanobis distance from the particles' mean under their
// covariance is at most the χ²₂ 95 % quantile.
bool inside_gaussian_region(const ParticleSet& particles, const Vec2& truth) {
  const PositionMoments moments = position_moments(particles);
  const Vec2 error = truth - moments.mean;
  return error.dot(moments.covariance.inverse() * error) <= kChiSquare2Dof95;
}

// Road agent, whose particles lie on lines (a covariance of rank 1 on one link): the truth is
// inside the smallest disc about the particles' mean holding 95 % of their weight, i.e. the
// weight strictly closer to the mean than the truth is at most 0.95.
bool inside_radial_region(const ParticleSet& particles, const Vec2& truth) {
  const Vec2 mean = position_moments(particles).mean;
  const double truth_sq = (truth - mean).squaredNorm();
  double closer = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if ((Vec2(particles.x[i], particles.y[i]) - mean).squaredNorm() < truth_sq)
      closer += particles.weight[i];
  }
  return closer <= 0.95;
}

// One episode of episode_s: the camera turns at 0.5 rad/s (a full sweep every 12.6 s) while the
// UAV hovers; every sensor frame goes to the estimator. A tick counts for an agent when its truth
// was visible to that frame's camera.
void run_episode(std::uint64_t seed, double episode_s, Coverage& free_agent, Coverage& road_agent) {
  Simulator simulator(sweep_scenario(seed));
  Rng estimator_rng(seed + 1000);
  Estimator estimator(simulator.mission(), estimator_rng);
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
    for (std::size_t agent = 0; agent < 2; ++agent) {
      const Vec2 truth = simulator.agent_position(agent);
      if (!camera.visible(truth, simulator.sight_blockers())) continue;
      const ParticleSet& particles = estimator.filter(agent).particles();
      Coverage& coverage = agent == 0 ? free_agent : road_agent;
      ++coverage.visible_ticks;
      const bool inside = agent == 0 ? inside_gaussian_region(particles, truth)
                                     : inside_radial_region(particles, truth);
      if (inside) ++coverage.covered_ticks;
    }
  }
}

TEST(BeliefEpisode, TruthInsideNinetyFivePercentRegionsOnNinetyPercentOfVisibleTicks) {
  // 200 seeds × 30 s at 10 Hz, 500 particles per agent. A calibrated posterior would cover 95 %;
  // the bar is 90 % of the visible ticks pooled (≥ 10⁴ per agent, so even with ticks correlated
  // over a sweep, ~40 ticks, the pooled fraction's sampling sd is about 1 %).
  Coverage free_agent, road_agent;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) run_episode(seed, 30.0, free_agent, road_agent);
  std::printf(
      "free agent: %d visible ticks, %.4f covered; road agent: %d visible ticks, %.4f covered\n",
      free_agent.visible_ticks, free_agent.fraction(), road_agent.visible_ticks,
      road_agent.fraction());
  RecordProperty("free_coverage", std::to_string(free_agent.fraction()));
  RecordProperty("road_coverage", std::to_string(road_agent.fraction()));
  ASSERT_GT(free_agent.visible_ticks, 10000);
  ASSERT_GT(road_agent.visible_ticks, 10000);
  EXPECT_GE(free_agent.fraction(), 0.90);
  EXPECT_GE(road_agent.fraction(), 0.90);
}

}  // namespace
}  // namespace aloft
