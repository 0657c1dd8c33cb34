#include "aloft/execution/episode.hpp"

#include "aloft/execution/deliberation.hpp"
#include "aloft/execution/deliberation_policy.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/planner_registry.hpp"
#include "aloft/planning/planning_context.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

// Streams split from the episode seed (header: Randomness and determinism).
constexpr std::uint64_t kEstimatorStream = 1;
constexpr std::uint64_t kPlannerStream = 2;
// A deliberation of exactly k steps, up to rounding in the unit costs' products, is k steps.
constexpr double kStepRounding = 1e-9;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("run_episode: " + what);
}

void check_options(const EpisodeOptions& options, const Clock* cpu_clock) {
  check_unit_costs(options.dynamics);
  require(options.planning_budget_s > 0.0 && !std::isnan(options.planning_budget_s),
          "planning_budget_s = " + std::to_string(options.planning_budget_s) +
              "; it must be positive (infinite: no deadline)");
  require(options.dynamics.sd != SimulatedDynamicsMode::measured || cpu_clock != nullptr,
          "the measured deliberation model needs a cpu_clock (nullptr given)");
  require(is_planner_name(options.planner), "planner: " + unknown_planner_reason(options.planner));
}

// Whole executor steps a deliberation of `seconds` occupies: rounded up, 0 only for 0.
long charged_steps(double seconds) {
  if (!(seconds > 0.0)) return 0;
  return std::max(1L, static_cast<long>(std::ceil(seconds / kEpisodeStep_s - kStepRounding)));
}

// The truth as a belief, for a planner that wants it (the oracle, planning/aloft_planner.hpp): one
// weight-1 particle per agent holding its true state.
std::shared_ptr<const BeliefSnapshot> truth_snapshot(const Simulator& sim) {
  auto snapshot = std::make_shared<BeliefSnapshot>();
  snapshot->time_s = sim.time_s();
  const Mission& mission = sim.mission();
  snapshot->agents.reserve(mission.agents.size());
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    const AgentSpec& spec = mission.agents[i];
    AgentBelief agent;
    agent.id = spec.id;
    agent.kind = spec.kind;
    ParticleSet& set = agent.particles;
    set.motion = spec.motion;
    set.resize(1);
    const Vec2 position = sim.agent_position(i);
    const Vec2 velocity = sim.agent_velocity(i);
    if (spec.motion == MotionKind::free) {
      set.x[0] = position.x();
      set.y[0] = position.y();
      set.vx[0] = velocity.x();
      set.vy[0] = velocity.y();
    } else {
      const RoadNetwork& roads = mission.roads;
      const RoadNetwork::Projection on_road = roads.project(position);
      const RoadLink& link = roads.link(on_road.link);
      const Vec2 along = roads.node_position(link.to) - roads.node_position(link.from);
      set.link[0] = on_road.link;
      set.distance_m[0] = on_road.distance_m;
      set.speed_mps[0] = velocity.norm();
      set.direction[0] = velocity.dot(along) < 0.0 ? std::int8_t{-1} : std::int8_t{1};
      set.refresh_road_positions(roads);
    }
    set.weight[0] = 1.0;
    agent.moments = position_moments(set);
    agent.effective_sample_size = 1.0;
    snapshot->agents.push_back(std::move(agent));
  }
  return snapshot;
}

MissionProgress progress_of(const Simulator& sim) {
  MissionProgress progress;
  progress.classified.resize(sim.agent_count());
  for (std::size_t i = 0; i < sim.agent_count(); ++i) progress.classified[i] = sim.classified(i);
  progress.finished = sim.episode_end() == EpisodeEnd::finished;
  return progress;
}

struct PendingPlan {
  std::shared_ptr<const Plan> plan;
  long effect_step = 0;
  std::size_t record = 0;  // index into EpisodeResult::plans
};

void record(EpisodeTrace& trace, const Simulator& sim, const BeliefSnapshot& belief) {
  EpisodeTraceStep step;
  step.time_s = sim.time_s();
  step.vehicle = sim.vehicle_position();
  step.camera = sim.camera();
  for (std::size_t i = 0; i < sim.agent_count(); ++i) {
    step.truth.push_back(sim.agent_position(i));
    step.belief_mean.push_back(belief.agents[i].moments.mean);
  }
  step.score = sim.score();
  trace.steps.push_back(std::move(step));
}

}  // namespace

