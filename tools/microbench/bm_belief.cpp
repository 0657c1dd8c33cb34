// Belief benchmarks: one estimator tick (predict, weigh, resample where degenerate) for the three
// agents of a random world of the paper's family, and systematic resampling alone. Items are
// particle updates, so items_per_second reads as particle updates per second.
#include "aloft/belief/estimator.hpp"
#include "aloft/belief/particle_filter.hpp"
#include "aloft/core/random.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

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
      Frame frame{Camera(position, 1.0 * t, mission.vehicle.camera_fov_rad,
                         mission.vehicle.camera_range_m),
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
