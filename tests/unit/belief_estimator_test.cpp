// The Estimator (lib/belief/estimator.*): one tick for all the agents of a mission, input checks,
// determinism and snapshots.
#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>
#include <Eigen/LU>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aloft {
namespace {

Mission two_agent_mission() {
  Mission mission;
  mission.roads =
      RoadNetwork({"a", "b", "c"}, {{0, 100}, {100, 100}, {100, 200}}, {{0, 1}, {1, 2}});
  AgentSpec danger;
  danger.id = "d1";
  danger.kind = AgentKind::danger;
  danger.motion = MotionKind::road;
  danger.prior = {{95.0, 100.0}, 15.0};
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.motion = MotionKind::free;
  target.max_speed_mps = 2.0;
  target.prior = {{140.0, 40.0}, 15.0};
  mission.agents = {danger, target};
  return mission;
}

const Camera kCamera({120.0, 60.0}, -0.5, 0.5 * std::numbers::pi, 60.0);

void expect_same_particles(const ParticleSet& a, const ParticleSet& b) {
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.y, b.y);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.link, b.link);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.speed_mps, b.speed_mps);
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_EQ(a.weight, b.weight);
}

TEST(BeliefEstimator, OneFilterPerAgentOfTheRightKind) {
  Rng rng(1);
  const Estimator estimator(two_agent_mission(), rng);
  ASSERT_EQ(estimator.agent_count(), 2u);
  EXPECT_EQ(estimator.filter(0).particles().motion, MotionKind::road);
  EXPECT_EQ(estimator.filter(1).particles().motion, MotionKind::free);
  EXPECT_EQ(estimator.filter(0).particles().size(), 500u);
  EXPECT_EQ(estimator.filter(1).agent().id, "t1");
}

TEST(BeliefEstimator, NonFiniteDetectionIsRejectedNamingTheAgentAndChangesNothing) {
  Rng rng(2);
  Estimator estimator(two_agent_mission(), rng);
  const auto before = estimator.snapshot();
  const std::vector<std::optional<Vec2>> bad{std::nullopt,
                                             Vec2(std::numeric_limits<double>::quiet_NaN(), 3.0)};
  try {
    estimator.tick(0.1, kCamera, bad, rng);
    FAIL() << "a NaN detection must be rejected";
  } catch (const std::invalid_argument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'t1'"), std::string::npos) << message;
    EXPECT_NE(message.find("not finite"), std::string::npos) << message;
  }
  const std::vector<std::optional<Vec2>> infinite{Vec2(1.0, INFINITY), std::nullopt};
  EXPECT_THROW(estimator.tick(0.1, kCamera, infinite, rng), std::invalid_argument);
  EXPECT_EQ(estimator.counters().ticks, 0u);
  EXPECT_EQ(estimator.time_s(), 0.0);
  for (std::size_t i = 0; i < 2; ++i) {
    expect_same_particles(before->agents[i].particles, estimator.filter(i).particles());
  }
}

TEST(BeliefEstimator, OtherBadInputIsRejected) {
  Rng rng(3);
  Estimator estimator(two_agent_mission(), rng);
  const std::vector<std::optional<Vec2>> none(2);
  const std::vector<std::optional<Vec2>> one(1);
  EXPECT_THROW(estimator.tick(-0.1, kCamera, none, rng), std::invalid_argument);
  EXPECT_THROW(estimator.tick(std::nan(""), kCamera, none, rng), std::invalid_argument);
  EXPECT_THROW(estimator.tick(0.1, kCamera, one, rng), std::invalid_argument);
  EXPECT_THROW(estimator.tick(0.1, Camera({std::nan(""), 0.0}, 0.0, 1.0, 60.0), none, rng),
               std::invalid_argument);
  EXPECT_THROW(estimator.tick(0.1, Camera({1.0, 0.0}, 0.0, 1.0, -5.0), none, rng),
               std::invalid_argument);
  EXPECT_THROW(estimator.tick(0.1, Camera({1.0, 0.0}, 0.0, std::nan(""), 60.0), none, rng),
               std::invalid_argument);
  EXPECT_NO_THROW(estimator.tick(0.0, kCamera, none, rng));
  EXPECT_EQ(estimator.counters().ticks, 1u);
}