// The CPU clock as the modelled computer sees it: cost_scale times slower.
class ScaledClock final : public Clock {
 public:
  ScaledClock(const Clock& clock, double scale) : clock_(clock), scale_(scale) {}
  double now_s() const override { return scale_ * clock_.now_s(); }

 private:
  const Clock& clock_;
  double scale_;
};

EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options,
                          std::uint64_t seed, const Clock* cpu_clock_in, EpisodeTrace* trace) {
  check_options(options, cpu_clock_in);
  std::optional<ScaledClock> scaled;
  if (cpu_clock_in != nullptr) scaled.emplace(*cpu_clock_in, options.dynamics.cost_scale);
  const Clock* cpu_clock = scaled ? &*scaled : nullptr;
  Simulator sim(scenario);
  const Mission& mission = sim.mission();
  Rng root(seed);
  Rng estimator_rng = root.split(kEstimatorStream);
  Rng planner_rng = root.split(kPlannerStream);
  Estimator estimator(mission, estimator_rng);
  const PlanningContext context(mission, options.parameters);
  ExecutorOptions executor_options = options.executor;
  executor_options.replan_period_s = options.parameters.replan_period_s;
  executor_options.classify_duration_s = options.parameters.classify_duration_s;
  Executor executor(mission, executor_options);

  EpisodeResult result;
  std::shared_ptr<const BeliefSnapshot> belief = estimator.snapshot();
  double last_frame_s = 0.0;
  std::optional<PendingPlan> pending;
  const std::unique_ptr<Planner> planner =
      make_planner(options.planner, {options.parameters, options.executor.arrival_tolerance_m});
  const PlannerTraits traits = planner->traits();
  const bool oracle = traits.wants_truth;

  // Deliberation anticipated (PlannerParameters::anticipate_deliberation): only when the agent
  // hovers through a charged deliberation; the next one is expected to last as long as the last.
  const bool anticipates = options.parameters.anticipate_deliberation &&
                           options.dynamics.sd != SimulatedDynamicsMode::off &&
                           !options.dynamics.plan_while_flying && traits.anticipates_deliberation;
  double expected_delay_s = 0.0;
  const bool compute_aware = traits.compute_aware;
  DeliberationPolicy policy(options.parameters);
  for (long step = 0; !sim.ended(); ++step) {
    const double time_s = sim.time_s();
    const Vec2 vehicle = sim.vehicle_position();
    const MissionProgress progress = progress_of(sim);
    if (pending && step >= pending->effect_step) {
      executor.set_plan(pending->plan, time_s);
      EpisodePlanRecord& record = result.plans[pending->record];
      record.took_effect = true;
      record.position_at_effect = vehicle;
      ++result.plans_applied;
      pending.reset();
    }
    const std::shared_ptr<const BeliefSnapshot> seen = oracle ? truth_snapshot(sim) : belief;
    ExecutorOutput out = executor.tick(time_s, vehicle, *seen, progress);

    if (!pending && out.status.needs_replan && !policy.answers(out.status)) {
      executor.defer_replan(time_s);
      policy.skipped();
      ++result.plans_skipped;
    } else if (!pending && out.status.needs_replan) {
      const double start_s = cpu_clock != nullptr ? cpu_clock->now_s() : 0.0;
      const bool measured = options.dynamics.sd == SimulatedDynamicsMode::measured;
      // What a compute-aware planner prices; the others read at most the deliberation delay.
      DeliberationTerms terms;
      if (compute_aware) {
        if (!measured) terms.counted = counted_costs(options.dynamics);
        terms.hovering =
            options.dynamics.sd != SimulatedDynamicsMode::off &&
            (!options.dynamics.plan_while_flying || out.status.mode != ExecutorMode::acting);
        terms.continuation = continuation_of(executor, out.status);
        terms.selection_s_per_point = policy.selection_s_per_point();
      }
      terms.deliberation_delay_s = expected_delay_s;
      // Measured: the budget's deadline on the CPU clock. A compute-aware planner measures its
      // iterations by that clock even with no budget; a fixed one then runs to its depth.
      const Deadline deadline =
          measured && (compute_aware || std::isfinite(options.planning_budget_s))
              ? Deadline::after(*cpu_clock, options.planning_budget_s)
              : Deadline::never();
      Plan plan =
          planner->plan({context, *seen, vehicle, time_s, progress, terms, deadline}, planner_rng);
      const double end_s = cpu_clock != nullptr ? cpu_clock->now_s() : 0.0;

      EpisodePlanRecord record;
      record.requested_s = time_s;
      record.position_at_request = vehicle;
      record.figures = plan.figures;
      record.has_action = plan.has_action;
      record.action = plan.action;
      switch (options.dynamics.sd) {
        case SimulatedDynamicsMode::off: record.deliberation_s = 0.0; break;
        case SimulatedDynamicsMode::counted:
          record.deliberation_s = counted_deliberation_s(plan.figures, options.dynamics);
          break;
        case SimulatedDynamicsMode::measured: record.deliberation_s = end_s - start_s; break;
      }
      const long steps = charged_steps(record.deliberation_s);
      record.charged_s = static_cast<double>(steps) * kEpisodeStep_s;
      if (anticipates) expected_delay_s = record.charged_s;
      if (compute_aware) policy.planned(plan.figures, record.charged_s);
      if (plan.figures.kept) ++result.plans_kept;
      record.effect_s = time_s + record.charged_s;

      auto shared = std::make_shared<const Plan>(std::move(plan));
      result.plans.push_back(record);
      if (steps == 0) {
        executor.set_plan(std::move(shared), time_s);
        result.plans.back().took_effect = true;
        result.plans.back().position_at_effect = vehicle;
        ++result.plans_applied;
      } else {
        pending = PendingPlan{std::move(shared), step + steps, result.plans.size() - 1};
        // No plan: the executor hovers with its greedy camera until the plan takes effect.
        if (!options.dynamics.plan_while_flying) executor.set_plan(nullptr, time_s);
      }
      out = executor.tick(time_s, vehicle, *seen, progress);
    }

    const StepResult stepped = sim.step(kEpisodeStep_s, out.command);
    if (!stepped.frames.empty()) {
      for (const SensorFrame& frame : stepped.frames) {
        estimator.tick(frame.time_s - last_frame_s, frame.camera, frame.detections, estimator_rng);
        last_frame_s = frame.time_s;
      }
      belief = estimator.snapshot();
    }
    if (trace != nullptr && (sim.ended() || trace->due(sim.time_s()))) {
      record(*trace, sim, *belief);
    }
  }

  result.score = sim.score();
  result.value = result.score.value();
  result.end = sim.episode_end();
  result.finished = result.end == EpisodeEnd::finished;
  result.classified = sim.classified_count();
  result.sim_time_s = sim.time_s();
  result.refused_commands = sim.refused_commands();
  result.plans_made = static_cast<int>(result.plans.size());
  double charged_sum_s = 0.0;
  double depth_sum = 0.0, n_obs_sum = 0.0, n_pfs_sum = 0.0, n_pg_sum = 0.0;
  for (const EpisodePlanRecord& record : result.plans) {
    charged_sum_s += record.charged_s;
    result.total_deliberation_s += record.deliberation_s;
    result.max_deliberation_s = std::max(result.max_deliberation_s, record.charged_s);
    depth_sum += record.figures.depth_reached;
    n_obs_sum += record.figures.n_obs_used;
    n_pfs_sum += record.figures.n_pfs_used;
    n_pg_sum += record.figures.n_pg_used;
    result.utility_evaluations += record.figures.utility_evaluations;
    result.simulation_steps += record.figures.simulation_steps;
    result.utility_particle_terms += record.figures.utility_particle_terms;
    result.simulation_particle_steps += record.figures.simulation_particle_steps;
  }
  if (!result.plans.empty()) {
    const auto n = static_cast<double>(result.plans.size());
    result.mean_deliberation_s = charged_sum_s / n;
    result.mean_depth_reached = depth_sum / n;
    result.mean_n_obs = n_obs_sum / n;
    result.mean_n_pfs = n_pfs_sum / n;
    result.mean_n_pg = n_pg_sum / n;
  }
  return result;
}

}  // namespace aloft
