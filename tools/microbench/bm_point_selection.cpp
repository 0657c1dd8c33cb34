// Point selection benchmarks (docs/model.md §5) on random worlds of the paper's family (2 dangers,
// 1 OT, 2 finish areas) with a belief fresh from each mission's priors: one expected point utility
// at N_pps = 5 particles per agent (the paper's first counted operation, §7.1), and one whole
// select_points at Table 1's n_pg = 7, n_pps = 5.
#include "bench_worlds.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/planning/point_selection.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace aloft {
namespace {

constexpr int kWorlds = 8;
constexpr std::size_t kQueryPoints = 1024;

// A random world, its sight blockers and an N_pps subsample of its estimator's initial belief.
struct BeliefWorld {
  Scenario scenario;
  std::unique_ptr<SightBlockers> sight_blockers;
  std::vector<ParticleSet> particles;
  MissionProgress progress;
};

std::vector<BeliefWorld> make_belief_worlds(std::size_t n_pps) {
  std::vector<BeliefWorld> worlds(kWorlds);
  Rng rng(2024);
  for (int w = 0; w < kWorlds; ++w) {
    BeliefWorld& world = worlds[w];
    world.scenario = make_random_world(static_cast<std::uint64_t>(300 + w));
    const Mission& mission = world.scenario.mission;
    world.sight_blockers = std::make_unique<SightBlockers>(sight_blocking_polygons(mission));
    const Estimator estimator(mission, rng);
    for (const AgentBelief& agent : estimator.snapshot()->agents) {
      world.particles.push_back(subsample(agent.particles, n_pps, rng));
    }
    world.progress.classified.assign(mission.agents.size(), false);
  }
  return worlds;
}

// Uniform query points: the restarts and the climbs of select_points range over the whole world.
void BM_PointUtility(benchmark::State& state) {
  const std::vector<BeliefWorld> worlds = make_belief_worlds(5);
  Rng rng(5);
  const std::vector<Vec2> points = bench::random_points(rng, kQueryPoints);
  std::size_t k = 0;
  for (auto _ : state) {
    const BeliefWorld& world = worlds[k % kWorlds];
    const double utility =
        expected_point_utility(world.scenario.mission, *world.sight_blockers, world.particles,
                               world.progress, points[(k / kWorlds) % kQueryPoints]);
    benchmark::DoNotOptimize(utility);
    ++k;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(k));
}
BENCHMARK(BM_PointUtility);

// One replan's point selection at Table 1 (n_pg = 7, hill_climb_restarts = 10, n_pps = 5) with the
// mission's PathPlanner for free and reachable; the contexts (roadmaps) are built outside the loop.
// Counters: utility evaluations and points per call.
void BM_SelectPoints(benchmark::State& state) {
  const PlannerParameters parameters;
  const std::vector<BeliefWorld> worlds =
      make_belief_worlds(static_cast<std::size_t>(parameters.n_pps));
  std::vector<std::unique_ptr<PlanningContext>> contexts;
  for (const BeliefWorld& world : worlds) {
    contexts.push_back(std::make_unique<PlanningContext>(world.scenario.mission, parameters));
  }
  Rng rng(6);
  std::uint64_t evaluations = 0, points = 0, calls = 0;
  for (auto _ : state) {
    const std::size_t w = calls++ % kWorlds;
    const PointSelectionResult result =
        select_points(*contexts[w], parameters, worlds[w].particles, worlds[w].progress,
                      worlds[w].scenario.mission.vehicle.start, rng);
    evaluations += result.utility_evaluations;
    points += result.points.size();
    benchmark::DoNotOptimize(result.points.data());
  }
  state.counters["evaluations_per_call"] =
      benchmark::Counter(static_cast<double>(evaluations) / static_cast<double>(calls));
  state.counters["points_per_call"] =
      benchmark::Counter(static_cast<double>(points) / static_cast<double>(calls));
  state.SetItemsProcessed(static_cast<std::int64_t>(calls));
}
BENCHMARK(BM_SelectPoints)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace aloft
