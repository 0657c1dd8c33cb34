#include "daemon.hpp"

#include "aloft/belief/estimator.hpp"
#include "aloft/execution/deliberation_policy.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/execution/failsafe.hpp"
#include "aloft/planning/compute_aware.hpp"
#include "aloft/planning/planner_registry.hpp"
#include "aloft/planning/planning_context.hpp"
#include "bridge/command_message.hpp"
#include "bridge/monitor_messages.hpp"
#include "core/handoff.hpp"
#include "core/inputs.hpp"
#include "core/loop_timing.hpp"
#include "core/status_report.hpp"
#include "signed_bus.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

namespace aloft::daemon {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

using Steady = std::chrono::steady_clock;

// steady_clock scaled by the time scale, from the daemon's start.
class DaemonClock : public Clock {
 public:
  explicit DaemonClock(double scale) : start_(Steady::now()), scale_(scale) {}
  double now_s() const override {
    return scale_ * std::chrono::duration<double>(Steady::now() - start_).count();
  }
  Steady::time_point wall_at(double daemon_s) const {
    return start_ + std::chrono::duration_cast<Steady::duration>(
                        std::chrono::duration<double>(daemon_s / scale_));
  }
  double scale() const { return scale_; }

 private:
  Steady::time_point start_;
  double scale_;
};

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

struct BeliefHandoff {
  std::shared_ptr<const BeliefSnapshot> snapshot;
  std::uint64_t generation = 0;
};

struct PlanHandoff {
  std::shared_ptr<const Plan> plan;
  double made_s = 0.0;
  std::uint64_t generation = 0;
};

struct PlannerFigures {
  double deadline_ms = 0.0;
  double time_used_ms = 0.0;
  PlanFigures plan;  // what the replan chose and bought
};

// What the executor tells the planner of the flight when it asks for a plan: the compute-aware
// planner values continuing it (DeliberationTerms).
struct FlightHandoff {
  std::optional<Vec2> continuation;  // the end of the fly action being followed
  bool acting = false;               // an action is being followed (else the vehicle hovers)
  std::uint64_t generation = 0;
};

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

// The daemon's own hover commands take ids far above the executor's, so each is new to the
// vehicle and never collides with one of the executor's.
constexpr std::uint64_t kHoverSequenceBase = std::uint64_t{1} << 62;
constexpr double kStatusPeriod_s = 1.0;
constexpr double kBeliefPeriod_s = 0.5;
constexpr double kHealthWindow_s = 1.0;
constexpr double kEstimatorPriority = 10;  // SCHED_FIFO, where the system allows it

PlannerOptions planner_options(const AloftConfig& config) {
  return {config.planner, config.execution.arrival_tolerance_m};
}

// Why aloftd cannot fly planner.kind's planner; empty when it can. It has no truth simulator, so
// a planner that wants the truth (the oracle) is refused before anything starts.
std::string refused_planner(const AloftConfig& config) {
  if (!is_planner_name(config.planner_kind)) {
    return "planner.kind: " + unknown_planner_reason(config.planner_kind);
  }
  if (!make_planner(config.planner_kind, planner_options(config))->traits().wants_truth) return "";
  std::string flyable;
  for (const PlannerEntry& entry : planner_registry()) {
    if (entry.make(planner_options(config))->traits().wants_truth) continue;
    flyable += (flyable.empty() ? "" : ", ") + std::string(entry.name);
  }
  return "planner.kind: '" + config.planner_kind +
         "' plans on the true state of the world, which only a simulation has (aloft-bench flies "
         "it); aloftd flies " +
         flyable;
}

class Runtime {
 public:
  Runtime(const DaemonOptions& options, std::shared_ptr<spdlog::logger> log, lcm::LCM& lcm,
          bus::SignedBus& bus)
      : config_(options.config),
        seed_(options.seed),
        channels_(options.config.daemon.channels),
        log_(std::move(log)),
        lcm_(lcm),
        bus_(bus),
        clock_(options.time_scale),
        inputs_(channels_) {
    if (options.mission) inputs_.fix_mission(*options.mission, clock_.now_s());
    for (const std::string& channel : {channels_.mission, channels_.vehicle_state,
                                       channels_.detections, channels_.classification}) {
      bus_.subscribe(channel, [this](const std::string& name, const std::uint8_t* data,
                                     std::size_t size) { on_message(name, data, size); });
    }
  }

