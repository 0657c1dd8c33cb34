#include "loops/planner_loop.hpp"

#include "aloft/planning/planner_registry.hpp"
#include "bridge/monitor_messages.hpp"

#include <exception>

namespace aloft::daemon {
namespace {

const char* growth_stop_name(GrowthStop stop) {
  switch (stop) {
    case GrowthStop::fixed: return "fixed";
    case GrowthStop::value: return "value";
    case GrowthStop::budget: return "budget";
    case GrowthStop::limits: return "limits";
    case GrowthStop::deadline: return "deadline";
  }
  return "?";
}

}  // namespace

PlannerOptions daemon_planner_options(const AloftConfig& config) {
  return {config.planner, config.execution.arrival_tolerance_m};
}

std::string refused_planner(const AloftConfig& config) {
  if (!is_planner_name(config.planner_kind)) {
    return "planner.kind: " + unknown_planner_reason(config.planner_kind);
  }
  const PlannerOptions options = daemon_planner_options(config);
  if (!make_planner(config.planner_kind, options)->traits().wants_truth) return "";
  std::string flyable;
  for (const PlannerEntry& entry : planner_registry()) {
    if (entry.make(options)->traits().wants_truth) continue;
    flyable += (flyable.empty() ? "" : ", ") + std::string(entry.name);
  }
  return "planner.kind: '" + config.planner_kind +
         "' plans on the true state of the world, which only a simulation has (aloft-bench flies "
         "it); aloftd flies " +
         flyable;
}

PlannerLoop::PlannerLoop(LoopWiring wiring, std::function<void()> beat)
    : wiring_(std::move(wiring)),
      beat_(std::move(beat)),
      rng_(Rng(wiring_.seed).split(2)),
      // planner.kind's planner; run_daemon has refused one aloftd cannot fly.
      planner_(make_planner(wiring_.config.planner_kind, daemon_planner_options(wiring_.config))) {}

PlannerLoop::Step PlannerLoop::cycle(double now_s) {
  const AloftConfig& config = wiring_.config;
  LoopHandoffs& handoffs = wiring_.handoffs;
  const auto mission = wiring_.inputs.mission();
  const auto belief = handoffs.belief.get();
  const auto vehicle = wiring_.inputs.vehicle();
  const bool requested = handoffs.replan_requested.load();
  // The compute-aware planner plans when the executor asks: its T_r ticks are the executor's,
  // which the meta level may let pass (DeliberationPolicy). It plans unasked once the last
  // plan is half as old as the plan-stale failsafe allows: a hovering failsafe does not tick
  // the executor, so only a new plan ends it.
  const double unasked_after_s = planner_->traits().compute_aware ? 0.5 * config.daemon.plan_stale_s
                                                                  : config.planner.replan_period_s;
  const bool due = requested || now_s - last_plan_s_ >= unasked_after_s;
  if (!mission || !belief || belief->generation != mission->generation || !vehicle || !due) {
    return Step::waiting;
  }
  handoffs.replan_requested.store(false);
  try {
    if (!context_ || generation_ != mission->generation) {
      context_ = std::make_unique<PlanningContext>(mission->mission, config.planner);
      generation_ = mission->generation;
      // The roadmap is built once per mission (≤ 0.6 s for the largest valid one,
      // docs/limits.md): a beat between it and the replan's deadline.
      if (beat_) beat_();
    }
    const MissionProgress progress = wiring_.inputs.progress();
    if (progress.classified.size() != mission->mission.agents.size()) return Step::skipped;
    const double time_s = vehicle->state.time_s + (now_s - vehicle->received_s);
    handoffs.planning.store(true);
    ++handoffs.planning_cycles;
    const Deadline deadline = Deadline::after(wiring_.clock, config.daemon.planner_deadline_s);
    auto plan =
        std::make_shared<const Plan>(make_plan(*belief->snapshot, vehicle->state.position, time_s,
                                               progress, mission->generation, deadline));
    handoffs.planning.store(false);
    const double done = wiring_.clock.now_s();
    const PlanFigures& bought = plan->figures;
    if (bought.selection_s > 0.0 && bought.n_pg_used > 0) {
      selection_s_per_point_ = bought.selection_s / bought.n_pg_used;
    }
    wiring_.log->debug(
        "plan {}: depth {}, N_obs {}, N_pfs {}, {} points, {} iteration(s), stopped "
        "({}), {:.1f} ms{}",
        sequence_ + 1, bought.depth_reached, bought.n_obs_used, bought.n_pfs_used, bought.n_pg_used,
        bought.iterations, growth_stop_name(bought.stop), 1e3 * (done - now_s),
        bought.kept ? ", continues the flown plan" : "");
    handoffs.plans.publish(
        std::make_shared<const PlanHandoff>(PlanHandoff{plan, done, generation_}));
    // A request made before this plan was published is answered by it.
    handoffs.replan_requested.store(false);
    handoffs.plans_made.fetch_add(1);
    last_plan_s_ = done;
    handoffs.planner_figures.publish(std::make_shared<const PlannerFigures>(PlannerFigures{
        1e3 * config.daemon.planner_deadline_s, 1e3 * (done - now_s), plan->figures}));
    const plan_t message =
        bridge::to_message(*plan, mission->mission,
                           {static_cast<std::int64_t>(++sequence_), time_s, 1e3 * (done - now_s),
                            1e3 * config.daemon.planner_deadline_s},
                           wiring_.unix_us());
    bus::publish(wiring_.bus, config.daemon.channels.plan, message);
    return Step::planned;
  } catch (const std::exception& error) {
    handoffs.planning.store(false);
    wiring_.log->error("planner: {}", error.what());
    return Step::failed;
  }
}

Plan PlannerLoop::make_plan(const BeliefSnapshot& belief, Vec2 position, double time_s,
                            const MissionProgress& progress, std::uint64_t generation,
                            const Deadline& deadline) {
  return planner_->plan(
      {*context_, belief, position, time_s, progress, flight_terms(generation), deadline}, rng_);
}

DeliberationTerms PlannerLoop::flight_terms(std::uint64_t generation) const {
  DeliberationTerms terms;
  const auto flight = wiring_.handoffs.flight.get();
  const bool current = flight && flight->generation == generation;
  terms.hovering = wiring_.config.daemon.hover_while_planning || !current || !flight->acting;
  if (current) terms.continuation = flight->continuation;
  terms.selection_s_per_point = selection_s_per_point_;
  return terms;
}

}  // namespace aloft::daemon
