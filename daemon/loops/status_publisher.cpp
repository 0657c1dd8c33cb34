#include "loops/status_publisher.hpp"

#include "core/status_report.hpp"
#include "signed_bus.hpp"

#include <algorithm>

namespace aloft::daemon {

StatusPublisher::StatusPublisher(LoopWiring wiring) : wiring_(std::move(wiring)) {}

void StatusPublisher::cycle(double now_s, const FailsafeReport& failsafe) {
  // At 1 Hz, and at once when the failsafe changes: monitors hear of it within a tick.
  if (now_s >= next_status_s_ || failsafe.changed) {
    if (now_s >= next_status_s_) next_status_s_ = now_s + kStatusPeriod_s;
    publish(failsafe, now_s);
  }
}

void StatusPublisher::publish(const FailsafeReport& failsafe, double now_s) {
  LoopHandoffs& handoffs = wiring_.handoffs;
  spdlog::logger& log = *wiring_.log;
  const double elapsed_s = std::max(1e-3, now_s - last_status_s_);
  last_status_s_ = now_s;
  StatusReport report;
  const auto health_of = [](const Latest<LoopHealth>& latest) {
    const auto health = latest.get();
    return health ? *health : LoopHealth{};
  };
  LoopHealth io;
  const std::int64_t messages = handoffs.messages.exchange(0);
  io.rate_hz = static_cast<double>(messages) / elapsed_s;  // messages handled a second
  LoopHealth planner;  // anytime, not fixed-rate: its rate is plans made a second
  planner.rate_hz = static_cast<double>(handoffs.plans_made.exchange(0)) / elapsed_s;
  report.threads = {{"lcm-io", io},
                    {"estimator", health_of(handoffs.estimator_health)},
                    {"planner", planner},
                    {"executor", health_of(handoffs.executor_health)}};
  if (const auto figures = handoffs.planner_figures.get()) {
    report.planner_deadline_ms = figures->deadline_ms;
    report.planner_time_used_ms = figures->time_used_ms;
    report.planner_depth_reached = figures->plan.depth_reached;
    report.planner_n_obs = figures->plan.n_obs_used;
    report.planner_n_search_particles = figures->plan.n_pfs_used;
    report.planner_n_points = figures->plan.n_pg_used;
    report.planner_plan_kept = figures->plan.kept;
    report.planner_growth_stop = figures->plan.stop;
  }
  const InputCounters counters = wiring_.inputs.counters();
  report.inbox_drops = counters.frame_drops;
  report.invalid_messages = counters.invalid;
  report.oversized_messages = counters.oversized;
  report.input_failures = counters.input_failures;
  report.implausible_vehicle_states = counters.implausible_vehicle_states;
  report.missions_held_off = counters.missions_held_off;
  report.missions_installed = counters.missions_installed;
  report.planner_replans_skipped = handoffs.replans_skipped.load();
  const bus::BusCounts bus_counts = wiring_.bus.counts();
  report.bus_verified = wiring_.bus.signing();
  report.bus_unsigned = bus_counts.total.unsigned_messages;
  report.bus_bad_signature = bus_counts.total.bad_signature;
  report.bus_replayed = bus_counts.total.replayed;
  report.failsafe = failsafe.state;
  report.failsafe_reason = failsafe.reason;
  report.uptime_s = now_s;
  bus::publish(wiring_.bus, wiring_.config.daemon.channels.status,
               to_message(report, wiring_.unix_us()));
  // Invalid input is logged once a status period at most, however much of it comes.
  if (counters.invalid > invalid_reported_) {
    log.warn("{} invalid message(s) dropped in the last {:.1f} s; the last: {}",
             counters.invalid - invalid_reported_, elapsed_s, counters.last_invalid);
    invalid_reported_ = counters.invalid;
  }
  // Dropped bus messages likewise: one line a status period, by channel, however many come.
  if (bus_counts.total.dropped() > bus_reported_.total.dropped()) {
    log.warn("bus: {} message(s) dropped in the last {:.1f} s: {}",
             bus_counts.total.dropped() - bus_reported_.total.dropped(), elapsed_s,
             bus::describe_drops(bus_reported_, bus_counts));
    bus_reported_ = bus_counts;
  }
  if (counters.vehicle_restarts > restarts_reported_) {
    log.warn(
        "the vehicle restarted ({}): its mission begins again as a new run, belief, "
        "plan and progress afresh",
        counters.last_restart);
    restarts_reported_ = counters.vehicle_restarts;
  }
  log_input_refusals(counters, elapsed_s);
}

void StatusPublisher::log_input_refusals(const InputCounters& counters, double elapsed_s) {
  spdlog::logger& log = *wiring_.log;
  InputCounters& logged = inputs_reported_;
  if (counters.missions_installed > logged.missions_installed) {
    log.info("mission {} installed ({} install(s) in the last {:.1f} s)", counters.last_install,
             counters.missions_installed - logged.missions_installed, elapsed_s);
  }
  if (counters.implausible_vehicle_states > logged.implausible_vehicle_states) {
    log.warn("{} implausible vehicle state(s) refused in the last {:.1f} s; the last: {}",
             counters.implausible_vehicle_states - logged.implausible_vehicle_states, elapsed_s,
             counters.last_implausible);
  }
  if (counters.missions_held_off > logged.missions_held_off) {
    log.warn(
        "{} new mission(s) held off in the last {:.1f} s: a mission is installed at "
        "most once in {:.0f} s of daemon time",
        counters.missions_held_off - logged.missions_held_off, elapsed_s, kMissionHoldOff_s);
  }
  logged = counters;
}

}  // namespace aloft::daemon
