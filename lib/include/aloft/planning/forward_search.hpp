// Forward search in belief space over one generated Problem (docs/model.md §7; paper §2.2, §6.1):
// the depth-limited expectimax with sampled observation sequences that chooses the planner's
// action, anytime under a Deadline by iterative deepening. A pure function of its arguments: it
// owns its working copies of the belief, borrows the model and the problem for the call, and draws
// every random number from the Rng it is given. Any thread, each call with its own Rng.
//
// State of a search node: one ParticleSet per agent (the N_pfs subsample, carried forward), the
// agent's problem node and the mission time, per target the PROBABILITY that it is still
// unclassified, and whether the episode is over. Probabilities rather than sampled flags because
// the search then carries the expected classification reward exactly instead of adding one more
// Bernoulli draw per step to the N_obs sequences' variance.
//
// Actions at a node (in this order, which also breaks ties: the first best wins):
//  - fly(edge) for every problem edge leaving the node;
//  - classify(target) for every target whose unclassified probability is > 0 and that some of its
//    particles say could be classified from the node (within Cl_R, in camera range, in sight):
//    hover at the node for classify_duration_s. Elsewhere it could gain nothing and would be a
//    plain hover, which the domain does not offer; allowed, it let a depth-1 search wait beside a
//    danger (one hovered second looks cheaper than the flight away, and the heuristic charges only
//    one second of the danger at a node);
//  - finish, when the node is inside a finish area: worth the largest R_fa of the areas containing
//    it, ends the episode, deterministic (simulated once, no observations).
// Flights and hovers are simulated in steps of τ_plan (the last one shorter). One step of dt:
//  1. every agent's particles are predicted by dt with the shared motion model (AgentMotion);
//  2. reward of the step, with the agent at its position at the step's end:
//     −c_t dt; − dt Σ_j w_j C_max max(0, 1 − d_j / C_R) over danger particles j that see the agent
//     (line of sight only, as the truth's cost); and during classify(t) only, with
//     P = Σ_j w_j (1 − exp(−λ_d,j dt)) over t's particles visible in the omnidirectional camera of
//     radius V_max (λ_d = λ_max max(0, 1 − d / Cl_R)), the expected reward R_cl · P · q_t, after
//     which the unclassified probability q_t becomes q_t (1 − P) (the belief's spread is treated as
//     independent between steps: the usual mean-field shortcut);
//  3. per agent, an observation is sampled: a particle picked at random by weight, and an
//     observation drawn from it by ObservationModel::draw through the omnidirectional camera; the
//     set is weighed with it (weigh_culled, normalise_weights: the filters' own code) and
//     systematically resampled when its effective sample size falls below N/2 (docs/model.md §4;
//     the filter's regularisation kernel is not applied: it answers a collapse over hundreds of
//     ticks, not over the search's few steps, and would cost polygon tests per particle).
// The episode's end (mission duration) cuts a step short and ends the branch with what it accrued.
// An action's value is the mean over N_obs sampled observation sequences, each continuing
// independently to the cutoff; sequence k at a node starts from the same random stream for every
// action there (common random numbers, so actions are compared on the same luck).
//
// The heuristic at the cutoff depth (a state that is not over), h = F + B:
//  F = max(−c_t · T_left, max over finish areas a with t_a ≤ T_left of R_fa − c_t · t_a + D_a),
//      where T_left is the mission time left, t_a = (straight-line distance to a) / v, and D_a ≤ 0
//      the dangers' cost on that straight flight: Σ over its τ_plan pieces of (piece's time) ×
//      U_d(piece's middle), U_d the dangers' part of the point utility, on the dangers' particles
//      predicted (one counted simulation step each, no observation) to the middle of each of the
//      flight's two halves. Time cost runs until the episode ends, so "never finish" is worth
//      −c_t T_left, not 0: with that baseline every branch is charged for the whole episode and
//      branches of different durations compare fairly. Straight lines keep it cheap (no path
//      planning). Areas are tried best R_fa − c_t t_a first, and D_a's sum stops once the area
//      can no longer win. Why D_a (aloft's, not the paper's): without it a leaf near the agent is
//      worth a danger-free flight to the area while the real flight there pays the danger, so a
//      depth-1 search hopped between nearby points instead of leaving (closed loop, crossroads:
//      90 s loitering in a 15-point area while the 40-point one was 80 m off past a patrol); the
//      prediction matters because the danger that makes the flight costly is often still coming.
//  B = what one more classify action at the node would be worth, with the expected point utility of
//      docs/model.md §5.1 (SearchModel::point_utility, finish term off: F has it) giving the shape:
//      B = T_cl · U_d + Σ_t κ_t q_t U_t, where T_cl = classify_duration_s, U_d is the dangers' part
//      (a cost per second, so charged for T_cl), U_t target t's U_ot, q_t its unclassified
//      probability and κ_t = 1 − exp(−λ_max T_cl), the chance that one classify action at the best
//      intensity succeeds (U_ot is R_cl λ_d / λ_max, so κ_t U_t ≈ R_cl (1 − exp(−λ_d T_cl))). Why
//      not U_ot unscaled: it credits a node near a target with the whole R_cl, as if the target
//      were already classified, so hovering near it by flying between nearby points was worth as
//      much as classifying, and a depth-1 search put classification off indefinitely (in a
//      closed-loop trial against the simulator: 40 s circling a target beside a danger). With κ_t,
//      classifying now beats flying near by q_t P (R_cl − κ_t U_t) > 0, while nodes near a target
//      still draw the agent from afar. U_d and each U_t come from separate calls (targets switched
//      on one at a time in the progress passed): 1 + (targets with q_t > 0) calls per evaluation,
//      each one counted utility_evaluations.
//
// Deliberation delay (SearchOptions::deliberation_delay_s = D > 0; aloft's, not the paper's): the
// plan will act D after the root's moment, the agent hovering meanwhile, so the search starts from
// the root's belief predicted by D (one counted simulation step, no observation) at time + D; the
// hover's own cost is the same for every action and is left out. D ≥ T_left: no action. Modelling
// the replans' hovers inside the search too (after each action, and every T_r of a flight) was
// tried and dropped: the depth-1 search then saw every distant target as too dear (500 random
// worlds 0-199 42.0 → 37.7 under counted; docs/results.md).
//
// Anytime: with iterative deepening the search runs depth 1, 2, … up to the requested depth, and
// checks the deadline at every node expansion and every simulation step, abandoning an unfinished
// iteration at once. The answer is the best root action of the deepest finished iteration and its
// principal variation (the best action, then what observation sequence 0 of it chose below, and so
// on). If not even depth 1 finished, the answer is the best root action whose value was complete
// (depth_reached 0), or none. Iteration d draws from its own stream split from the caller's engine
// by d, so depth d's answer is the same whether or not shallower iterations ran before it.
// Figures count every iteration's work, abandoned or not: it is all deliberation.
#pragma once