  void start() {
    // Named for top -H, gdb and perf (15 characters at most).
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "lcm-io");
      io_loop();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "estimator");
      estimator_loop();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "planner");
      planner_loop();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "executor");
      executor_loop();
    });
  }

  void stop() {
    g_stop.store(true);
    replan_cv_.notify_all();
    for (std::thread& thread : threads_) thread.join();
    threads_.clear();
  }

  const DaemonClock& clock() const { return clock_; }
  bool mission_loaded() const { return inputs_.mission() != nullptr; }

  // Every loop has beaten within `limit_s` of wall time.
  bool all_alive(double limit_s) const {
    const double now = clock_.now_s();
    for (const auto* beat : {&io_beat_, &estimator_beat_, &planner_beat_, &executor_beat_}) {
      if ((now - beat->load()) / clock_.scale() > limit_s) return false;
    }
    return true;
  }

 private:
  template <typename Message>
  void publish(const std::string& channel, const Message& message) {
    bus_.publish(channel, message);  // SignedBus serialises the publishers
  }

  // What SignedBus let through: the payload, its signature trailer cut off.
  void on_message(const std::string& channel, const std::uint8_t* data, std::size_t size) {
    inputs_.file(channel, data, static_cast<int>(size), clock_.now_s());
    messages_.fetch_add(1);
  }

  // The absolute-schedule loop of daemon/README.md, Threads: wake at start + k · period; an overrun
  // skips the missed wakes and counts them. Publishes its health figures every kHealthWindow_s.
  template <typename Body>
  void fixed_rate(double rate_hz, std::atomic<double>& beat, Latest<LoopHealth>& health,
                  Body body) {
    const double period_s = 1.0 / rate_hz;
    double scheduled = clock_.now_s();
    LoopTiming timing(scheduled);
    double next_window = scheduled + kHealthWindow_s;
    double next_error_log = -std::numeric_limits<double>::infinity();
    long errors_unlogged = 0;
    while (!g_stop.load()) {
      std::this_thread::sleep_until(clock_.wall_at(scheduled));
      const double woke = clock_.now_s();
      timing.record_wake(scheduled, woke);
      beat.store(woke);
      try {
        body(woke);
      } catch (const std::exception& error) {
        // A cycle that fails fails again next period: one line a second, with the count.
        ++errors_unlogged;
        if (woke >= next_error_log) {
          log_->error("{} ({} failed cycle(s) since the last such line)", error.what(),
                      errors_unlogged);
          errors_unlogged = 0;
          next_error_log = woke + 1.0;
        }
      }
      const double done = clock_.now_s();
      const NextWake next = next_wake(scheduled, period_s, done);
      timing.record_overruns(next.skipped);
      scheduled = next.at_s;
      if (done >= next_window) {
        health.publish(std::make_shared<const LoopHealth>(timing.take_window(done)));
        next_window = done + kHealthWindow_s;
      }
    }
  }

  void io_loop() {
    while (!g_stop.load()) {
      io_beat_.store(clock_.now_s());
      lcm_.handleTimeout(50);
    }
  }

  void estimator_loop() {
    sched_param priority{};
    priority.sched_priority = static_cast<int>(kEstimatorPriority);
    if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority)) {
      log_->warn("estimator: no realtime priority ({}); running at normal priority",
                 std::strerror(error));
    } else {
      log_->info("estimator: SCHED_FIFO priority {}", priority.sched_priority);
    }
    Rng rng = Rng(seed_).split(1);
    std::optional<Estimator> estimator;
    std::uint64_t generation = 0;
    double last_frame_s = 0.0, next_belief_s = 0.0;
    fixed_rate(
        config_.daemon.estimator_rate_hz, estimator_beat_, estimator_health_, [&](double now) {
          const std::shared_ptr<const LoadedMission> mission = inputs_.mission();
          if (!mission) return;
          if (!estimator || generation != mission->generation) {
            estimator.emplace(mission->mission, rng, config_.filter);
            generation = mission->generation;
            last_frame_s = 0.0;
            belief_.publish(std::make_shared<const BeliefHandoff>(
                BeliefHandoff{estimator->snapshot(), generation}));
            log_->info("estimator: {} filters for mission '{}'", mission->mission.agents.size(),
                       mission->mission.name);
          }
          bool ticked = false;
          for (const SensorFrame& frame : inputs_.take_frames()) {
            double dt = frame.time_s - last_frame_s;
            if (dt < -kVehicleRestart_s) {
              // The vehicle's clock went back: a restarted sim or vehicle. Carry on from its time.
              log_->warn("estimator: sensor time went back from {:.2f} s to {:.2f} s; resyncing",
                         last_frame_s, frame.time_s);
              dt = 0.0;
            } else if (!(dt >= 0.0)) {
              continue;  // a frame out of order: the belief has moved past it
            }
            estimator->tick(dt, frame.camera, frame.detections, rng);
            last_frame_s = frame.time_s;
            ticked = true;
          }
          if (ticked) {
            belief_.publish(std::make_shared<const BeliefHandoff>(
                BeliefHandoff{estimator->snapshot(), generation}));
          }
          if (now >= next_belief_s) {
            next_belief_s = now + kBeliefPeriod_s;
            const belief_t message =
                bridge::to_message(*belief_.get()->snapshot, inputs_.progress(), utime_now());
            publish(channels_.belief, message);
          }
        });
  }

  void planner_loop() {
    Rng rng = Rng(seed_).split(2);
    // planner.kind's planner; run_daemon has refused one aloftd cannot fly.
    const std::unique_ptr<Planner> planner =
        make_planner(config_.planner_kind, planner_options(config_));
    std::unique_ptr<PlanningContext> context;
    std::uint64_t generation = 0, sequence = 0;
    double last_plan_s = -std::numeric_limits<double>::infinity();
    std::optional<double> selection_s_per_point;  // the last plan's, for the compute-aware planner
    while (!g_stop.load()) {
      const double now = clock_.now_s();
      planner_beat_.store(now);
      const auto mission = inputs_.mission();
      const auto belief = belief_.get();
      const auto vehicle = inputs_.vehicle();
      const bool requested = replan_requested_.load();
      // The compute-aware planner plans when the executor asks: its T_r ticks are the executor's,
      // which the meta level may let pass (DeliberationPolicy). It plans unasked once the last
      // plan is half as old as the plan-stale failsafe allows: a hovering failsafe does not tick
      // the executor, so only a new plan ends it.
      const double unasked_after_s = planner->traits().compute_aware
                                         ? 0.5 * config_.daemon.plan_stale_s
                                         : config_.planner.replan_period_s;
      const bool due = requested || now - last_plan_s >= unasked_after_s;
      if (!mission || !belief || belief->generation != mission->generation || !vehicle || !due) {
        std::unique_lock lock(replan_mutex_);
        replan_cv_.wait_for(lock, std::chrono::milliseconds(20));
        continue;
      }
      replan_requested_.store(false);
      try {
        if (!context || generation != mission->generation) {
          context = std::make_unique<PlanningContext>(mission->mission, config_.planner);
          generation = mission->generation;
          // The roadmap is built once per mission (≤ 0.6 s for the largest valid one,
          // docs/limits.md): a beat between it and the replan's deadline.
          planner_beat_.store(clock_.now_s());
        }
        const MissionProgress progress = inputs_.progress();
        if (progress.classified.size() != mission->mission.agents.size()) continue;
        const double time_s = vehicle->state.time_s + (now - vehicle->received_s);
        planning_.store(true);
        ++planning_cycles_;
        const Deadline deadline = Deadline::after(clock_, config_.daemon.planner_deadline_s);
        auto plan = std::make_shared<const Plan>(
            planner->plan({*context, *belief->snapshot, vehicle->state.position, time_s, progress,
                           flight_terms(mission->generation, selection_s_per_point), deadline},
                          rng));
        planning_.store(false);
        const double done = clock_.now_s();
        const PlanFigures& bought = plan->figures;
        if (bought.selection_s > 0.0 && bought.n_pg_used > 0) {
          selection_s_per_point = bought.selection_s / bought.n_pg_used;
        }
        log_->debug(
            "plan {}: depth {}, N_obs {}, N_pfs {}, {} points, {} iteration(s), stopped "
            "({}), {:.1f} ms{}",
            sequence + 1, bought.depth_reached, bought.n_obs_used, bought.n_pfs_used,
            bought.n_pg_used, bought.iterations, growth_stop_name(bought.stop), 1e3 * (done - now),
            bought.kept ? ", continues the flown plan" : "");
        plans_.publish(std::make_shared<const PlanHandoff>(PlanHandoff{plan, done, generation}));
        // A request made before this plan was published is answered by it.
        replan_requested_.store(false);
        plans_made_.fetch_add(1);
        last_plan_s = done;
        planner_figures_.publish(std::make_shared<const PlannerFigures>(PlannerFigures{
            1e3 * config_.daemon.planner_deadline_s, 1e3 * (done - now), plan->figures}));
        const plan_t message =
            bridge::to_message(*plan, mission->mission,
                               {static_cast<std::int64_t>(++sequence), time_s, 1e3 * (done - now),
                                1e3 * config_.daemon.planner_deadline_s},
                               utime_now());
        publish(channels_.plan, message);
      } catch (const std::exception& error) {
        planning_.store(false);
        log_->error("planner: {}", error.what());
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      }
    }
  }

  // The compute-aware planner's terms: the clock is the time model (the deadline's), the flight as
  // the executor last described it when it asked.
  DeliberationTerms flight_terms(std::uint64_t generation,
                                 const std::optional<double>& selection_s_per_point) const {
    DeliberationTerms terms;
    const auto flight = flight_.get();
    const bool current = flight && flight->generation == generation;
    terms.hovering = config_.daemon.hover_while_planning || !current || !flight->acting;
    if (current) terms.continuation = flight->continuation;
    terms.selection_s_per_point = selection_s_per_point;
    return terms;
  }

  void executor_loop() {
    Failsafe failsafe({config_.daemon.vehicle_stale_s, config_.daemon.plan_stale_s});
    std::optional<Executor> executor;
    std::uint64_t generation = 0, applied_plan = 0, hover_sequence = kHoverSequenceBase;
    std::uint64_t hovered_for_cycle = 0;
    double last_tick_s = -std::numeric_limits<double>::infinity(), next_status_s = 0.0;
    double last_heading_rad = 0.0;
    std::int64_t invalid_reported = 0, restarts_reported = 0;
    DeliberationPolicy policy(config_.planner);
    double last_deferral_s = -std::numeric_limits<double>::infinity();
    fixed_rate(config_.daemon.executor_rate_hz, executor_beat_, executor_health_, [&](double now) {
      const auto mission = inputs_.mission();
      if (mission && (!executor || generation != mission->generation)) {
        ExecutorOptions options = executor_options(config_);
        // The vehicle refuses sequence ids that go back: the new executor goes on from the old.
        if (executor) options.first_sequence = executor->next_sequence();
        executor.emplace(mission->mission, options);
        policy = DeliberationPolicy(config_.planner);
        last_deferral_s = -std::numeric_limits<double>::infinity();
        generation = mission->generation;
        applied_plan = plans_.version();
        last_tick_s = -std::numeric_limits<double>::infinity();
      }
      const auto vehicle = inputs_.vehicle();
      const MissionProgress progress = inputs_.progress();
      const auto plan = plans_.get();
      const bool plan_of_mission = plan && mission && plan->generation == mission->generation;
      FailsafeInputs in;
      in.now_s = now;
      in.mission_loaded = mission != nullptr;
      in.mission_loaded_s = mission ? mission->loaded_s : 0.0;
      in.mission_finished = progress.finished;
      if (vehicle) in.last_vehicle_state_s = vehicle->received_s;
      // A T_r tick let pass keeps the plan in force: it was judged then, so it is as fresh.
      if (plan_of_mission) in.last_plan_s = std::max(plan->made_s, last_deferral_s);
      const FailsafeReport report = failsafe.update(in);
      if (report.changed) {
        if (report.action == FailsafeAction::follow_plan)
          log_->info("failsafe: cleared, nominal");
        else if (report.state == FailsafeState::finished)
          log_->info("mission finished");
        else
          log_->warn("failsafe: {} ({})", to_string(report.state), report.reason);
      }
      if (report.action == FailsafeAction::hover && mission) {
        if (report.changed) ++hover_sequence;
        Command hover;
        hover.sequence = hover_sequence;
        hover.action = Action::hover;
        hover.camera_heading_rad = last_heading_rad;
        publish(channels_.command, bridge::to_message(hover, mission->mission, utime_now()));
      } else if (report.action == FailsafeAction::follow_plan) {
        if (follow(*executor, policy, *mission, *vehicle, progress, now, applied_plan,
                   hovered_for_cycle, last_tick_s, last_heading_rad)) {
          last_deferral_s = now;
        }
      }
      // At 1 Hz, and at once when the failsafe changes: monitors hear of it within a tick.
      if (now >= next_status_s || report.changed) {
        if (now >= next_status_s) next_status_s = now + kStatusPeriod_s;
        publish_status(report, now, invalid_reported, restarts_reported);
      }
    });
  }

  // Follows the plan one tick; true when it let a T_r tick pass instead of asking for a plan.
  bool follow(Executor& executor, DeliberationPolicy& policy, const LoadedMission& mission,
              const TimedVehicleState& vehicle, const MissionProgress& progress, double now,
              std::uint64_t& applied_plan, std::uint64_t& hovered_for_cycle, double& last_tick_s,
              double& heading_rad) {
    const double time_s = std::max(last_tick_s, vehicle.state.time_s + (now - vehicle.received_s));
    const std::uint64_t version = plans_.version();
    if (version != applied_plan) {
      const auto plan = plans_.get();
      if (plan && plan->generation == mission.generation) {
        executor.set_plan(plan->plan, time_s);
        policy.planned(plan->plan->figures, plan->plan->figures.deliberation_s);
      }
      applied_plan = version;
    }
    // The paper's agent hovers from snapshot to plan (daemon.hover_while_planning).
    const std::uint64_t cycle = planning_cycles_.load();
    if (config_.daemon.hover_while_planning && planning_.load() && cycle != hovered_for_cycle) {
      executor.set_plan(nullptr, time_s);
      hovered_for_cycle = cycle;
    }
    const auto belief = belief_.get();
    if (!belief || belief->generation != mission.generation) return false;
    if (progress.classified.size() != mission.mission.agents.size()) return false;
    const ExecutorOutput out =
        executor.tick(time_s, vehicle.state.position, *belief->snapshot, progress);
    last_tick_s = time_s;
    heading_rad = out.command.camera_heading_rad;
    // Every tick, not only on change: the vehicle takes a stream of commands as a heartbeat.
    publish(channels_.command, bridge::to_message(out.command, mission.mission, utime_now()));
    // A request while the planner works is answered by the plan it is making.
    if (out.status.needs_replan && plans_.version() == applied_plan && !planning_.load()) {
      if (!policy.answers(out.status)) {
        executor.defer_replan(time_s);  // continuing is the cheaper action now
        policy.skipped();
        replans_skipped_.fetch_add(1);
        return true;
      }
      flight_.publish(std::make_shared<const FlightHandoff>(
          FlightHandoff{continuation_of(executor, out.status),
                        out.status.mode == ExecutorMode::acting, mission.generation}));
      replan_requested_.store(true);
      replan_cv_.notify_one();
    }
    return false;
  }

  void publish_status(const FailsafeReport& failsafe, double now, std::int64_t& invalid_reported,
                      std::int64_t& restarts_reported) {
    const double elapsed_s = std::max(1e-3, now - last_status_s_);
    last_status_s_ = now;
    StatusReport report;
    const auto health_of = [](const Latest<LoopHealth>& latest) {
      const auto health = latest.get();
      return health ? *health : LoopHealth{};
    };
    LoopHealth io;
    const std::int64_t messages = messages_.exchange(0);
    io.rate_hz = static_cast<double>(messages) / elapsed_s;  // messages handled a second
    LoopHealth planner;  // anytime, not fixed-rate: its rate is plans made a second
    planner.rate_hz = static_cast<double>(plans_made_.exchange(0)) / elapsed_s;
    report.threads = {{"lcm-io", io},
                      {"estimator", health_of(estimator_health_)},
                      {"planner", planner},
                      {"executor", health_of(executor_health_)}};
    if (const auto figures = planner_figures_.get()) {
      report.planner_deadline_ms = figures->deadline_ms;
      report.planner_time_used_ms = figures->time_used_ms;
      report.planner_depth_reached = figures->plan.depth_reached;
      report.planner_n_obs = figures->plan.n_obs_used;
      report.planner_n_search_particles = figures->plan.n_pfs_used;
      report.planner_n_points = figures->plan.n_pg_used;
      report.planner_plan_kept = figures->plan.kept;
      report.planner_growth_stop = figures->plan.stop;
    }
    const InputCounters counters = inputs_.counters();
    report.inbox_drops = counters.frame_drops;
    report.invalid_messages = counters.invalid;
    report.oversized_messages = counters.oversized;
    report.input_failures = counters.input_failures;
    report.implausible_vehicle_states = counters.implausible_vehicle_states;
    report.missions_held_off = counters.missions_held_off;
    report.missions_installed = counters.missions_installed;
    report.planner_replans_skipped = replans_skipped_.load();
    const bus::BusCounts bus_counts = bus_.counts();
    report.bus_verified = bus_.signing();
    report.bus_unsigned = bus_counts.total.unsigned_messages;
    report.bus_bad_signature = bus_counts.total.bad_signature;
    report.bus_replayed = bus_counts.total.replayed;
    report.failsafe = failsafe.state;
    report.failsafe_reason = failsafe.reason;
    report.uptime_s = now;
    publish(channels_.status, to_message(report, utime_now()));
    // Invalid input is logged once a status period at most, however much of it comes.
    if (counters.invalid > invalid_reported) {
      log_->warn("{} invalid message(s) dropped in the last {:.1f} s; the last: {}",
                 counters.invalid - invalid_reported, elapsed_s, counters.last_invalid);
      invalid_reported = counters.invalid;
    }
    // Dropped bus messages likewise: one line a status period, by channel, however many come.
    if (bus_counts.total.dropped() > bus_reported_.total.dropped()) {
      log_->warn("bus: {} message(s) dropped in the last {:.1f} s: {}",
                 bus_counts.total.dropped() - bus_reported_.total.dropped(), elapsed_s,
                 bus::describe_drops(bus_reported_, bus_counts));
      bus_reported_ = bus_counts;
    }
    if (counters.vehicle_restarts > restarts_reported) {
      log_->warn(
          "the vehicle restarted ({}): its mission begins again as a new run, belief, "
          "plan and progress afresh",
          counters.last_restart);
      restarts_reported = counters.vehicle_restarts;
    }
    log_input_refusals(counters, elapsed_s);
  }

  // Refusals on top of decoding (core/inputs.hpp), once a status period at most.
  void log_input_refusals(const InputCounters& counters, double elapsed_s) {
    InputCounters& logged = inputs_reported_;
    if (counters.missions_installed > logged.missions_installed) {
      log_->info("mission {} installed ({} install(s) in the last {:.1f} s)", counters.last_install,
                 counters.missions_installed - logged.missions_installed, elapsed_s);
    }
    if (counters.implausible_vehicle_states > logged.implausible_vehicle_states) {
      log_->warn("{} implausible vehicle state(s) refused in the last {:.1f} s; the last: {}",
                 counters.implausible_vehicle_states - logged.implausible_vehicle_states, elapsed_s,
                 counters.last_implausible);
    }
    if (counters.missions_held_off > logged.missions_held_off) {
      log_->warn(
          "{} new mission(s) held off in the last {:.1f} s: a mission is installed at "
          "most once in {:.0f} s of daemon time",
          counters.missions_held_off - logged.missions_held_off, elapsed_s, kMissionHoldOff_s);
    }
    logged = counters;
  }

  const AloftConfig& config_;
  const std::uint64_t seed_;
  const ChannelNames channels_;
  std::shared_ptr<spdlog::logger> log_;
  lcm::LCM& lcm_;
  bus::SignedBus& bus_;
  DaemonClock clock_;
  DaemonInputs inputs_;

  Latest<BeliefHandoff> belief_;
  Latest<PlanHandoff> plans_;
  Latest<PlannerFigures> planner_figures_;
  Latest<FlightHandoff> flight_;
  std::atomic<std::int64_t> replans_skipped_{0};
  Latest<LoopHealth> estimator_health_, executor_health_;
  std::atomic<bool> replan_requested_{false};
  std::atomic<bool> planning_{false};
  std::atomic<std::uint64_t> planning_cycles_{0};
  std::atomic<std::int64_t> messages_{0};
  std::atomic<std::int64_t> plans_made_{0};
  double last_status_s_ = 0.0;     // executor thread only
  bus::BusCounts bus_reported_;    // executor thread only: the counts last logged
  InputCounters inputs_reported_;  // executor thread only: the input counters last logged
  std::mutex replan_mutex_;
  std::condition_variable replan_cv_;
  std::atomic<double> io_beat_{0.0}, estimator_beat_{0.0}, planner_beat_{0.0}, executor_beat_{0.0};
  std::vector<std::thread> threads_;
};

}  // namespace

