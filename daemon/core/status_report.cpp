#include "core/status_report.hpp"

namespace aloft::daemon {

std::int32_t failsafe_code(FailsafeState state) {
  switch (state) {
    case FailsafeState::nominal: return status_t::FAILSAFE_NONE;
    case FailsafeState::no_mission: return status_t::FAILSAFE_NO_MISSION;
    case FailsafeState::vehicle_stale: return status_t::FAILSAFE_VEHICLE_STALE;
    case FailsafeState::plan_stale: return status_t::FAILSAFE_PLAN_STALE;
    case FailsafeState::finished: return status_t::FAILSAFE_FINISHED;
  }
  return status_t::FAILSAFE_NONE;
}

status_t to_message(const StatusReport& report, std::int64_t utime) {
  status_t out;
  out.utime = utime;
  for (const ThreadHealth& thread : report.threads) {
    thread_status_t t;
    t.name = thread.name;
    t.rate_hz = thread.health.rate_hz;
    t.jitter_p50_ms = thread.health.jitter_p50_ms;
    t.jitter_p99_ms = thread.health.jitter_p99_ms;
    t.jitter_max_ms = thread.health.jitter_max_ms;
    t.overruns = thread.health.overruns;
    out.threads.push_back(std::move(t));
  }
  out.num_threads = static_cast<std::int32_t>(out.threads.size());
  out.planner_deadline_ms = report.planner_deadline_ms;
  out.planner_time_used_ms = report.planner_time_used_ms;
  out.planner_depth_reached = report.planner_depth_reached;
  out.inbox_drops = report.inbox_drops;
  out.invalid_messages = report.invalid_messages;
  out.failsafe_code = failsafe_code(report.failsafe);
  out.failsafe_state = to_string(report.failsafe);
  if (!report.failsafe_reason.empty()) out.failsafe_state += ": " + report.failsafe_reason;
  out.uptime_s = report.uptime_s;
  out.planner_n_obs = report.planner_n_obs;
  out.planner_n_search_particles = report.planner_n_search_particles;
  out.planner_n_points = report.planner_n_points;
  out.planner_plan_kept = report.planner_plan_kept;
  // Numbered alike (tests/unit/lcmtypes_roundtrip_test.cpp checks).
  out.planner_growth_stop = static_cast<std::int32_t>(report.planner_growth_stop);
  out.planner_replans_skipped = report.planner_replans_skipped;
  out.bus_verified = report.bus_verified;
  out.bus_unsigned = report.bus_unsigned;
  out.bus_bad_signature = report.bus_bad_signature;
  out.bus_replayed = report.bus_replayed;
  out.oversized_messages = report.oversized_messages;
  out.input_failures = report.input_failures;
  out.implausible_vehicle_states = report.implausible_vehicle_states;
  out.missions_held_off = report.missions_held_off;
  out.missions_installed = report.missions_installed;
  return out;
}

}  // namespace aloft::daemon