#include "aloft/belief/agent_motion.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/planning/problem.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/scenario.hpp"

#include <functional>
#include <memory>
#include <span>
#include <vector>

namespace aloft {

// The expected point utility of docs/model.md §5.1 (belief terms only), as expected_point_utility
// computes it; the planner binds that function to its PlanningContext. Must be deterministic.
using PointUtility = std::function<double(std::span<const ParticleSet> particles,
                                          const MissionProgress& progress, const Vec2& p)>;

// What the search reads of a mission: borrowed pointers, all required, which must outlive the
// call. Separate from PlanningContext so that the search does not need the path planner's roadmap
// (the Problem already holds the paths) and can be tested on hand-built worlds.
struct SearchModel {
  const Mission* mission = nullptr;
  const SightBlockers* sight_blockers = nullptr;
  const ObservationModel* observation_model = nullptr;
  std::vector<const AgentMotion*> motions;  // parallel to mission->agents
  PointUtility point_utility;               // empty: B = 0 and nothing is counted
};

// The root of the search: the agent at problem node 0.
struct SearchRoot {
  std::vector<ParticleSet> belief;  // parallel to mission->agents: the N_pfs subsamples
  double time_s = 0.0;              // mission time now
  MissionProgress progress;         // classified must be parallel to mission->agents
};

enum class Deepening {
  automatic,  // iterative deepening when the deadline has a clock, else only the requested depth
  always,
  never,  // only the requested depth (the bench's counted operations are one search's)
};

struct SearchOptions {
  int depth = 1;  // d: actions along a branch
  int n_obs = 8;  // N_obs
  double tau_plan_s = 1.0;
  double classify_duration_s = 1.0;
  // How long after the root's moment the plan will take effect (s, ≥ 0): the driver's estimate of
  // this deliberation, while which the agent hovers. The search starts from the root's belief
  // predicted by it (see the header). 0: the paper's search, which plans for the moment it began.
  double deliberation_delay_s = 0.0;
  Deepening deepening = Deepening::automatic;

