// PathPlanner benchmarks over make_random_world's worlds (the paper's family), margin 2 m: the
// roadmap's construction (once per mission) and the queries (28 per replan). Queries are uniform
// free pairs; each iteration plans one pair, cycling through the worlds, so the figures average
// over layouts. The argument n sets the corner step to π/n (PathPlannerOptions), to show the
// trade-off behind the default n = 8 (22.5°).
#include "bench_worlds.hpp"

#include "aloft/planning/path_planner.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <numbers>

namespace aloft::bench {
namespace {

constexpr int kWorlds = 16;
constexpr std::size_t kPairsPerWorld = 256;
constexpr double kMargin_m = 2.0;

PathPlannerOptions options_for(const benchmark::State& state) {
  return {std::numbers::pi / static_cast<double>(state.range(0))};
}

std::vector<Mission> missions() {
  std::vector<Mission> all;
  for (int w = 0; w < kWorlds; ++w)
    all.push_back(make_random_world(1000 + static_cast<std::uint64_t>(w)).mission);
  return all;
}

// Uniform points of the world that the planner calls free, in pairs.
std::vector<Vec2> free_pairs(const PathPlanner& planner, Rng& rng) {
  std::vector<Vec2> points;
  while (points.size() < 2 * kPairsPerWorld) {
    for (const Vec2& p : random_points(rng, 64)) {
      if (planner.is_free(p) && points.size() < 2 * kPairsPerWorld) points.push_back(p);
    }
  }
  return points;
}

void BM_PathPlannerBuild(benchmark::State& state) {
  const std::vector<Mission> worlds = missions();
  const PathPlannerOptions options = options_for(state);
  std::size_t w = 0;
  double nodes = 0.0, edges = 0.0;
  for (auto _ : state) {
    const PathPlanner planner(worlds[w], kMargin_m, options);
    const PathPlannerStatistics statistics = planner.statistics();
    nodes += statistics.roadmap_nodes;
    edges += statistics.roadmap_edges;
    w = (w + 1) % worlds.size();
  }
  const double builds = static_cast<double>(state.iterations());
  state.counters["nodes"] = nodes / builds;
  state.counters["edges"] = edges / builds;
}
BENCHMARK(BM_PathPlannerBuild)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_PathPlannerQuery(benchmark::State& state) {
  const std::vector<Mission> worlds = missions();
  const PathPlannerOptions options = options_for(state);
  std::vector<PathPlanner> planners;
  std::vector<std::vector<Vec2>> pairs;
  Rng rng(2024);
  for (const Mission& mission : worlds) {
    planners.emplace_back(mission, kMargin_m, options);
    pairs.push_back(free_pairs(planners.back(), rng));
  }
  std::size_t w = 0, q = 0, direct = 0, found = 0;
  for (auto _ : state) {
    const auto path = planners[w].plan(pairs[w][2 * q], pairs[w][2 * q + 1]);
    found += path.has_value();
    direct += path && path->waypoints.size() == 2;
    benchmark::DoNotOptimize(path);
    if (++w == planners.size()) {
      w = 0;
      q = (q + 1) % kPairsPerWorld;
    }
  }
  const double queries = static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations());
  state.counters["found"] = static_cast<double>(found) / queries;
  state.counters["straight"] = static_cast<double>(direct) / queries;
}
BENCHMARK(BM_PathPlannerQuery)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace aloft::bench
