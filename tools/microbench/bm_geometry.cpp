// Geometry benchmarks: line of sight (SightBlockers) and the FCL queries of CollisionWorld, over
// make_random_world's worlds (the paper's family: 4–8 obstacles 10–40 m across in 200 x 200 m;
// line of sight against the blocks_sight ones, collision against the no_fly ones). Each iteration
// runs one batch of queries cycling through several worlds, so the figures average over layouts.
#include "bench_worlds.hpp"

#include "aloft/geometry/collision_world.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/segment.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <limits>

namespace aloft::bench {
namespace {

constexpr int kWorlds = 16;
constexpr std::size_t kQueriesPerWorld = 1024;

struct Fixture {
  std::vector<std::vector<Polygon>> sight;   // blocks_sight polygons per world
  std::vector<std::vector<Polygon>> worlds;  // no_fly polygons per world
  std::vector<std::vector<Vec2>> points;     // 2 * kQueriesPerWorld per world
};

const Fixture& fixture() {
  static const Fixture built = [] {
    Fixture f;
    Rng rng(42);
    for (int w = 0; w < kWorlds; ++w) {
      const Scenario scenario = make_random_world(1000 + static_cast<std::uint64_t>(w));
      f.sight.emplace_back();
      f.worlds.emplace_back();
      for (const Obstacle& obstacle : scenario.mission.obstacles) {
        if (obstacle.blocks_sight) f.sight.back().push_back(obstacle.polygon);
        if (obstacle.no_fly) f.worlds.back().push_back(obstacle.polygon);
      }
      f.points.push_back(random_points(rng, 2 * kQueriesPerWorld));
    }
    return f;
  }();
  return built;
}

void BM_LineOfSight(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<SightBlockers> blockers;
  for (const auto& world : f.sight) blockers.emplace_back(world);
  std::size_t clear = 0, queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      const std::vector<Vec2>& p = f.points[w];
      for (std::size_t q = 0; q < kQueriesPerWorld; ++q)
        clear += blockers[w].clear(p[2 * q], p[2 * q + 1]);
    }
    queries += kWorlds * kQueriesPerWorld;
    benchmark::DoNotOptimize(clear);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
  state.counters["clear_fraction"] = static_cast<double>(clear) / static_cast<double>(queries);
}
BENCHMARK(BM_LineOfSight);

// Segments from a random point to one at most `range(0)` metres away per axis (0: anywhere in
// the world), with a 2 m margin: roadmap edges are short, whole-world segments the worst case.
void BM_SegmentFree(benchmark::State& state) {
  const Fixture& f = fixture();
  const double reach_m = static_cast<double>(state.range(0));
  std::vector<CollisionWorld> worlds;
  for (const auto& world : f.worlds) worlds.emplace_back(world);
  std::vector<std::vector<Vec2>> ends = f.points;
  Rng rng(7);
  if (reach_m > 0.0) {
    for (auto& p : ends) {
      for (std::size_t q = 0; q < kQueriesPerWorld; ++q)
        p[2 * q + 1] =
            p[2 * q] + Vec2(rng.uniform(-reach_m, reach_m), rng.uniform(-reach_m, reach_m));
    }
  }
  std::size_t free = 0, queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      const std::vector<Vec2>& p = ends[w];
      for (std::size_t q = 0; q < kQueriesPerWorld; ++q)
        free += worlds[w].is_segment_free(p[2 * q], p[2 * q + 1], 2.0);
    }
    queries += kWorlds * kQueriesPerWorld;
    benchmark::DoNotOptimize(free);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(queries);
}
BENCHMARK(BM_SegmentFree)->Arg(20)->Arg(0);

void BM_Clearance(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<CollisionWorld> worlds;
  for (const auto& world : f.worlds) worlds.emplace_back(world);
  double sum_m = 0.0;
  std::size_t queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      for (const Vec2& p : f.points[w]) sum_m += worlds[w].clearance(p);
    }
    queries += kWorlds * 2 * kQueriesPerWorld;
    benchmark::DoNotOptimize(sum_m);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
}
BENCHMARK(BM_Clearance);

void BM_IsFree(benchmark::State& state) {
  const Fixture& f = fixture();
  std::vector<CollisionWorld> worlds;
  for (const auto& world : f.worlds) worlds.emplace_back(world);
  std::size_t free = 0, queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      for (const Vec2& p : f.points[w]) free += worlds[w].is_free(p);
    }
    queries += kWorlds * 2 * kQueriesPerWorld;
    benchmark::DoNotOptimize(free);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
}
BENCHMARK(BM_IsFree);

// Reference figures for the choice of FCL: the same queries computed exactly in 2D by brute force
// over every edge (no culling), as the unit tests' cross-check does.
double exact_clearance(const std::vector<Polygon>& polygons, const Vec2& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const Polygon& polygon : polygons) best = std::min(best, polygon.distance(p));
  return best;
}

bool exact_segment_free(const std::vector<Polygon>& polygons, const Vec2& a, const Vec2& b,
                        double margin_m) {
  for (const Polygon& polygon : polygons) {
    if (polygon.contains(a) || polygon.contains(b)) return false;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      if (distance_segment_to_segment(a, b, polygon.vertex(i), polygon.edge_end(i)) <= margin_m)
        return false;
    }
  }
  return true;
}

void BM_ClearanceExact2D(benchmark::State& state) {
  const Fixture& f = fixture();
  double sum_m = 0.0;
  std::size_t queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      for (const Vec2& p : f.points[w]) sum_m += exact_clearance(f.worlds[w], p);
    }
    queries += kWorlds * 2 * kQueriesPerWorld;
    benchmark::DoNotOptimize(sum_m);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
}
BENCHMARK(BM_ClearanceExact2D);

void BM_SegmentFreeExact2D(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t free = 0, queries = 0;
  for (auto _ : state) {
    for (int w = 0; w < kWorlds; ++w) {
      const std::vector<Vec2>& p = f.points[w];
      for (std::size_t q = 0; q < kQueriesPerWorld; ++q)
        free += exact_segment_free(f.worlds[w], p[2 * q], p[2 * q + 1], 2.0);
    }
    queries += kWorlds * kQueriesPerWorld;
    benchmark::DoNotOptimize(free);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(queries));
  state.counters["free_fraction"] = static_cast<double>(free) / static_cast<double>(queries);
}
BENCHMARK(BM_SegmentFreeExact2D);

}  // namespace
}  // namespace aloft::bench
