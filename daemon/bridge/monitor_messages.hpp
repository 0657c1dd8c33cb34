// What aloftd publishes for monitors (lcm-spy, aloft-plot): ALOFT_BELIEF from a belief snapshot
// and ALOFT_PLAN from a plan. Encoding only: nothing of aloft reads them back. Pure functions of
// their arguments (the Mission and progress are borrowed for the call); any thread.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/belief_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>

namespace aloft::bridge {

// Particles per agent in ALOFT_BELIEF (the bound; the moments cover the whole filter).
inline constexpr std::size_t kBeliefSamples = 100;

// Per agent: every ceil(N / kBeliefSamples)-th particle of its filter (evenly spread over the
// set, deterministic), with its weight normalised over the whole filter; the filter's size,
// effective sample size, mean and covariance. `progress.classified` must be parallel to the
// snapshot's agents (else every agent is reported unclassified).
belief_t to_message(const BeliefSnapshot& belief, const MissionProgress& progress,
                    std::int64_t utime);

struct PlanMessageContext {
  std::int64_t sequence = 0;  // increases by one per plan
  double time_s = 0.0;        // episode time the problem was generated for
  double plan_time_ms = 0.0;  // the planner's time on this cycle
  double deadline_ms = 0.0;   // the time it was allowed (infinite: none)
};

// Actions name problem nodes and OT ids; no action (has_action false): KIND_NONE.
plan_t to_message(const Plan& plan, const Mission& mission, const PlanMessageContext& context,
                  std::int64_t utime);

}  // namespace aloft::bridge
