// Planner benchmarks: one full replan (point selection, problem generation, forward search) at
// Table 1's defaults, and the anytime planner asked for depth 4 under a 20 ms deadline on a real
// steady clock, reporting how far past the deadline it answers. Worlds are the paper's family
// (make_random_world) with an Estimator's belief after two seconds of ticks.
#include "thread_cpu_clock.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace aloft {
namespace {

constexpr int kWorlds = 8;

// The daemon's kind of clock: monotonic, in seconds. It also keeps the longest gap between two
// successive reads, which tells the search's own latency between deadline checks apart from the
// time the thread was not running at all (another process had the core).
class SteadyClock : public Clock {
 public:
  double now_s() const override {
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (last_s_ > 0.0) longest_gap_s_ = std::max(longest_gap_s_, now - last_s_);
    last_s_ = now;
    return now;
  }
  // The longest gap since the last call, and restart.
  double take_longest_gap_s() const {
    const double gap = longest_gap_s_;
    longest_gap_s_ = 0.0;
    last_s_ = 0.0;
    return gap;
  }

 private:
  mutable double last_s_ = 0.0;
  mutable double longest_gap_s_ = 0.0;
};

double percentile(std::vector<double> values, double fraction) {
  std::sort(values.begin(), values.end());
  const auto rank =
      static_cast<std::size_t>(std::ceil(fraction * static_cast<double>(values.size())));
  return values[std::max<std::size_t>(rank, 1) - 1];
}

struct PlannerWorld {
  std::unique_ptr<PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;
};

// Each world's belief after 2 s of 10 Hz ticks seen from the start with nothing detected (so the
// particles have spread by the motion model and been weighed, as a real snapshot is).
std::vector<PlannerWorld> make_worlds(const PlannerParameters& parameters) {
  std::vector<PlannerWorld> worlds(kWorlds);
  Rng rng(77);
  for (int w = 0; w < kWorlds; ++w) {
    const Mission mission = make_random_world(static_cast<std::uint64_t>(500 + w)).mission;
    PlannerWorld& world = worlds[w];
    world.context = std::make_unique<PlanningContext>(mission, parameters);
    Estimator estimator(mission, rng);
    const std::vector<std::optional<Vec2>> none(mission.agents.size());
    const Camera camera(mission.vehicle.start, 0.0, mission.vehicle.camera_fov_rad,
                        mission.vehicle.camera_range_m);
    for (int k = 0; k < 20; ++k) estimator.tick(0.1, camera, none, rng);
    world.belief = estimator.snapshot();
    world.progress.classified.assign(mission.agents.size(), false);
  }
  return worlds;
}

Plan replan_in(const PlannerWorld& world, const PlannerParameters& parameters,
               const Deadline& deadline, Rng& rng) {
  return replan(*world.context, parameters, *world.belief, world.context->mission().vehicle.start,
                world.belief->time_s, world.progress, deadline, rng);
}

// One replan at Table 1 (N_pg 7, d 1, N_obs 8, N_pfs = N_pps = 5), no deadline; worlds cycle.
// Counters: the §7.1 counted operations per replan.
void BM_Replan(benchmark::State& state) {
  const PlannerParameters parameters;
  const std::vector<PlannerWorld> worlds = make_worlds(parameters);
  Rng rng(1);
  std::size_t w = 0;
  double utility_evaluations = 0.0, simulation_steps = 0.0;
  for (auto _ : state) {
    const Plan plan = replan_in(worlds[w], parameters, Deadline::never(), rng);
    benchmark::DoNotOptimize(plan.figures.expected_value);
    utility_evaluations += static_cast<double>(plan.figures.utility_evaluations);
    simulation_steps += static_cast<double>(plan.figures.simulation_steps);
    w = (w + 1) % worlds.size();
  }
  state.counters["utility_evaluations"] =
      benchmark::Counter(utility_evaluations, benchmark::Counter::kAvgIterations);
  state.counters["simulation_steps"] =
      benchmark::Counter(simulation_steps, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_Replan)->Unit(benchmark::kMillisecond);

// Depth 4 (which never finishes in 20 ms) under a 20 ms deadline on the steady clock. Counters:
// overshoot_p99_ms, the 99th percentile of (time used − 20 ms) over the iterations, its maximum,
// the median, the mean depth reached, and gap_p99_ms: the 99th percentile over the iterations of
// the longest interval between two clock reads within the replan (point selection and problem
// generation are one stretch without reads, about 1 ms; the search reads at every step, a few µs
// apart). When gap_p99_ms is as large as the overshoot, the overshoot is the thread waiting for a
// core (a shared machine), not the search's granularity; BM_PlanDeadlineThreadCpu measures that.
template <typename ClockType>
void plan_under_deadline(benchmark::State& state, const ClockType& clock) {
  constexpr double kBudget_s = 0.020;
  PlannerParameters parameters;
  parameters.depth = 4;
  const std::vector<PlannerWorld> worlds = make_worlds(parameters);
  Rng rng(2);
  std::size_t w = 0;
  std::vector<double> overshoot_ms, gap_ms;
  double depth_reached = 0.0;
  for (auto _ : state) {
    const Deadline deadline = Deadline::after(clock, kBudget_s);
    if constexpr (requires { clock.take_longest_gap_s(); }) clock.take_longest_gap_s();  // restart
    const Plan plan = replan_in(worlds[w], parameters, deadline, rng);
    overshoot_ms.push_back(1e3 * (plan.figures.time_used_s - kBudget_s));
    if constexpr (requires { clock.take_longest_gap_s(); }) {
      gap_ms.push_back(1e3 * clock.take_longest_gap_s());
    }
    depth_reached += plan.figures.depth_reached;
    w = (w + 1) % worlds.size();
  }
  if (overshoot_ms.empty()) return;
  state.counters["overshoot_p50_ms"] = percentile(overshoot_ms, 0.50);
  state.counters["overshoot_p99_ms"] = percentile(overshoot_ms, 0.99);
  state.counters["overshoot_max_ms"] = percentile(overshoot_ms, 1.0);
  if (!gap_ms.empty()) state.counters["gap_p99_ms"] = percentile(gap_ms, 0.99);
  state.counters["depth_reached"] = depth_reached / static_cast<double>(overshoot_ms.size());
}
void BM_PlanDeadline(benchmark::State& state) { plan_under_deadline(state, SteadyClock()); }
BENCHMARK(BM_PlanDeadline)->Unit(benchmark::kMillisecond)->Iterations(200);

// The same on this thread's CPU-time clock: the search's own overshoot, without the scheduler's.
void BM_PlanDeadlineThreadCpu(benchmark::State& state) {
  plan_under_deadline(state, tools::ThreadCpuClock());
}
BENCHMARK(BM_PlanDeadlineThreadCpu)->Unit(benchmark::kMillisecond)->Iterations(200);

}  // namespace
}  // namespace aloft
