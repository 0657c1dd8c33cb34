// ALOFT_STATUS's content as plain data, gathered by aloftd's status publisher at 1 Hz from what
// each loop hands it, and its encoding. Pure; the publisher's thread.
#pragma once

#include "aloft/execution/failsafe.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/status_t.hpp"
#include "core/loop_timing.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aloft::daemon {

struct ThreadHealth {
  std::string name;  // "lcm-io", "estimator", "planner", "executor"
  LoopHealth health;
};

struct StatusReport {
  std::vector<ThreadHealth> threads;
  double planner_deadline_ms = 0.0;  // of the last planning cycle
  double planner_time_used_ms = 0.0;
  int planner_depth_reached = 0;
  // The last replan's choices (PlanFigures: n_obs_used, n_pfs_used, n_pg_used, kept, stop).
  int planner_n_obs = 0;
  int planner_n_search_particles = 0;
  int planner_n_points = 0;
  bool planner_plan_kept = false;
  GrowthStop planner_growth_stop = GrowthStop::fixed;  // as plan_t's GROWTH_* on the wire
  std::int64_t planner_replans_skipped = 0;  // T_r ticks let pass without replanning, since start
  std::int64_t inbox_drops = 0;              // since start
  std::int64_t invalid_messages = 0;         // since start
  // Signed LCM: whether the bus is verified, and what bus::SignedBus dropped, since start.
  bool bus_verified = false;
  std::int64_t bus_unsigned = 0;
  std::int64_t bus_bad_signature = 0;
  std::int64_t bus_replayed = 0;
  // Refused on top of decoding (core/inputs.hpp's InputCounters), since start.
  std::int64_t oversized_messages = 0;
  std::int64_t input_failures = 0;
  std::int64_t implausible_vehicle_states = 0;
  std::int64_t missions_held_off = 0;
  std::int64_t missions_installed = 0;
  FailsafeState failsafe = FailsafeState::no_mission;
  std::string failsafe_reason;  // FailsafeReport::reason
  double uptime_s = 0.0;
};

// FAILSAFE_* of status_t for a failsafe state (nominal: FAILSAFE_NONE).
std::int32_t failsafe_code(FailsafeState state);

// failsafe_state: the state's name, then the reason when there is one ("vehicle_stale: vehicle
// state 0.8 s old").
status_t to_message(const StatusReport& report, std::int64_t utime);

}  // namespace aloft::daemon
