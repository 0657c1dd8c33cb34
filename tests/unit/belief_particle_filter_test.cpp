// The SIR filter of one agent (lib/belief/particle_filter.*, observation_update.*, agent_motion.*):
// initialisation, the exact observation update of docs/model.md §3, motion, recovery.
#include "aloft/belief/agent_motion.hpp"
#include "aloft/belief/observation_update.hpp"
#include "aloft/belief/particle_filter.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/world/observation_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace aloft {
namespace {

Polygon square(double x0, double y0, double side_m) {
  return Polygon({{x0, y0}, {x0 + side_m, y0}, {x0 + side_m, y0 + side_m}, {x0, y0 + side_m}});
}

AgentSpec free_target(const Vec2& mean, double sigma_m) {
  AgentSpec agent;
  agent.id = "ot1";
  agent.kind = AgentKind::target;
  agent.motion = MotionKind::free;
  agent.max_speed_mps = 2.0;
  agent.prior = {mean, sigma_m};
  return agent;
}

// A + shaped network: centre c (100, 100), arms 80 m long, plus a dead-end spur.
Mission road_mission() {
  Mission mission;
  mission.roads =
      RoadNetwork({"c", "e", "n", "w", "s", "spur"},
                  {{100, 100}, {180, 100}, {100, 180}, {20, 100}, {100, 20}, {190, 190}},
                  {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 5}});
  return mission;
}

