// Scale benchmarks (issue 13, part 5): how one full replan and one estimator tick grow with the
// number of agents (2 … 32) and the particles per filter (100 … 5000) on 1 km × 1 km worlds, the
// size of the shipped config/scenarios/large-*.yaml. The paper's family is 200 m with 3 agents,
// so these are the figures that say whether aloftd keeps its 10 Hz estimator and its planner
// deadline on a large mission. Every world, belief and sensor frame is drawn from fixed seeds.
//
// Benchmarks (docs/benchmarks.md, "Scale: agents and particles"):
//   BM_ReplanByAgents/agents:N             replan() at the default PlannerParameters, random 1 km
//                                          worlds with N agents; fitted against N (BigO)
//   BM_ReplanLargeScenario/<file>          the same on the shipped large-*.yaml worlds
//   BM_EstimatorTickByAgents/agents:N      Estimator::tick at the default 500 particles; BigO
//   BM_EstimatorTickByParticles/agents:N/particles:P
//                                          the tick over the grid N × P, the daemon's 10 Hz period
//                                          being 100 ms
//   BM_EstimatorSnapshotByParticles/agents:N/particles:P/held:H
//                                          snapshot(), which the daemon's estimator takes after
//                                          every tick that had frames (16 and 32 agents)
#include "aloft/belief/estimator.hpp"
#include "aloft/config/config.hpp"
#include "aloft/core/random.hpp"
#include "aloft/execution/deliberation.hpp"
#include "aloft/geometry/polygon.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

constexpr double kLargeWorldSize_m = 1000.0;
constexpr double kSensorTick_s = 0.1;  // the sensor's and the daemon estimator's 10 Hz

// A 1 km random world with `agents` external agents: half dangers (rounded up), the rest
// observation targets, each on the roads or free with probability 1/2 (the family's rule). The
// family's other knobs are scaled to the larger world the way the shipped large worlds are built:
// more and larger obstacles, more road nodes, three larger finish areas worth crossing the world
// for, wider priors; and, as in large-port.yaml, a 10 m/s UAV with an 80 m camera and a 600 s
// mission, so that every finish area can be reached in time (≤ 1.4 km, ≈ 140 s).
Scenario make_large_world(int agents, std::uint64_t seed) {
  RandomWorldOptions options;
  options.world_size_m = kLargeWorldSize_m;
  options.dangers = (agents + 1) / 2;
  options.targets = agents / 2;
  options.finish_areas = 3;
  options.min_obstacles = 20;
  options.max_obstacles = 30;
  options.min_obstacle_size_m = 20.0;
  options.max_obstacle_size_m = 100.0;
  options.min_road_nodes = 15;
  options.max_road_nodes = 25;
  options.finish_size_m = 40.0;
  options.min_finish_reward = 80.0;
  options.max_finish_reward = 150.0;
  options.prior_sigma_m = 30.0;
  Scenario scenario = make_random_world(seed, options);
  scenario.mission.duration_s = 600.0;
  scenario.mission.vehicle.speed_mps = 10.0;
  scenario.mission.vehicle.camera_range_m = 80.0;
  return scenario;
}

// Seeds: one block of worlds per agent count, so adding a count does not change the others.
std::uint64_t large_world_seed(int agents, int world) {
  return 130000 + 100 * static_cast<std::uint64_t>(agents) + static_cast<std::uint64_t>(world);
}

// ---------------------------------------------------------------------------------------------
// Replan

struct ReplanWorld {
  std::unique_ptr<PlanningContext> context;
  std::shared_ptr<const BeliefSnapshot> belief;
  MissionProgress progress;
};

// The world's belief as a replan 2 s into the mission sees it: 20 ticks of the camera at the
// start (heading 0), with detections drawn by the shared observation model from the agents'
// true positions, so the particles have spread by the motion model and been weighed, and agents
// near the start have been seen (as BM_Replan, which sees none: its worlds are 200 m).
ReplanWorld make_replan_world(const Scenario& scenario, const PlannerParameters& parameters,
                              Rng& rng) {
  const Mission& mission = scenario.mission;
  ReplanWorld world;
  world.context = std::make_unique<PlanningContext>(mission, parameters);
  Estimator estimator(mission, rng);
  const Camera camera(mission.vehicle.start, 0.0, mission.vehicle.camera_fov_rad,
                      mission.vehicle.camera_range_m);
  std::vector<std::optional<Vec2>> detections(mission.agents.size());
  for (int k = 0; k < 20; ++k) {
    for (std::size_t a = 0; a < scenario.truth.size(); ++a) {
      detections[a] = estimator.observation_model().draw(camera, estimator.sight_blockers(),
                                                         scenario.truth[a].position, rng);
    }
    estimator.tick(kSensorTick_s, camera, detections, rng);
  }
  world.belief = estimator.snapshot();
  world.progress.classified.assign(mission.agents.size(), false);
  return world;
}

