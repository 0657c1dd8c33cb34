// What aloftd publishes for monitors (lcm-spy, aloft-plot): ALOFT_BELIEF from a belief snapshot
// and ALOFT_PLAN from a plan, and both read back (aloft-plot draws a daemon's replans from a log),
// checked as every arriving message is. Pure functions of their arguments (the Mission and
// progress are borrowed for the call); any thread.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/belief_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/world/scenario.hpp"
#include "bridge/decoded.hpp"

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

// Actions name problem nodes and OT ids; no action (has_action false): KIND_NONE. The figures'
// choices go out as n_points (n_pg_used), n_obs, n_search_particles (n_pfs_used),
// n_selection_particles (n_pps_used), growth_stop (GROWTH_*, numbered as GrowthStop) and
// declined_cost_ms (1e3 × declined_cost_s).
plan_t to_message(const Plan& plan, const Mission& mission, const PlanMessageContext& context,
                  std::int64_t utime);

// An ALOFT_BELIEF read back: its samples as each agent's particles (positions and weights, free
// motion, velocities zero: enough for point utilities and pictures, not for prediction),
// renormalised; its time; and the classified flags as progress. Refuses, naming the field, an
// unknown or missing agent, a non-finite or out-of-world sample, a negative weight, or an agent
// whose sample weighs nothing.
struct DecodedBelief {
  BeliefSnapshot belief;
  MissionProgress progress;
};
Decoded<DecodedBelief> from_message(const belief_t& message, const Mission& mission);

// An ALOFT_PLAN read back: the problem's nodes and paths and the chosen action (a fly is the edge
// from node 0 to its target node), and of the figures the depth reached, the expected value and
// what the replan chose and bought (n_pg/n_pps/n_obs/n_pfs used, iterations, stop, price,
// declined step, continuation, kept); the search counts and times are not carried. Refuses,
// naming the field, a node or vertex outside the world or not finite, an edge between unknown
// nodes or with fewer than two vertices, an action naming a node without an edge from node 0 or
// an unknown target, a negative count, an unknown growth_stop, a negative or non-finite price or
// cost, or a non-finite gain or value.
struct DecodedPlan {
  Plan plan;
  double time_s = 0.0;  // episode time the problem was generated for
};
Decoded<DecodedPlan> from_message(const plan_t& message, const Mission& mission);

}  // namespace aloft::bridge
