// Belief benchmarks: one estimator tick (predict, weigh, resample where degenerate) for the three
// agents of a random world of the paper's family, and systematic resampling alone. Items are
// particle updates, so items_per_second reads as particle updates per second.
#include "aloft/belief/estimator.hpp"
#include "aloft/belief/observation_update.hpp"
#include "aloft/belief/particle_filter.hpp"
#include "aloft/core/random.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace aloft {
namespace {

constexpr int kWorlds = 8;
constexpr int kFramesPerWorld = 600;  // 60 s of 10 Hz ticks, replayed cyclically
constexpr double kTick_s = 0.1;

struct Frame {
  Camera camera;
  std::vector<std::optional<Vec2>> detections;
};

// A world, its estimator and a minute of sensor frames: the camera flies a 50 m circle about the
// world's centre at the vehicle's speed while turning at 1 rad/s, and detections are drawn by the
// shared observation model from the agents' true starting positions.
struct World {
  Scenario scenario;
  std::unique_ptr<Estimator> estimator;
  std::vector<Frame> frames;
};

std::vector<World> make_worlds(std::size_t particles) {
  std::vector<World> worlds(kWorlds);
  Rng rng(2024);
  FilterOptions options;
  options.particles = particles;
  for (int w = 0; w < kWorlds; ++w) {
    World& world = worlds[w];
    world.scenario = make_random_world(static_cast<std::uint64_t>(100 + w));
    const Mission& mission = world.scenario.mission;
    world.estimator = std::make_unique<Estimator>(mission, rng, options);
    const ObservationModel& model = world.estimator->observation_model();
    const SightBlockers& blockers = world.estimator->sight_blockers();
    const Vec2 centre = mission.bounds.center();
    const double angular_rate = mission.vehicle.speed_mps / 50.0;
    for (int k = 0; k < kFramesPerWorld; ++k) {
      const double t = k * kTick_s;
      const Vec2 position =
          centre + 50.0 * Vec2(std::cos(angular_rate * t), std::sin(angular_rate * t));
      Frame frame{
          Camera(position, 1.0 * t, mission.vehicle.camera_fov_rad, mission.vehicle.camera_range_m),
          {}};
      for (const AgentTruth& truth : world.scenario.truth) {
        frame.detections.push_back(model.draw(frame.camera, blockers, truth.position, rng));
      }
      world.frames.push_back(std::move(frame));
    }
  }
  return worlds;
}

void BM_FilterStep(benchmark::State& state) {
  const auto particles = static_cast<std::size_t>(state.range(0));
  std::vector<World> worlds = make_worlds(particles);
  Rng rng(7);
  std::size_t updates = 0, tick = 0;
  for (auto _ : state) {
    World& world = worlds[tick % kWorlds];
    const Frame& frame = world.frames[(tick / kWorlds) % kFramesPerWorld];
    world.estimator->tick(kTick_s, frame.camera, frame.detections, rng);
    updates += particles * world.estimator->agent_count();
    ++tick;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
  std::uint64_t resamples = 0, ticks = 0;
  for (const World& world : worlds) {
    resamples += world.estimator->counters().resamples;
    ticks += world.estimator->counters().ticks * world.estimator->agent_count();
  }
  state.counters["resample_fraction"] =
      ticks > 0 ? static_cast<double>(resamples) / static_cast<double>(ticks) : 0.0;
}
BENCHMARK(BM_FilterStep)->Arg(500);

// The two halves of a tick apart, over the same worlds and frames: the shared motion model on all
// agents (range(0) = 0: free agents, 1: road agents), and the observation update.
void BM_Predict(benchmark::State& state) {
  const MotionKind kind = state.range(0) == 0 ? MotionKind::free : MotionKind::road;
  std::vector<World> worlds = make_worlds(500);
  std::vector<ParticleSet> sets;
  std::vector<AgentMotion> motions;
  for (const World& world : worlds) {
    for (std::size_t a = 0; a < world.estimator->agent_count(); ++a) {
      const ParticleFilter& filter = world.estimator->filter(a);
      if (filter.particles().motion != kind) continue;
      sets.push_back(filter.particles());
      motions.push_back(make_agent_motion(filter.agent(), world.scenario.mission, nullptr));
    }
  }
  // Free motion must see the obstacles: rebuild those models over each world's no_fly polygons.
  std::vector<std::vector<Polygon>> no_fly(worlds.size());
  std::size_t next = 0;
  for (std::size_t w = 0; w < worlds.size(); ++w) {
    for (const Obstacle& obstacle : worlds[w].scenario.mission.obstacles) {
      if (obstacle.no_fly) no_fly[w].push_back(obstacle.polygon);
    }
    for (std::size_t a = 0; a < worlds[w].estimator->agent_count(); ++a) {
      if (worlds[w].estimator->filter(a).particles().motion != kind) continue;
      motions[next++].free.no_fly = &no_fly[w];
    }
  }
  Rng rng(11);
  std::size_t updates = 0, k = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % sets.size();
    motions[i].predict(sets[i], kTick_s, rng);
    updates += sets[i].size();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
}
BENCHMARK(BM_Predict)->Arg(0)->Arg(1);

// range(0) = 0: the filters' culled update (weigh_culled); 1: the shared ObservationModel::weigh,
// which tests visibility for every particle. Same particles (the worlds' priors), same frames.
void BM_Weigh(benchmark::State& state) {
  const bool shared = state.range(0) == 1;
  std::vector<World> worlds = make_worlds(500);
  std::vector<double> weights(500);
  std::size_t updates = 0, k = 0;
  for (auto _ : state) {
    World& world = worlds[k % kWorlds];
    const Frame& frame = world.frames[(k / kWorlds) % kFramesPerWorld];
    ++k;
    const ObservationModel& model = world.estimator->observation_model();
    for (std::size_t a = 0; a < world.estimator->agent_count(); ++a) {
      const ParticleSet& set = world.estimator->filter(a).particles();
      std::fill(weights.begin(), weights.end(), 1.0);
      if (shared) {
        model.weigh(frame.camera, world.estimator->sight_blockers(), set.x, set.y,
                    frame.detections[a], weights);
      } else {
        weigh_culled(model, frame.camera, world.estimator->sight_blockers(), set.x, set.y,
                     frame.detections[a], weights);
      }
      benchmark::DoNotOptimize(weights.data());
      updates += set.size();
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
}
BENCHMARK(BM_Weigh)->Arg(0)->Arg(1);

// The hand-off to other threads: one immutable copy of 3 × 500 particles with their moments.
void BM_Snapshot(benchmark::State& state) {
  std::vector<World> worlds = make_worlds(500);
  std::size_t copied = 0, k = 0;
  for (auto _ : state) {
    const World& world = worlds[k++ % kWorlds];
    const std::shared_ptr<const BeliefSnapshot> snapshot = world.estimator->snapshot();
    benchmark::DoNotOptimize(snapshot.get());
    copied += 500 * world.estimator->agent_count();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(copied));
}
BENCHMARK(BM_Snapshot);

void BM_Resample(benchmark::State& state) {
  AgentSpec agent;
  agent.id = "bench";
  agent.prior = {{100.0, 100.0}, 15.0};
  Mission mission;
  const AgentMotion motion = make_agent_motion(agent, mission, nullptr);
  FilterOptions options;
  options.particles = static_cast<std::size_t>(state.range(0));
  Rng rng(3);
  ParticleFilter filter(agent, motion, options, rng);
  std::size_t updates = 0;
  for (auto _ : state) {
    filter.resample(rng);
    benchmark::ClobberMemory();
    updates += options.particles;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(updates));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_Resample)->RangeMultiplier(8)->Range(512, 32768)->Complexity(benchmark::oN);

}  // namespace
}  // namespace aloft
