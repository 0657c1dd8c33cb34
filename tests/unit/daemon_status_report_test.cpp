// ALOFT_STATUS's encoding (daemon/core/status_report.*): every field lands where monitors read it,
// through the wire (the last replan's choices with plan_t's GROWTH_* codes), and every failsafe
// state has its code.
#include "core/status_report.hpp"

#include "aloft/plan_t.hpp"
#include "lcm_codec.hpp"

#include <gtest/gtest.h>

#include <set>
#include <vector>

namespace aloft::daemon {
namespace {

TEST(StatusReport, EveryFieldSurvivesTheWire) {
  StatusReport report;
  LoopHealth estimator;
  estimator.rate_hz = 10.0;
  estimator.jitter_p50_ms = 0.1;
  estimator.jitter_p99_ms = 0.4;
  estimator.jitter_max_ms = 0.9;
  estimator.overruns = 2;
  report.threads = {{"estimator", estimator}, {"executor", {}}};
  report.planner_deadline_ms = 500.0;
  report.planner_time_used_ms = 123.0;
  report.planner_depth_reached = 2;
  report.inbox_drops = 4;
  report.invalid_messages = 1000;
  report.failsafe = FailsafeState::vehicle_stale;
  report.failsafe_reason = "vehicle state 0.8 s old";
  report.uptime_s = 61.5;
  report.planner_n_obs = 3;
  report.planner_n_search_particles = 40;
  report.planner_n_points = 7;
  report.planner_plan_kept = true;
  report.planner_growth_stop = GrowthStop::value;
  report.planner_replans_skipped = 0x100000005LL;  // needs more than 32 bits
  report.bus_verified = true;
  report.bus_unsigned = 11;
  report.bus_bad_signature = 12;
  report.bus_replayed = 13;
  report.oversized_messages = 21;
  report.input_failures = 22;
  report.implausible_vehicle_states = 23;
  report.missions_held_off = 24;
  report.missions_installed = 25;
  const status_t message = to_message(report, 99);
  const bus::DecodeResult<status_t> wire = bus::decode<status_t>(bus::encode(message));
  ASSERT_TRUE(wire) << wire.reason();
  const status_t& back = *wire.message;
  EXPECT_EQ(back.utime, 99);
  ASSERT_EQ(back.num_threads, 2);
  EXPECT_EQ(back.threads[0].name, "estimator");
  EXPECT_EQ(back.threads[0].rate_hz, 10.0);
  EXPECT_EQ(back.threads[0].jitter_p99_ms, 0.4);
  EXPECT_EQ(back.threads[0].jitter_max_ms, 0.9);
  EXPECT_EQ(back.threads[0].overruns, 2);
  EXPECT_EQ(back.threads[1].name, "executor");
  EXPECT_EQ(back.planner_deadline_ms, 500.0);
  EXPECT_EQ(back.planner_time_used_ms, 123.0);
  EXPECT_EQ(back.planner_depth_reached, 2);
  EXPECT_EQ(back.inbox_drops, 4);
  EXPECT_EQ(back.invalid_messages, 1000);
  EXPECT_EQ(back.failsafe_code, status_t::FAILSAFE_VEHICLE_STALE);
  EXPECT_EQ(back.failsafe_state, "vehicle_stale: vehicle state 0.8 s old");
  EXPECT_EQ(back.uptime_s, 61.5);
  EXPECT_EQ(back.planner_n_obs, 3);
  EXPECT_EQ(back.planner_n_search_particles, 40);
  EXPECT_EQ(back.planner_n_points, 7);
  EXPECT_TRUE(back.planner_plan_kept);
  EXPECT_EQ(back.planner_growth_stop, plan_t::GROWTH_VALUE);
  EXPECT_EQ(back.planner_replans_skipped, 0x100000005LL);
  EXPECT_TRUE(back.bus_verified);
  EXPECT_EQ(back.bus_unsigned, 11);
  EXPECT_EQ(back.bus_bad_signature, 12);
  EXPECT_EQ(back.bus_replayed, 13);
  EXPECT_EQ(back.oversized_messages, 21);
  EXPECT_EQ(back.input_failures, 22);
  EXPECT_EQ(back.implausible_vehicle_states, 23);
  EXPECT_EQ(back.missions_held_off, 24);
  EXPECT_EQ(back.missions_installed, 25);
}

TEST(StatusReport, BeforeAnyReplanThePlannersChoicesAreZero) {
  const status_t message = to_message(StatusReport{}, 0);
  EXPECT_EQ(message.planner_n_obs, 0);
  EXPECT_EQ(message.planner_n_search_particles, 0);
  EXPECT_EQ(message.planner_n_points, 0);
  EXPECT_FALSE(message.planner_plan_kept);
  EXPECT_EQ(message.planner_growth_stop, plan_t::GROWTH_FIXED);
  EXPECT_EQ(message.planner_replans_skipped, 0);
}

TEST(StatusReport, EachFailsafeStateHasItsOwnCodeAndNominalIsNone) {
  std::set<std::int32_t> codes;
  for (const FailsafeState state :
       {FailsafeState::no_mission, FailsafeState::finished, FailsafeState::vehicle_stale,
        FailsafeState::plan_stale, FailsafeState::nominal}) {
    codes.insert(failsafe_code(state));
  }
  EXPECT_EQ(codes.size(), 5u);
  EXPECT_EQ(failsafe_code(FailsafeState::nominal), status_t::FAILSAFE_NONE);
  StatusReport nominal;
  nominal.failsafe = FailsafeState::nominal;
  EXPECT_EQ(to_message(nominal, 0).failsafe_state, "nominal");
}

}  // namespace
}  // namespace aloft::daemon