  static SearchOptions from(const PlannerParameters& parameters);
};

struct RootActionValue {
  PlanAction action;
  double value = 0.0;
  // The standard error of `value` as the mean of its N_obs sequences (0 when N_obs = 1 and for
  // finish, which is deterministic): what more observation samples could still move it by.
  double standard_error = 0.0;
};

struct SearchResult {
  bool has_action = false;
  PlanAction action;                 // sequence.front() when has_action
  std::vector<PlanAction> sequence;  // the principal variation
  // The root actions whose values the answering iteration completed, in action order.
  std::vector<RootActionValue> root_values;
  // depth_requested, depth_reached, nodes_expanded, utility_evaluations (of B),
  // simulation_steps, time_used_s, deadline_hit, expected_value (the chosen action's value).
  PlanFigures figures;
};

// Searches `problem` from `root`. Throws std::invalid_argument, naming the field, for a model with
// a missing pointer, a belief or progress not parallel to the mission's agents, an empty particle
// set or one whose motion kind is not its agent's, a problem whose edges or edges_from are
// inconsistent or whose paths are empty or not finite, a non-finite time, depth < 1, n_obs < 1, or
// a τ_plan or classify duration that is not a positive finite number. A root that is over (already
// finished, or no mission time left) has no action.
SearchResult forward_search(const SearchModel& model, const Problem& problem,
                            const SearchRoot& root, const SearchOptions& options,
                            const Deadline& deadline, Rng& rng);

// One iteration of a SearchSession: the search of the whole tree at one depth and N_obs.
struct SearchIteration {
  bool completed = false;  // false: the deadline stopped it; only root_values are meaningful
  int depth = 0;
  int n_obs = 0;
  std::vector<RootActionValue> root_values;  // the root actions completed, in action order
  std::vector<PlanAction> sequence;          // the principal variation (completed only)
  double value = 0.0;                        // the best root action's (completed only)
  PlanFigures work;     // this iteration's counted operations (nodes, evaluations, steps)
  double time_s = 0.0;  // by the deadline's clock (0 without one)
};

// One problem searched again and again, as the compute-aware planner does (planner.hpp): each
// run() is one full iteration at the depth and N_obs asked, from the root given (whose particle
// sets may be larger or smaller than the last run's). Iteration (depth d) draws from
// rng.split(…).split(d) exactly as forward_search's iteration d does, so the same root, depth and
// N_obs give forward_search's values; N_obs grown at one depth keeps the first sequences' luck
// (common random numbers across iterations). Borrows the model, problem, deadline and figures
// for its lifetime and copies the deadline; every run's work is added to `figures`. The thread
// that made it runs it.
class SearchSession {
 public:
  // Throws std::invalid_argument as forward_search does for the model, problem and options
  // (options.depth and options.n_obs are not used: run() takes them).
  SearchSession(const SearchModel& model, const Problem& problem, const SearchOptions& options,
                const Deadline& deadline, PlanFigures& figures);
  ~SearchSession();
  SearchSession(const SearchSession&) = delete;
  SearchSession& operator=(const SearchSession&) = delete;

  // The deadline of the runs from now on.
  void set_deadline(const Deadline& deadline);

  // Throws std::invalid_argument as forward_search does for the root, depth < 1 or n_obs < 1.
  // A root that is over completes at once with no root values.
  SearchIteration run(const SearchRoot& root, int depth, int n_obs, const Rng& rng);

 private:
  struct Impl;
  const SearchModel& model_;
  PlanFigures& figures_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace aloft
