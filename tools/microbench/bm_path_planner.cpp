// PathPlanner benchmarks over make_random_world's worlds (the paper's family), margin 2 m: the
// roadmap's construction (once per mission) and the queries (28 per replan). Queries are uniform
// free pairs; each iteration plans one pair, cycling through the worlds, so the figures average
// over layouts. The argument n sets the corner step to π/n (PathPlannerOptions), to show the
// trade-off behind the default n = 8 (22.5°). Queries from a start inside the margin (a vehicle
// that strayed there) pay for the search of a way out on top; their worst case, a start with none
// in reach, checks every candidate.
#include "bench_worlds.hpp"

#include "aloft/planning/path_planner.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>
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

// Distance from p to the nearest no_fly polygon (0 inside one).
double clearance_m(const Mission& mission, const Vec2& p) {
  double nearest_m = std::numeric_limits<double>::infinity();
  for (const Obstacle& obstacle : mission.obstacles)
    if (obstacle.no_fly) nearest_m = std::min(nearest_m, obstacle.polygon.distance(p));
  return nearest_m;
}

// Pairs of a start inside the margin (not free, outside every obstacle) and a free goal.
std::vector<Vec2> margin_pairs(const Mission& mission, const PathPlanner& planner, Rng& rng) {
  std::vector<Vec2> points;
  while (points.size() < 2 * kPairsPerWorld) {
    for (const Vec2& p : random_points(rng, 64)) {
      if (points.size() == 2 * kPairsPerWorld) break;
      const bool want_start = points.size() % 2 == 0;
      const double clearance = clearance_m(mission, p);
      if (want_start ? clearance > 0.0 && !planner.is_free(p) : planner.is_free(p))
        points.push_back(p);
    }
  }
  return points;
}

void BM_PathPlannerQueryFromInsideTheMargin(benchmark::State& state) {
  const std::vector<Mission> worlds = missions();
  std::vector<PathPlanner> planners;
  std::vector<std::vector<Vec2>> pairs;
  Rng rng(2025);
  for (const Mission& mission : worlds) {
    planners.emplace_back(mission, kMargin_m);
    pairs.push_back(margin_pairs(mission, planners.back(), rng));
  }
  std::size_t w = 0, q = 0, found = 0;
  for (auto _ : state) {
    const auto path = planners[w].plan(pairs[w][2 * q], pairs[w][2 * q + 1]);
    found += path.has_value();
    benchmark::DoNotOptimize(path);
    if (++w == planners.size()) {
      w = 0;
      q = (q + 1) % kPairsPerWorld;
    }
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PathPlannerQueryFromInsideTheMargin)->Unit(benchmark::kMicrosecond);

// The worst case: the bottom of a slot 3 m wide and 12 m deep in a building, whose nearest free
// point is out of the search's reach, so all 17 × 32 candidates are tried and the answer is
// nothing.
void BM_PathPlannerQueryFromInsideTheMarginWithNoWayOut(benchmark::State& state) {
  Mission mission;
  mission.bounds = {{-100, -100}, {100, 100}};
  mission.obstacles.push_back(
      {Polygon({{0, 0}, {20, 0}, {20, 20}, {11.5, 20}, {11.5, 8}, {8.5, 8}, {8.5, 20}, {0, 20}}),
       true, true});
  const PathPlanner planner(mission, kMargin_m);
  const Vec2 start{10, 9}, goal{50, 50};
  std::size_t found = 0;
  for (auto _ : state) {
    const auto path = planner.plan(start, goal);
    found += path.has_value();
    benchmark::DoNotOptimize(path);
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PathPlannerQueryFromInsideTheMarginWithNoWayOut)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace aloft::bench