void expect_normalised_and_finite(const ParticleSet& set) {
  double total = 0.0;
  for (const double w : set.weight) {
    ASSERT_TRUE(std::isfinite(w));
    ASSERT_GT(w, 0.0);
    total += w;
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST(BeliefParticleFilterInit, FreePriorHasTheRightMomentsAndOnlyValidPositions) {
  // 4000 draws of N(μ, 15²): sd of the mean 15/√4000 = 0.24 m (tolerance 5 sd = 1.2 m); sd of a
  // sample variance 225·√(2/4000) = 5.0 m² (tolerance 25 m²). The obstacle is far from the prior
  // (> 5σ), so truncation does not move these moments.
  Mission mission;
  const std::vector<Polygon> no_fly{square(180.0, 180.0, 15.0)};
  const AgentSpec agent = free_target({80.0, 90.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, &no_fly);
  FilterOptions options;
  options.particles = 4000;
  Rng rng(1);
  const ParticleFilter filter(agent, motion, options, rng);
  const PositionMoments moments = position_moments(filter.particles());
  EXPECT_NEAR(moments.mean.x(), 80.0, 1.2);
  EXPECT_NEAR(moments.mean.y(), 90.0, 1.2);
  EXPECT_NEAR(moments.covariance(0, 0), 225.0, 25.0);
  EXPECT_NEAR(moments.covariance(1, 1), 225.0, 25.0);
  EXPECT_NEAR(moments.covariance(0, 1), 0.0, 25.0);
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    EXPECT_EQ(filter.particles().vx[i], 0.0);
    EXPECT_EQ(filter.particles().vy[i], 0.0);
  }
  EXPECT_EQ(filter.effective_sample_size(), 4000.0);
}

TEST(BeliefParticleFilterInit, FreeDrawsInsideObstaclesOrOutsideBoundsAreRedrawn) {
  // The prior sits on a building's corner near the world's corner: most raw draws are invalid.
  Mission mission;
  const std::vector<Polygon> no_fly{square(0.0, 0.0, 20.0)};
  const AgentSpec agent = free_target({20.0, 20.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, &no_fly);
  Rng rng(2);
  const ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    const Vec2 p(filter.particles().x[i], filter.particles().y[i]);
    EXPECT_TRUE(motion.free.is_valid_position(p)) << p.transpose();
  }
}

TEST(BeliefParticleFilterInit, PriorInsideAnObstacleFallsBackToTheNearestValidPoint) {
  // σ = 0 inside a no_fly square: every redraw fails, so every particle takes the fallback, which
  // is on the first 1 m ring that leaves the square (its centre is 10 m from every side).
  Mission mission;
  const std::vector<Polygon> no_fly{square(90.0, 90.0, 20.0)};
  const AgentSpec agent = free_target({100.0, 100.0}, 0.0);
  const AgentMotion motion = make_agent_motion(agent, mission, &no_fly);
  Rng rng(3);
  const ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  const Vec2 first(filter.particles().x[0], filter.particles().y[0]);
  EXPECT_TRUE(motion.free.is_valid_position(first));
  EXPECT_NEAR((first - Vec2(100.0, 100.0)).norm(), 11.0, 1e-9);
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    EXPECT_EQ(filter.particles().x[i], first.x());
    EXPECT_EQ(filter.particles().y[i], first.y());
  }
}

TEST(BeliefParticleFilterInit, RejectsBadPriorsAndOptionsNamingTheAgent) {
  Mission mission;
  Rng rng(4);
  AgentSpec agent = free_target({50.0, 50.0}, -1.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  try {
    ParticleFilter filter(agent, motion, FilterOptions{}, rng);
    FAIL() << "a negative sigma must be rejected";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("ot1"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("prior.sigma"), std::string::npos) << error.what();
  }
  agent.prior = {{std::nan(""), 3.0}, 15.0};
  EXPECT_THROW(ParticleFilter(agent, motion, FilterOptions{}, rng), std::invalid_argument);
  agent.prior = {{50.0, 50.0}, 15.0};
  FilterOptions none;
  none.particles = 0;
  EXPECT_THROW(ParticleFilter(agent, motion, none, rng), std::invalid_argument);
  AgentSpec road = agent;
  road.motion = MotionKind::road;
  EXPECT_THROW(make_agent_motion(road, mission, nullptr), std::invalid_argument);
}

TEST(BeliefParticleFilterRoad, ParticlesStartAndStayOnLinks) {
  const Mission mission = road_mission();
  AgentSpec agent = free_target({120.0, 110.0}, 15.0);
  agent.motion = MotionKind::road;
  agent.max_speed_mps = 3.0;
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng rng(5);
  ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  const ObservationModel model{SensorSpec{}};
  const Camera camera({100.0, 100.0}, 0.0, 0.5 * std::numbers::pi, 60.0);
  int directions_forward = 0;
  for (int tick = 0; tick <= 600; ++tick) {  // 60 s: many node crossings, the spur's dead end too
    const ParticleSet& set = filter.particles();
    ASSERT_TRUE(set.vx.empty());
    for (std::size_t i = 0; i < set.size(); ++i) {
      ASSERT_GE(set.link[i], 0);
      ASSERT_LT(set.link[i], static_cast<int>(mission.roads.link_count()));
      const double length_m = mission.roads.link(set.link[i]).length_m;
      ASSERT_GE(set.distance_m[i], 0.0);
      ASSERT_LE(set.distance_m[i], length_m);
      ASSERT_TRUE(set.direction[i] == 1 || set.direction[i] == -1);
      ASSERT_GE(set.speed_mps[i], 0.0);
      ASSERT_LE(set.speed_mps[i], 3.0);
      const Vec2 on_link = mission.roads.point_on_link(set.link[i], set.distance_m[i]);
      ASSERT_EQ(set.x[i], on_link.x()) << "cached position stale, tick " << tick;
      ASSERT_EQ(set.y[i], on_link.y());
      if (tick == 0 && set.direction[i] == 1) ++directions_forward;
    }
    filter.predict(0.1, rng);
    filter.update(model, camera, SightBlockers{}, std::nullopt);
    filter.resample_if_degenerate(rng);
  }
  // Directions start ±1 with probability 1/2: Binomial(500, 1/2) has sd 11; tolerance 5 sd.
  EXPECT_NEAR(directions_forward, 250, 56);
}

TEST(BeliefParticleFilterUpdate, NoDetectionScalesInsideByBetaOverGammaExactly) {
  // Before any resampling, with uniform starting weights, a visible particle's weight over an
  // invisible one's is β/γ; one in view but behind a building counts as invisible.
  Mission mission;
  const std::vector<Polygon> buildings{square(118.0, 96.0, 4.0)};
  const SightBlockers blockers(buildings);
  const AgentSpec agent = free_target({110.0, 100.0}, 20.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng rng(6);
  ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  const SensorSpec spec;
  const ObservationModel model(spec);
  const Camera camera({100.0, 100.0}, 0.0, 0.5 * std::numbers::pi, 30.0);
  ASSERT_TRUE(filter.update(model, camera, blockers, std::nullopt));
  const ParticleSet& set = filter.particles();
  double reference_invisible = 0.0;
  int visible = 0, shadowed = 0, out_of_view = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec2 p(set.x[i], set.y[i]);
    if (!camera.visible(p, blockers)) reference_invisible = set.weight[i];
  }
  ASSERT_GT(reference_invisible, 0.0);
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec2 p(set.x[i], set.y[i]);
    const double ratio = set.weight[i] / reference_invisible;
    if (camera.visible(p, blockers)) {
      ++visible;
      EXPECT_NEAR(ratio, spec.beta / spec.gamma, 1e-12);
    } else {
      camera.in_view(p) ? ++shadowed : ++out_of_view;
      EXPECT_NEAR(ratio, 1.0, 1e-12);
    }
  }
  EXPECT_GT(visible, 20);
  EXPECT_GT(shadowed, 0);
  EXPECT_GT(out_of_view, 20);
  expect_normalised_and_finite(set);
}

TEST(BeliefParticleFilterUpdate, CulledWeighingEqualsTheSharedBatchWeighBitForBit) {
  Rng rng(7);
  const std::vector<Polygon> buildings{square(110.0, 95.0, 6.0), square(90.0, 120.0, 10.0)};
  const SightBlockers blockers(buildings);
  const ObservationModel model{SensorSpec{}};
  std::vector<double> x(3000), y(3000);
  for (std::size_t i = 0; i < x.size(); ++i) {
    // Half spread over the camera's reach, half packed near the detections (inside the support).
    const double spread_m = i % 2 == 0 ? 70.0 : 12.0;
    x[i] = 115.0 + rng.uniform(-spread_m, spread_m);
    y[i] = 100.0 + rng.uniform(-spread_m, spread_m);
  }
  for (const Camera& camera :
       {Camera({100.0, 100.0}, 0.3, 1.6, 60.0), Camera::omnidirectional({100.0, 100.0}, 60.0)}) {
    for (const std::optional<Vec2>& detection :
         {std::optional<Vec2>{}, std::optional<Vec2>{Vec2(115.0, 100.0)},
          std::optional<Vec2>{Vec2(125.0, 103.0)}, std::optional<Vec2>{Vec2(400.0, 400.0)}}) {
      std::vector<double> fast(x.size(), 1.0), reference(x.size(), 1.0);
      weigh_culled(model, camera, blockers, x, y, detection, fast);
      model.weigh(camera, blockers, x, y, detection, reference);
      for (std::size_t i = 0; i < x.size(); ++i)
        ASSERT_EQ(fast[i], reference[i]) << "particle " << i;
    }
  }
}

TEST(BeliefParticleFilterUpdate, VisibleStaticAgentIsLocatedWithinTwoMetres) {
  // Truth static at (105, 95), omnidirectional camera over the whole prior. One detection's
  // per-axis sd is √(E r²/2) = √15 = 3.9 m (r = 10 m · Beta(2, 2), E r² = 30 m²); ~18 detections
  // in 20 ticks give ≈ 0.9 m per axis, so 2 m is > 2 sd on each axis.
  Mission mission;
  const AgentSpec agent = free_target({100.0, 100.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng filter_rng(8), sensor_rng(9);
  ParticleFilter filter(agent, motion, FilterOptions{}, filter_rng);
  const ObservationModel model{SensorSpec{}};
  const Camera camera = Camera::omnidirectional({100.0, 100.0}, 60.0);
  const Vec2 truth(105.0, 95.0);
  for (int tick = 0; tick < 20; ++tick) {
    filter.predict(0.1, filter_rng);
    filter.update(model, camera, SightBlockers{},
                  model.draw(camera, SightBlockers{}, truth, sensor_rng));
    filter.resample_if_degenerate(filter_rng);
  }
  EXPECT_LT((position_moments(filter.particles()).mean - truth).norm(), 2.0);
  expect_normalised_and_finite(filter.particles());
}

TEST(BeliefParticleFilterPredict, SpreadGrowsWithoutObservations) {
  // Prediction only: trace(Σ) rises by E|Δp|² > 0 each interval, the cross term 2 cov(p, Δp) having
  // sd ≈ 2·15·σ_Δ/√2000 per axis, below E|Δp|² from 5 s on (σ_Δ(5 s) = σ_a 5^1.5/√3 = 3.2 m:
  // E|Δp|² ≈ 21 m² against a cross-term sd of ≈ 3 m²).
  Mission mission;
  const AgentSpec agent = free_target({100.0, 100.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  FilterOptions options;
  options.particles = 2000;
  Rng rng(10);
  ParticleFilter filter(agent, motion, options, rng);
  double previous = position_moments(filter.particles()).covariance.trace();
  for (int interval = 0; interval < 4; ++interval) {
    for (int tick = 0; tick < 50; ++tick) filter.predict(0.1, rng);
    const double trace = position_moments(filter.particles()).covariance.trace();
    EXPECT_GT(trace, previous) << "after " << 5 * (interval + 1) << " s";
    previous = trace;
  }
}

TEST(BeliefParticleFilterUpdate, LostAgentRecoversWithoutNaN) {
  // Every particle starts at (60, 100) (σ = 0); the truth sits at (90, 100), 30 m away, seen by an
  // omnidirectional camera. Until a particle strays within (P_max − ε)/α = 9.9 m of a detection,
  // every particle gets ε (or β): weights stay equal and finite. The velocity walk spreads the
  // particles tens of metres within a minute; those that reach the truth then take the weight, and
  // the estimate is then as good as in the static test (≈ 0.9 m per axis): 3 m is > 3 sd.
  Mission mission;
  const AgentSpec agent = free_target({60.0, 100.0}, 0.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng filter_rng(11), sensor_rng(12);
  ParticleFilter filter(agent, motion, FilterOptions{}, filter_rng);
  const ObservationModel model{SensorSpec{}};
  const Camera camera = Camera::omnidirectional({75.0, 100.0}, 60.0);
  const Vec2 truth(90.0, 100.0);
  const std::optional<Vec2> first = model.draw_visible(truth, sensor_rng);
  ASSERT_TRUE(first.has_value());
  filter.predict(0.1, filter_rng);
  filter.update(model, camera, SightBlockers{}, first);
  EXPECT_NEAR(filter.effective_sample_size(), 500.0, 1e-6) << "all particles equally unlikely";
  for (int tick = 0; tick < 900; ++tick) {
    filter.predict(0.1, filter_rng);
    filter.update(model, camera, SightBlockers{},
                  model.draw(camera, SightBlockers{}, truth, sensor_rng));
    filter.resample_if_degenerate(filter_rng);
    expect_normalised_and_finite(filter.particles());
  }
  const PositionMoments moments = position_moments(filter.particles());
  EXPECT_TRUE(moments.mean.allFinite());
  EXPECT_LT((moments.mean - truth).norm(), 3.0);
}

TEST(BeliefParticleFilterUpdate, ContradictingObservationResetsWeightsUniform) {
  // β = 0: no detection of a belief that is all in view has likelihood 0 everywhere.
  Mission mission;
  mission.sensor.beta = 0.0;
  const AgentSpec agent = free_target({100.0, 100.0}, 1.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng rng(13);
  ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  const ObservationModel model(mission.sensor);
  EXPECT_FALSE(filter.update(model, Camera::omnidirectional({100.0, 100.0}, 60.0), SightBlockers{},
                             std::nullopt));
  for (const double w : filter.particles().weight) EXPECT_EQ(w, 1.0 / 500.0);
  EXPECT_NEAR(filter.effective_sample_size(), 500.0, 1e-9);
}

TEST(BeliefParticleFilterRegularise, KeepsMeanAndCovarianceAndSeparatesCopies) {
  // 2000 particles, σ = 15 m, h = 2000^(−1/6) = 0.28. The mean moves by (1/N) Σ h L z: per-axis
  // sd h σ / √N = 0.094 m (tolerance 5 sd = 0.47 m). The covariance changes by the sample noise of
  // the kernel, sd h² σ² √(2/N) = 0.6 m², and the cross term 2 a h cov(p, L z), sd ≈ 2 h σ² / √N
  // = 2.8 m²: tolerance 15 m² (5 sd).
  Mission mission;
  const AgentSpec agent = free_target({100.0, 100.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  FilterOptions options;
  options.particles = 2000;
  Rng rng(14);
  ParticleFilter filter(agent, motion, options, rng);
  const PositionMoments before = position_moments(filter.particles());
  filter.regularise(rng);
  const PositionMoments after = position_moments(filter.particles());
  EXPECT_NEAR(after.mean.x(), before.mean.x(), 0.47);
  EXPECT_NEAR(after.mean.y(), before.mean.y(), 0.47);
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) EXPECT_NEAR(after.covariance(r, c), before.covariance(r, c), 15.0);
  }
  // Copies made by resampling after a sharp detection all become distinct points.
  const ObservationModel model{SensorSpec{}};
  filter.update(model, Camera::omnidirectional({100.0, 100.0}, 60.0), SightBlockers{},
                Vec2(104.0, 98.0));
  filter.resample(rng);
  std::vector<double> xs = filter.particles().x;
  std::sort(xs.begin(), xs.end());
  const auto distinct_before = std::unique(xs.begin(), xs.end()) - xs.begin();
  EXPECT_LT(distinct_before, 1500) << "the detection should have made copies";
  filter.regularise(rng);
  xs = filter.particles().x;
  std::sort(xs.begin(), xs.end());
  EXPECT_EQ(std::unique(xs.begin(), xs.end()) - xs.begin(), 2000);
}

TEST(BeliefParticleFilterRegularise, FreeParticlesStayValidAndRoadParticlesOnTheirLinks) {
  Mission mission;
  const std::vector<Polygon> no_fly{square(95.0, 95.0, 8.0)};
  const AgentSpec agent = free_target({100.0, 100.0}, 6.0);
  const AgentMotion motion = make_agent_motion(agent, mission, &no_fly);
  Rng rng(15);
  ParticleFilter filter(agent, motion, FilterOptions{}, rng);
  for (int round = 0; round < 20; ++round) filter.regularise(rng);
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    ASSERT_TRUE(motion.free.is_valid_position({filter.particles().x[i], filter.particles().y[i]}));
  }
  const Mission roads = road_mission();
  AgentSpec road_agent = free_target({100.0, 100.0}, 30.0);
  road_agent.motion = MotionKind::road;
  const AgentMotion road_motion = make_agent_motion(road_agent, roads, nullptr);
  ParticleFilter road_filter(road_agent, road_motion, FilterOptions{}, rng);
  const std::vector<int> links_before = road_filter.particles().link;
  const std::vector<double> distances_before = road_filter.particles().distance_m;
  road_filter.regularise(rng);
  const ParticleSet& set = road_filter.particles();
  EXPECT_EQ(set.link, links_before);
  EXPECT_NE(set.distance_m, distances_before);
  for (std::size_t i = 0; i < set.size(); ++i) {
    ASSERT_GE(set.distance_m[i], 0.0);
    ASSERT_LE(set.distance_m[i], roads.roads.link(set.link[i]).length_m);
    const Vec2 on_link = roads.roads.point_on_link(set.link[i], set.distance_m[i]);
    ASSERT_EQ(set.x[i], on_link.x());
    ASSERT_EQ(set.y[i], on_link.y());
  }
}

TEST(BeliefParticleFilterFromParticles, RunsOnASubsampleAndRejectsMismatches) {
  Mission mission;
  const AgentSpec agent = free_target({100.0, 100.0}, 15.0);
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  Rng rng(16);
  const ParticleFilter full(agent, motion, FilterOptions{}, rng);
  ParticleFilter small(agent, motion, subsample(full.particles(), 5, rng), FilterOptions{});
  ASSERT_EQ(small.particles().size(), 5u);
  EXPECT_NEAR(small.effective_sample_size(), 5.0, 1e-12);
  const ObservationModel model{SensorSpec{}};
  for (int tick = 0; tick < 30; ++tick) {
    small.predict(0.1, rng);
    small.update(model, Camera::omnidirectional({100.0, 100.0}, 60.0), SightBlockers{},
                 Vec2(101.0, 99.0));
    small.resample_if_degenerate(rng);
    expect_normalised_and_finite(small.particles());
    ASSERT_EQ(small.particles().size(), 5u);
  }
  ParticleSet road_set = full.particles();
  road_set.motion = MotionKind::road;
  EXPECT_THROW(ParticleFilter(agent, motion, road_set, FilterOptions{}), std::invalid_argument);
  ParticleSet ragged = full.particles();
  ragged.vx.pop_back();
  EXPECT_THROW(ParticleFilter(agent, motion, ragged, FilterOptions{}), std::invalid_argument);
  EXPECT_THROW(ParticleFilter(agent, motion, ParticleSet{}, FilterOptions{}),
               std::invalid_argument);
}

TEST(BeliefNormaliseWeights, FloorsTinyWeightsAndKeepsRatios) {
  std::vector<double> weights{1e-320, 2.0, 6.0};
  const NormalisedWeights normalised = normalise_weights(weights);
  ASSERT_TRUE(normalised.consistent);
  EXPECT_NEAR(normalised.effective_sample_size, 1.0 / (0.25 * 0.25 + 0.75 * 0.75), 1e-12);
  EXPECT_EQ(weights[0], kMinWeight);
  EXPECT_DOUBLE_EQ(weights[1], 0.25);
  EXPECT_DOUBLE_EQ(weights[2], 0.75);
  std::vector<double> broken{std::nan(""), 1.0};
  EXPECT_FALSE(normalise_weights(broken).consistent);
  EXPECT_EQ(broken[0], 0.5);
  EXPECT_EQ(broken[1], 0.5);
}

}  // namespace
}  // namespace aloft
