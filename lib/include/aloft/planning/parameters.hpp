// PlannerParameters: every knob of problem generation and forward search (docs/model.md §5–7, §10),
// with the paper's Table 1 as defaults. A plain value, copied into whoever plans.
// The paper's symbols, documented once: N_pg = n_pg (points generated), d = depth, N_obs = n_obs
// (sampled observation sequences per action), T_r = replan_period_s, N_pfs = n_pfs (particles per
// agent in the forward search), N_pps = n_pps (particles per agent in point selection),
// τ_plan = tau_plan_s.
#pragma once

namespace aloft {

// How the triple rule of §5.2 is read. For distinct (a, b, c) with paths a→b, b→c and a→c:
// - literal: a→c is removed when l_ab + l_bc < α · l_ac, the paper's words.
// - shorter_detours (aloft's default): the same, and only when both legs are shorter than the
//   direct path, l_ab < l_ac and l_bc < l_ac.
// Why: the literal rule, applied to the lengths before pruning, removes both a→c and b→c when a and
// b are close together (each "goes through" the other), and then c cannot be reached from either:
// two points 10 m apart lose their direct paths to every node more than about 100 m away, which
// point selection's clusters (r_div = 30 m) produce often. With shorter legs the removals are
// ordered by length, so every removed path has a surviving detour and the pruned problem reaches
// exactly the nodes the unpruned one does; every other triple is decided as the paper says.
enum class PruneRule { shorter_detours, literal };

struct PlannerParameters {
  // Table 1.
  int n_pg = 7;
  int depth = 1;
  int n_obs = 8;
  double replan_period_s = 2.0;
  int n_pfs = 5;
  int n_pps = 5;
  // §5.1 point selection.
  int hill_climb_restarts = 10;
  double diversity_penalty = 20.0;   // P_div
  double diversity_radius_m = 30.0;  // r_div
  // §5.2 problem generation.
  double prune_alpha = 1.1;  // α_prune
  PruneRule prune_rule = PruneRule::shorter_detours;
  double safety_margin_m = 2.0;  // kept from no_fly obstacles by every planned path
  // §7 forward search.
  double tau_plan_s = 1.0;           // τ_plan: the search's simulation step
  double classify_duration_s = 1.0;  // one classify(ot) action lasts this long (τ_plan by default)
  // aloft's addition, not the paper's: when deliberation is charged and the agent hovers through
  // it, the driver passes its expected length (the last plan's charged time) to the search, which
  // then plans for the world as it will be when the plan acts
  // (SearchOptions::deliberation_delay_s). false: the paper's planner, which plans for the moment
  // it began.
  bool anticipate_deliberation = true;

  // The compute-aware planner (compute_aware.hpp; docs/model.md, "Compute-aware planning"):
  // aloft's, not the paper's. false: the paper's fixed planner, every replan at exactly n_pg,
  // depth, n_obs, n_pfs, and every T_r tick answered. true: depth, n_obs and n_pfs are the floor
  // each replan's search starts from and grows from while the expected gain of the next step
  // outweighs its price; n_pg is the most points, min_n_pg the fewest; the current plan's next
  // node is a problem node (continuing is a candidate); and a T_r tick may be let pass.
  bool compute_aware = false;
  int max_depth = 4;   // deepening stops here
  int max_n_obs = 8;   // N_obs doubles up to this
  int max_n_pfs = 20;  // N_pfs doubles (with N_obs) up to this
  int min_n_pg = 2;    // the fewest points a replan selects when compute is dear
  // The most one replan may think, in the time model it runs under (counted seconds, or the
  // deadline's clock, whichever ends first).
  double deliberation_budget_s = 2.0;
  // The price of deliberation, in points per second: hovering through it costs the time cost,
  // the danger rate where the agent hovers and this much more (the world moving on without it);
  // flying the previous plan through it costs this.
  double hover_price_per_s = 0.2;
  double flying_price_per_s = 0.02;
  // The expected change of a root gap, in points, where nothing has been measured yet (the first
  // deepening, more samples at N_obs = 1).
  double value_change_prior = 3.0;
  // What one replan's thought is worth at the most, in points: point selection is sized to spend
  // at most half of replan_worth / price.
  double replan_worth = 1.0;
  // The most T_r ticks in a row the meta level may let pass without replanning (0: none).
  int max_skipped_replans = 3;
  // The plan being flown is a candidate of the next replan (its next node a problem node).
  bool reuse_plan = true;
  // Point selection (aloft's, not the paper's; point_selection.hpp): a finish area that already
  // holds a selected point adds its R_fa to no later point, so one node stands for each area and
  // the other points go where the belief is. false: the paper's, where every point in an area
  // scores its R_fa and, in a kilometre world, every climb from a flat start ends in one.
  bool one_point_per_finish_area = false;
};

// The planner users fly (config/default.yaml, AloftConfig's default): the compute-aware planner
// from the floor of one observation sequence and one particle per agent, with up to 10 points and
// down to 2 (docs/results.md, "Compute-aware planning", says which figures chose them).
// PlannerParameters{} stays the paper's Table 1 (config/paper.yaml).
inline PlannerParameters compute_aware_planner() {
  PlannerParameters parameters;
  parameters.compute_aware = true;
  parameters.n_pg = 10;
  parameters.min_n_pg = 2;
  parameters.n_obs = 1;
  parameters.n_pfs = 1;
  parameters.n_pps = 1;
  parameters.replan_worth = 0.5;
  parameters.one_point_per_finish_area = true;
  return parameters;
}

}  // namespace aloft
