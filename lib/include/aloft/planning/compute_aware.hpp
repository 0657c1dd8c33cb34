// The compute-aware replan: the planner that treats its own deliberation as a priced resource
// (aloft's, not the paper's; docs/model.md, "Compute-aware planning"). One call is one replan from
// a belief snapshot to a Plan, like `replan` (planner.hpp), with a meta level around it:
//
//  1. The price. A second of deliberation costs π points: when the agent hovers through it, the
//     time cost c_t, the dangers' rate at the agent's position (the belief's, one counted utility
//     evaluation) and hover_price_per_s (the world moving on without the agent); when it flies its
//     previous plan meanwhile, flying_price_per_s.
//  2. Point selection sized to its price: at most half of replan_worth / π seconds go to it, so
//     between min_n_pg and n_pg points are selected, each priced by the counted model (or, under
//     a clock, by the last replan's measured seconds per point; unknown: n_pg), with fewer
//     hill-climbing restarts when even min_n_pg points do not fit, and N_pps doubled (up to
//     max_n_pfs) while every point still fits.
//  3. Plan reuse: the node the plan being flown is heading to is one more problem node, so the
//     root of the search can fly on to it, valued in the new belief beside every other action;
//     the answer is the argmax, so a replan never returns what its own estimate rates below
//     continuing.
//  4. The search grows from its floor (depth, n_obs, n_pfs) one step at a time: deepen by one, or
//     double the samples (N_obs and N_pfs, each up to its maximum). Before each step the planner
//     predicts its cost (the last iteration's cost × the step's growth: 1 + actions × N_obs for
//     the first deepening, the last deepening's ratio after that, the samples' ratio for more
//     samples) and its expected gain — the myopic value of computation of the root decision:
//     for each alternative a with gap g_a below the best and a change σ_a the step may bring to
//     it, E[max(0, N(−g_a, σ_a²))] = σ_a φ(g_a/σ_a) − g_a Q(g_a/σ_a), the largest over a. σ is the
//     change the last deepening made to the gaps (value_change_prior before one was seen); for
//     more samples the gaps' standard error over the N_obs sequences ÷ √2 (what doubling them
//     moves a mean by), the prior at N_obs = 1. It takes the step of the larger gain − π · cost
//     when that is positive and the step fits the deliberation budget, and keeps the answer of
//     the last complete iteration.
//
// Time model: `counted` prices and stops every step by the counted model's unit costs (a
// CountedClock: deterministic, one seed one result); otherwise the deadline's clock (the
// daemon's steady clock, the bench's CPU clock) measures each iteration and the deadline stops
// one that overruns. The deliberation budget applies in both. Pure: reads the context and the
// snapshot, draws only from `rng`, owns nothing after it returns; any thread, each call with its
// own Rng.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/operation_costs.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/planning_context.hpp"

#include <optional>
#include <vector>

namespace aloft {

// What the driver knows of this replan's circumstances.
struct DeliberationTerms {
  // The counted model's unit costs: the time model when set; nothing: the deadline's clock.
  std::optional<OperationCosts> counted;
  bool hovering = true;  // the agent hovers while this replan deliberates
  // Where the plan being flown is heading (the end of its fly action), if it is flying one.
  std::optional<Vec2> continuation;
  double deliberation_delay_s = 0.0;  // as replan's (planner.hpp)
  // Under a clock: the last replan's measured point-selection seconds per point; nothing: unknown.
  std::optional<double> selection_s_per_point;
};

// The myopic value of computation of one step (the header, item 4): the largest over the
// alternatives of σ_a φ(g_a/σ_a) − g_a Q(g_a/σ_a); 0 with fewer than two actions or σ = 0.
// `gaps` and `changes` are parallel (the best's own entry, gap 0, is skipped by the caller).
double value_of_computation(const std::vector<double>& gaps, const std::vector<double>& changes);

// One compute-aware replan. Throws std::invalid_argument as replan does, and for a counted model
// with a negative or non-finite unit cost.
Plan plan_compute_aware(const PlanningContext& context, const PlannerParameters& parameters,
                        const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
                        const MissionProgress& progress, const DeliberationTerms& terms,
                        const Deadline& deadline, Rng& rng);

}  // namespace aloft