int run_daemon(const DaemonOptions& options, const std::shared_ptr<spdlog::logger>& log,
               double max_runtime_s) {
  if (const std::string refused = refused_planner(options.config); !refused.empty()) {
    log->critical("{}", refused);
    return 2;
  }
  lcm::LCM lcm(options.lcm_url);
  if (!lcm.good()) {
    log->critical("cannot start LCM on '{}'", options.lcm_url);
    return 1;
  }
  bus::SignedBus bus(lcm, options.bus_key, options.bus_link_id);
  if (bus.signing()) {
    log->info(
        "bus signed (link id {}): unsigned, wrongly signed and replayed messages are "
        "dropped and counted",
        options.bus_link_id);
  } else {
    log->warn(
        "NO --bus-key: the LCM bus is OPEN, anyone on it can steer or end the mission "
        "(give --bus-key FILE to sign and verify; docs/bus-signing.md)");
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  Runtime runtime(options, log, lcm, bus);
  runtime.start();
  log->info("aloftd up on LCM '{}' (time scale {}), {}", options.lcm_url, options.time_scale,
            options.mission ? "mission from file"
                            : "waiting for a mission on " + options.config.daemon.channels.mission);

  std::uint64_t watchdog_us = 0;
  const bool watchdog = sd_watchdog_enabled(0, &watchdog_us) > 0;
  const double watchdog_s = static_cast<double>(watchdog_us) * 1e-6;
  // A planning cycle holds its thread up to the deadline and point selection; the others beat
  // every period. Twice the watchdog's half interval, or 5 s without one.
  const double alive_limit_s = watchdog ? watchdog_s : 5.0;
  bool ready = false;
  while (!g_stop.load() && runtime.clock().now_s() < max_runtime_s) {
    if (!ready && runtime.mission_loaded()) {
      sd_notify(0, "READY=1\nSTATUS=mission loaded, flying");
      log->info("ready: mission loaded");
      ready = true;
    }
    if (watchdog && runtime.all_alive(alive_limit_s)) sd_notify(0, "WATCHDOG=1");
    std::this_thread::sleep_for(std::chrono::duration<double>(watchdog ? watchdog_s / 4 : 0.1));
  }
  sd_notify(0, "STOPPING=1");
  runtime.stop();
  log->info("aloftd stopped");
  return 0;
}

}  // namespace aloft::daemon
