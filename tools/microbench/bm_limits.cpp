// The largest valid mission (issue 15): what aloftd does with a mission at every count bound of
// aloft/world/limits.hpp at once (limits::largest_valid_mission), step by step as its threads do
// it when the mission is installed. The bounds are chosen so that each step, and the slowest
// thread's sum, stays well under half the watchdog's 5 s interval (2.5 s): docs/limits.md
// records the figures. Default configuration (config/default.yaml) throughout.
//
// Benchmarks:
//   BM_LargestMission_Validate          validate_mission (lcm-io, on ALOFT_MISSION)
//   BM_LargestMission_PlanningContext   PlanningContext (the planner thread, once per mission)
//   BM_LargestMission_Estimator         Estimator construction: the priors drawn (estimator)
//   BM_LargestMission_EstimatorTick     one 0.1 s tick with an empty frame (estimator, 10 Hz)
//   BM_LargestMission_Executor          Executor construction (executor)
//   BM_LargestMission_FirstPlan         PlanningContext and the first replan, at the daemon's
//                                       0.5 s deadline: the planner thread's longest cycle
//   BM_PlanningContextByObstacles/N     PlanningContext of N triangles on a grid in a 10 km
//                                       world, past the bound too: why the bound is where it is
//                                       (the roadmap's pairs grow as N², BigO)
#include "aloft/belief/estimator.hpp"
#include "aloft/config/config.hpp"
#include "aloft/core/random.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/planning_context.hpp"
#include "aloft/world/limits.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "thread_cpu_clock.hpp"

#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace aloft {
namespace {

const Mission& largest() {
  static const Mission mission = [] {
    Mission m = limits::largest_valid_mission();
    if (!validate_mission(m).empty()) throw std::logic_error("the largest mission is not valid");
    return m;
  }();
  return mission;
}

void BM_LargestMission_Validate(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(validate_mission(largest()));
}
BENCHMARK(BM_LargestMission_Validate)->Unit(benchmark::kMillisecond);

void BM_LargestMission_PlanningContext(benchmark::State& state) {
  const AloftConfig config;
  for (auto _ : state) {
    PlanningContext context(largest(), config.planner);
    benchmark::DoNotOptimize(&context);
    state.counters["roadmap_nodes"] = context.path_planner().statistics().roadmap_nodes;
    state.counters["roadmap_edges"] = context.path_planner().statistics().roadmap_edges;
  }
}
BENCHMARK(BM_LargestMission_PlanningContext)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_LargestMission_Estimator(benchmark::State& state) {
  const AloftConfig config;
  Rng rng(15);
  for (auto _ : state) {
    Estimator estimator(largest(), rng, config.filter);
    benchmark::DoNotOptimize(&estimator);
  }
}
BENCHMARK(BM_LargestMission_Estimator)->Unit(benchmark::kMillisecond);

void BM_LargestMission_EstimatorTick(benchmark::State& state) {
  const AloftConfig config;
  const Mission& mission = largest();
  Rng rng(15);
  Estimator estimator(mission, rng, config.filter);
  const Camera camera(mission.vehicle.start, 0.0, mission.vehicle.camera_fov_rad,
                      mission.vehicle.camera_range_m);
  const std::vector<std::optional<Vec2>> nothing_seen(mission.agents.size());
  for (auto _ : state) estimator.tick(0.1, camera, nothing_seen, rng);
}
BENCHMARK(BM_LargestMission_EstimatorTick)->Unit(benchmark::kMillisecond);

void BM_LargestMission_Executor(benchmark::State& state) {
  const AloftConfig config;
  for (auto _ : state) {
    Executor executor(largest(), executor_options(config));
    benchmark::DoNotOptimize(&executor);
  }
}
BENCHMARK(BM_LargestMission_Executor)->Unit(benchmark::kMillisecond);

void BM_LargestMission_FirstPlan(benchmark::State& state) {
  const AloftConfig config;
  const Mission& mission = largest();
  Rng rng(15);
  const Estimator estimator(mission, rng, config.filter);
  const std::shared_ptr<const BeliefSnapshot> belief = estimator.snapshot();
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  const tools::ThreadCpuClock clock;  // one thread: its CPU time is its wall time, give or take
  for (auto _ : state) {
    PlanningContext context(mission, config.planner);
    const Deadline deadline = Deadline::after(clock, config.daemon.planner_deadline_s);
    benchmark::DoNotOptimize(plan_compute_aware(
        context, config.planner, *belief, mission.vehicle.start, 0.0, progress, {}, deadline, rng));
  }
}
BENCHMARK(BM_LargestMission_FirstPlan)->Unit(benchmark::kMillisecond)->Iterations(3);

// N triangles (18 roadmap nodes each: 6 per 120° corner), one per cell of a square grid.
Mission triangles(std::size_t count) {
  Mission mission = limits::largest_valid_mission();
  mission.obstacles.clear();
  const double size_m = mission.bounds.max.x();
  std::size_t columns = 1;
  while (columns * columns < count) ++columns;
  const double cell_m = size_m / static_cast<double>(columns);
  for (std::size_t i = 0; i < count; ++i) {
    const Vec2 corner((static_cast<double>(i % columns) + 0.4) * cell_m,
                      (static_cast<double>(i / columns) + 0.4) * cell_m);
    mission.obstacles.push_back(
        {Polygon({corner, corner + Vec2(30.0, 0.0), corner + Vec2(15.0, 25.0)})});
  }
  return mission;
}

void BM_PlanningContextByObstacles(benchmark::State& state) {
  const AloftConfig config;
  const Mission mission = triangles(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    PlanningContext context(mission, config.planner);
    benchmark::DoNotOptimize(&context);
    state.counters["roadmap_nodes"] = context.path_planner().statistics().roadmap_nodes;
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_PlanningContextByObstacles)
    ->Arg(16)
    ->Arg(64)
    ->Arg(256)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->Complexity(benchmark::oNSquared);

}  // namespace
}  // namespace aloft
