#include "loops/executor_loop.hpp"

#include "bridge/command_message.hpp"

#include <algorithm>

namespace aloft::daemon {

ExecutorLoop::ExecutorLoop(LoopWiring wiring)
    : wiring_(std::move(wiring)),
      failsafe_({wiring_.config.daemon.vehicle_stale_s, wiring_.config.daemon.plan_stale_s}),
      policy_(wiring_.config.planner),
      status_(wiring_) {}

void ExecutorLoop::cycle(double now_s) {
  const AloftConfig& config = wiring_.config;
  spdlog::logger& log = *wiring_.log;
  const auto mission = wiring_.inputs.mission();
  if (mission && (!executor_ || generation_ != mission->generation)) {
    ExecutorOptions options = executor_options(config);
    // The vehicle refuses sequence ids that go back: the new executor goes on from the old.
    if (executor_) options.first_sequence = executor_->next_sequence();
    executor_.emplace(mission->mission, options);
    policy_ = DeliberationPolicy(config.planner);
    last_deferral_s_ = -std::numeric_limits<double>::infinity();
    generation_ = mission->generation;
    applied_plan_ = wiring_.handoffs.plans.version();
    last_tick_s_ = -std::numeric_limits<double>::infinity();
  }
  const auto vehicle = wiring_.inputs.vehicle();
  const MissionProgress progress = wiring_.inputs.progress();
  const auto plan = wiring_.handoffs.plans.get();
  const bool plan_of_mission = plan && mission && plan->generation == mission->generation;
  FailsafeInputs in;
  in.now_s = now_s;
  in.mission_loaded = mission != nullptr;
  in.mission_loaded_s = mission ? mission->loaded_s : 0.0;
  in.mission_finished = progress.finished;
  if (vehicle) in.last_vehicle_state_s = vehicle->received_s;
  // A T_r tick let pass keeps the plan in force: it was judged then, so it is as fresh.
  if (plan_of_mission) in.last_plan_s = std::max(plan->made_s, last_deferral_s_);
  const FailsafeReport report = failsafe_.update(in);
  if (report.changed) {
    if (report.action == FailsafeAction::follow_plan)
      log.info("failsafe: cleared, nominal");
    else if (report.state == FailsafeState::finished)
      log.info("mission finished");
    else
      log.warn("failsafe: {} ({})", to_string(report.state), report.reason);
  }
  if (report.action == FailsafeAction::hover && mission) {
    if (report.changed) ++hover_sequence_;
    Command hover;
    hover.sequence = hover_sequence_;
    hover.action = Action::hover;
    hover.camera_heading_rad = heading_rad_;
    bus::publish(wiring_.bus, config.daemon.channels.command,
                 bridge::to_message(hover, mission->mission, wiring_.unix_us()));
  } else if (report.action == FailsafeAction::follow_plan) {
    if (follow(*mission, *vehicle, progress, now_s)) last_deferral_s_ = now_s;
  }
  status_.cycle(now_s, report);
}

bool ExecutorLoop::follow(const LoadedMission& mission, const TimedVehicleState& vehicle,
                          const MissionProgress& progress, double now_s) {
  LoopHandoffs& handoffs = wiring_.handoffs;
  Executor& executor = *executor_;
  const double time_s = std::max(last_tick_s_, vehicle.state.time_s + (now_s - vehicle.received_s));
  const std::uint64_t version = handoffs.plans.version();
  if (version != applied_plan_) {
    const auto plan = handoffs.plans.get();
    if (plan && plan->generation == mission.generation) {
      executor.set_plan(plan->plan, time_s);
      policy_.planned(plan->plan->figures, plan->plan->figures.deliberation_s);
    }
    applied_plan_ = version;
  }
  // The paper's agent hovers from snapshot to plan (daemon.hover_while_planning).
  const std::uint64_t cycle = handoffs.planning_cycles.load();
  if (wiring_.config.daemon.hover_while_planning && handoffs.planning.load() &&
      cycle != hovered_for_cycle_) {
    executor.set_plan(nullptr, time_s);
    hovered_for_cycle_ = cycle;
  }
  const auto belief = handoffs.belief.get();
  if (!belief || belief->generation != mission.generation) return false;
  if (progress.classified.size() != mission.mission.agents.size()) return false;
  const ExecutorOutput out =
      executor.tick(time_s, vehicle.state.position, *belief->snapshot, progress);
  last_tick_s_ = time_s;
  heading_rad_ = out.command.camera_heading_rad;
  // Every tick, not only on change: the vehicle takes a stream of commands as a heartbeat.
  bus::publish(wiring_.bus, wiring_.config.daemon.channels.command,
               bridge::to_message(out.command, mission.mission, wiring_.unix_us()));
  // A request while the planner works is answered by the plan it is making.
  if (out.status.needs_replan && handoffs.plans.version() == applied_plan_ &&
      !handoffs.planning.load()) {
    if (!policy_.answers(out.status)) {
      executor.defer_replan(time_s);  // continuing is the cheaper action now
      policy_.skipped();
      handoffs.replans_skipped.fetch_add(1);
      return true;
    }
    handoffs.flight.publish(std::make_shared<const FlightHandoff>(
        FlightHandoff{continuation_of(executor, out.status),
                      out.status.mode == ExecutorMode::acting, mission.generation}));
    handoffs.replan_requested.store(true);
    handoffs.replan_cv.notify_one();
  }
  return false;
}

}  // namespace aloft::daemon