// Replans the worlds in turn (default PlannerParameters: Table 1, no deadline, so exactly one
// search at the requested depth). Counters per replan: the §7.1 counted operations and the
// particles they touched (which grow with the agents while the operations need not), and
// counted_s, what the counted model of config/default.yaml (calibrated to a computer 1000–6000
// times slower than this one, docs/results.md) charges for the same replan.
void run_replans(benchmark::State& state, const std::vector<ReplanWorld>& worlds,
                 const PlannerParameters& parameters) {
  const SimulatedDynamics counted_model;
  Rng rng(1);
  std::size_t w = 0;
  double utility_evaluations = 0.0, utility_particle_terms = 0.0, simulation_steps = 0.0,
         simulation_particle_steps = 0.0, counted_s = 0.0, with_action = 0.0;
  for (auto _ : state) {
    const ReplanWorld& world = worlds[w];
    const Plan plan =
        replan(*world.context, parameters, *world.belief, world.context->mission().vehicle.start,
               world.belief->time_s, world.progress, Deadline::never(), rng);
    benchmark::DoNotOptimize(plan.figures.expected_value);
    utility_evaluations += static_cast<double>(plan.figures.utility_evaluations);
    utility_particle_terms += static_cast<double>(plan.figures.utility_particle_terms);
    simulation_steps += static_cast<double>(plan.figures.simulation_steps);
    simulation_particle_steps += static_cast<double>(plan.figures.simulation_particle_steps);
    counted_s += counted_deliberation_s(plan.figures, counted_model);
    with_action += plan.has_action ? 1.0 : 0.0;
    w = (w + 1) % worlds.size();
  }
  const auto per_replan = benchmark::Counter::kAvgIterations;
  state.counters["utility_evaluations"] = benchmark::Counter(utility_evaluations, per_replan);
  state.counters["utility_particle_terms"] = benchmark::Counter(utility_particle_terms, per_replan);
  state.counters["simulation_steps"] = benchmark::Counter(simulation_steps, per_replan);
  state.counters["simulation_particle_steps"] =
      benchmark::Counter(simulation_particle_steps, per_replan);
  state.counters["counted_s"] = benchmark::Counter(counted_s, per_replan);
  state.counters["with_action"] = benchmark::Counter(with_action, per_replan);
}

constexpr int kReplanWorldsPerCount = 8;

void BM_ReplanByAgents(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const PlannerParameters parameters;
  Rng rng(77);
  std::vector<ReplanWorld> worlds;
  for (int w = 0; w < kReplanWorldsPerCount; ++w) {
    worlds.push_back(
        make_replan_world(make_large_world(agents, large_world_seed(agents, w)), parameters, rng));
  }
  run_replans(state, worlds, parameters);
  state.SetComplexityN(agents);
}
BENCHMARK(BM_ReplanByAgents)
    ->ArgName("agents")
    ->RangeMultiplier(2)
    ->Range(2, 32)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