TEST(BeliefEstimator, RejectsMissionsItCannotTrack) {
  Rng rng(4);
  Mission no_roads = two_agent_mission();
  no_roads.roads = RoadNetwork();
  EXPECT_THROW(Estimator(no_roads, rng), std::invalid_argument);
  Mission bad_sensor = two_agent_mission();
  bad_sensor.sensor.gamma = 0.05;  // below β
  EXPECT_THROW(Estimator(bad_sensor, rng), std::invalid_argument);
}

TEST(BeliefEstimator, SameSeedsAndInputsGiveTheSameBeliefBitForBit) {
  const Scenario world = make_random_world(31);
  Rng init_a(5), init_b(5), tick_a(6), tick_b(6), sensor(7);
  Estimator a(world.mission, init_a);
  Estimator b(world.mission, init_b);
  const ObservationModel& model = a.observation_model();
  for (int k = 0; k < 100; ++k) {
    const Camera camera(world.mission.vehicle.start, 0.2 * k, world.mission.vehicle.camera_fov_rad,
                        world.mission.vehicle.camera_range_m);
    std::vector<std::optional<Vec2>> detections;
    for (const AgentTruth& truth : world.truth) {
      detections.push_back(model.draw(camera, a.sight_blockers(), truth.position, sensor));
    }
    a.tick(0.1, camera, detections, tick_a);
    b.tick(0.1, camera, detections, tick_b);
  }
  for (std::size_t i = 0; i < a.agent_count(); ++i) {
    expect_same_particles(a.filter(i).particles(), b.filter(i).particles());
  }
  EXPECT_EQ(a.counters().resamples, b.counters().resamples);
  EXPECT_NEAR(a.time_s(), 10.0, 1e-9);
}

TEST(BeliefEstimator, SnapshotIsAFrozenCopyWithItsMoments) {
  Rng rng(8);
  Estimator estimator(two_agent_mission(), rng);
  const std::vector<std::optional<Vec2>> seen{std::nullopt, Vec2(138.0, 42.0)};
  for (int k = 0; k < 5; ++k) estimator.tick(0.1, kCamera, seen, rng);
  const std::shared_ptr<const BeliefSnapshot> snapshot = estimator.snapshot();
  ASSERT_EQ(snapshot->agents.size(), 2u);
  EXPECT_EQ(snapshot->ticks, 5u);
  EXPECT_NEAR(snapshot->time_s, 0.5, 1e-12);
  EXPECT_EQ(snapshot->agents[0].id, "d1");
  EXPECT_EQ(snapshot->agents[0].kind, AgentKind::danger);
  for (std::size_t i = 0; i < 2; ++i) {
    const AgentBelief& belief = snapshot->agents[i];
    expect_same_particles(belief.particles, estimator.filter(i).particles());
    const PositionMoments moments = position_moments(estimator.filter(i).particles());
    EXPECT_EQ(belief.moments.mean, moments.mean);
    EXPECT_EQ(belief.moments.covariance, moments.covariance);
    EXPECT_EQ(belief.effective_sample_size, estimator.filter(i).effective_sample_size());
    // A covariance: symmetric, positive semi-definite.
    EXPECT_EQ(belief.moments.covariance(0, 1), belief.moments.covariance(1, 0));
    EXPECT_GE(belief.moments.covariance.determinant(), 0.0);
  }
  const std::vector<double> frozen = snapshot->agents[1].particles.x;
  estimator.tick(0.1, kCamera, seen, rng);
  EXPECT_EQ(snapshot->agents[1].particles.x, frozen) << "later ticks must not touch a snapshot";
  EXPECT_NE(estimator.filter(1).particles().x, frozen);
}

TEST(BeliefEstimator, MovedEstimatorKeepsWorking) {
  // The filters' models point into the estimator's mission copy; a move must not leave them
  // dangling (ASan would catch it) and must not change the result.
  Rng init_a(9), init_b(9), tick_a(10), tick_b(10);
  Estimator original(two_agent_mission(), init_a);
  Estimator reference(two_agent_mission(), init_b);
  Estimator moved = std::move(original);
  const std::vector<std::optional<Vec2>> seen{Vec2(96.0, 101.0), std::nullopt};
  for (int k = 0; k < 50; ++k) {
    moved.tick(0.1, kCamera, seen, tick_a);
    reference.tick(0.1, kCamera, seen, tick_b);
  }
  for (std::size_t i = 0; i < 2; ++i) {
    expect_same_particles(moved.filter(i).particles(), reference.filter(i).particles());
  }
}

}  // namespace
}  // namespace aloft