// The shipped large worlds (hand-built, 8, 16 and 32 agents), one world each.
void BM_ReplanLargeScenario(benchmark::State& state, const std::string& file) {
  const std::string path = std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/" + file;
  const ScenarioLoadResult loaded = load_scenario_file(path);
  if (!loaded.scenario) {
    state.SkipWithError((path + ": cannot load").c_str());
    return;
  }
  const PlannerParameters parameters;
  Rng rng(78);
  std::vector<ReplanWorld> worlds;
  worlds.push_back(make_replan_world(*loaded.scenario, parameters, rng));
  run_replans(state, worlds, parameters);
}
BENCHMARK_CAPTURE(BM_ReplanLargeScenario, large_port, std::string("large-port.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplanLargeScenario, large_industrial, std::string("large-industrial.yaml"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReplanLargeScenario, large_town, std::string("large-town.yaml"))
    ->Unit(benchmark::kMillisecond);

// ---------------------------------------------------------------------------------------------
// Estimator

constexpr int kFramesPerWorld = 600;  // 60 s of 10 Hz frames, replayed cyclically
constexpr int kTicksPerLook = 20;     // the camera dwells 2 s on each agent in turn
constexpr double kLookDistance_m = 30.0;

struct SensorFrame {
  Camera camera;
  std::vector<std::optional<Vec2>> detections;
};

bool inside_any(const std::vector<Polygon>& polygons, const Vec2& p) {
  for (const Polygon& polygon : polygons) {
    if (polygon.contains(p)) return true;
  }
  return false;
}

// Where the camera looks at `target` from: 30 m away on the first of 8 bearings that is in the
// world, outside every no_fly obstacle and in sight of the target, facing it (so the agent is in
// view and, unless it has moved away in the belief, weighed with a detection); the first bearing
// in the world if none is.
Camera camera_looking_at(const Mission& mission, const std::vector<Polygon>& no_fly,
                         const SightBlockers& blockers, const Vec2& target) {
  std::optional<Vec2> fallback;
  for (int k = 0; k < 8; ++k) {
    const double bearing_rad = 0.25 * std::numbers::pi * k;
    const Vec2 position =
        target + kLookDistance_m * Vec2(std::cos(bearing_rad), std::sin(bearing_rad));
    if (!mission.bounds.contains(position)) continue;
    if (!fallback) fallback = position;
    if (inside_any(no_fly, position) || !blockers.clear(position, target)) continue;
    fallback = position;
    break;
  }
  const Vec2 position = fallback.value_or(target);
  const Vec2 to_target = target - position;
  return Camera(position, std::atan2(to_target.y(), to_target.x()), mission.vehicle.camera_fov_rad,
                mission.vehicle.camera_range_m);
}

// A world, its estimator and a minute of sensor frames. The camera hops from agent to agent
// (2 s each, every agent in turn), so every frame sees at least one agent and most see only that
// one: a UAV pointing its camera at what matters. Detections are drawn by the shared observation
// model from the agents' true starting positions (the truths stay put, as in bm_belief.cpp).
struct EstimatorWorld {
  Scenario scenario;
  std::unique_ptr<Estimator> estimator;
  std::vector<SensorFrame> frames;
  double visible_fraction = 0.0;  // of agent-frames with the agent's truth visible
};

EstimatorWorld make_estimator_world(int agents, std::size_t particles) {
  EstimatorWorld world;
  world.scenario = make_large_world(agents, large_world_seed(agents, 0));
  const Mission& mission = world.scenario.mission;
  Rng rng(2025);
  FilterOptions options;
  options.particles = particles;
  world.estimator = std::make_unique<Estimator>(mission, rng, options);
  const ObservationModel& model = world.estimator->observation_model();
  const SightBlockers& blockers = world.estimator->sight_blockers();
  const std::vector<Polygon> no_fly = no_fly_polygons(mission);
  std::size_t visible = 0;
  for (int k = 0; k < kFramesPerWorld; ++k) {
    const std::size_t looked_at = static_cast<std::size_t>(k / kTicksPerLook) % agents;
    SensorFrame frame{
        camera_looking_at(mission, no_fly, blockers, world.scenario.truth[looked_at].position), {}};
    for (const AgentTruth& truth : world.scenario.truth) {
      if (frame.camera.visible(truth.position, blockers)) ++visible;
      frame.detections.push_back(model.draw(frame.camera, blockers, truth.position, rng));
    }
    world.frames.push_back(std::move(frame));
  }
  world.visible_fraction =
      static_cast<double>(visible) / static_cast<double>(kFramesPerWorld * agents);
  return world;
}

// Ticks through the frames; items are particle updates. Counters: resample_fraction (of filter
// ticks that resampled) and visible_fraction (of agent-frames with the truth in view and sight).
void tick_estimator(benchmark::State& state, int agents, std::size_t particles) {
  EstimatorWorld world = make_estimator_world(agents, particles);
  Rng rng(7);
  std::size_t tick = 0;
  for (auto _ : state) {
    const SensorFrame& frame = world.frames[tick % kFramesPerWorld];
    world.estimator->tick(kSensorTick_s, frame.camera, frame.detections, rng);
    ++tick;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(tick * particles * agents));
  const EstimatorCounters& counters = world.estimator->counters();
  const double filter_ticks = static_cast<double>(counters.ticks) * agents;
  state.counters["resample_fraction"] =
      filter_ticks > 0 ? static_cast<double>(counters.resamples) / filter_ticks : 0.0;
  state.counters["visible_fraction"] = world.visible_fraction;
}

void BM_EstimatorTickByAgents(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  tick_estimator(state, agents, FilterOptions{}.particles);
  state.SetComplexityN(agents);
}
BENCHMARK(BM_EstimatorTickByAgents)
    ->ArgName("agents")
    ->RangeMultiplier(2)
    ->Range(2, 32)
    ->Unit(benchmark::kMicrosecond)
    ->Complexity(benchmark::oN);

void BM_EstimatorTickByParticles(benchmark::State& state) {
  tick_estimator(state, static_cast<int>(state.range(0)), static_cast<std::size_t>(state.range(1)));
}
BENCHMARK(BM_EstimatorTickByParticles)
    ->ArgNames({"agents", "particles"})
    ->ArgsProduct({{2, 4, 8, 16, 32}, {100, 200, 500, 1000, 2000, 5000}})
    ->Unit(benchmark::kMicrosecond);

// The copy the daemon hands to the planner and the executor after each tick with frames.
// range(2) = 1: as the daemon does it, the last snapshot is held (by the hand-off) until the next
// one replaces it; 0: each snapshot is dropped before the next is taken. They differ in what the
// allocator does with the freed megabytes (docs/benchmarks.md, "Scale").
void BM_EstimatorSnapshotByParticles(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  const auto particles = static_cast<std::size_t>(state.range(1));
  const bool hold_previous = state.range(2) == 1;
  const EstimatorWorld world = make_estimator_world(agents, particles);
  std::shared_ptr<const BeliefSnapshot> previous;
  for (auto _ : state) {
    std::shared_ptr<const BeliefSnapshot> snapshot = world.estimator->snapshot();
    benchmark::DoNotOptimize(snapshot.get());
    if (hold_previous) previous = std::move(snapshot);  // frees the one before, as publish() does
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) *
                          static_cast<std::int64_t>(particles) * agents);
}
BENCHMARK(BM_EstimatorSnapshotByParticles)
    ->ArgNames({"agents", "particles", "held"})
    ->ArgsProduct({{16, 32}, {500, 1000, 2000, 5000}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace aloft
