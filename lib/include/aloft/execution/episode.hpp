// Lock-step episodes: the truth Simulator, the Estimator, the planner and the Executor of one
// mission run together in one thread, faster than real time — what aloft-bench measures
// (docs/architecture.md, "aloft-bench"). `run_episode` owns everything it builds and returns only
// plain figures; it keeps no state between calls, so any number of threads may run episodes side
// by side, each with its own arguments. The optional CPU clock is read by the calling thread only.
//
// One executor step is kStep_s = 0.05 s (20 Hz); per step, in this order:
//   1. a plan whose deliberation has ended takes effect (Executor::set_plan at this step's time);
//   2. the executor ticks (sim time, true vehicle position — the pose is known exactly —, the
//      latest belief, the progress the simulator has reported);
//   3. when the executor says needs_replan and no deliberation is under way, the planner
//      (EpisodeOptions::planner, made by make_planner, planning/planner_registry.hpp) runs on the
//      belief of this moment — for one that wants the truth (PlannerTraits::wants_truth, the
//      oracle: planning/aloft_planner.hpp) the truth as a belief, which the executor sees too —,
//      unless the compute-aware planner's DeliberationPolicy lets this T_r tick pass
//      (Executor::defer_replan; counted in plans_skipped). A compute-aware planner (the aloft
//      planner or the oracle with parameters.compute_aware) prices its thought by the counted
//      model's unit costs (measured: by the CPU clock × cost_scale, under planning_budget_s; off:
//      by the counted costs, never hovering), sees the agent as hovering unless it flies its plan
//      while deliberating, and is offered the end of the flight being followed as a candidate.
//      The deliberation time is charged by the DeliberationModel (docs/model.md §9), and the
//      executor ticks again at the same time so the step's command already reflects the plan
//      (off) or the hover (charged, not flying);
//   4. Simulator::step(kStep_s, command); every sensor frame it returns is fed to the estimator
//      (dt = the frame's time − the previous frame's; the first frame's from time 0).
// Progress (classified targets, finished) is what the simulator reports: the daemon hears of a
// classification on ALOFT_CLASSIFICATION, so the planner and executor may know it exactly.
//
// Charged deliberation (counted, measured): from the request at time t the agent hovers (the
// executor is given no plan, so it commands hover with its greedy camera), or with
// plan_while_flying keeps following its previous plan, while the world, the simulator and the
// estimator move on; the plan — made from the belief at t — takes effect at t + the charged time.
// The charged time is the deliberation time rounded UP to whole executor steps (a plan can only
// take effect at a step), so any non-zero deliberation costs at least one step; zero costs nothing.
// "As charged" figures below are these rounded times. A deliberation still running when the
// episode ends is counted in plans_made but never takes effect. With
// parameters.anticipate_deliberation (the default), a planner that anticipates deliberation
// (PlannerTraits: the aloft planner) and the agent hovering through a charged deliberation, each
// replan is told the last one's charged time as its deliberation delay (planner.hpp): it plans for
// the world as it will be when it acts. The first replan has no last one: delay 0.
//
// Randomness and determinism: the Simulator draws only from engines derived from
// scenario.seed (the world's noise: agents' motion, sensing, classification), so the truth's agent
// trajectories are the same for every episode seed and every policy — policies compare on common
// truth. The episode seed drives the agent's side: Rng(seed).split(1) for the estimator
// (initialisation and ticks), .split(2) for the planner. Under off and counted one
// (scenario, options, seed) gives the same EpisodeResult bit for bit; measured depends on the
// clock.
#pragma once

#include "aloft/execution/executor.hpp"
#include "aloft/execution/simulated_dynamics.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/parameters.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aloft {

// episode_options(config) (config/episode_options.hpp) fills it from an AloftConfig, as the bench
// and aloft-plot do.
struct EpisodeOptions {
  PlannerParameters parameters;  // Table 1 by default
  // A name of the planner registry (planning/planner_registry.hpp): aloft, greedy or oracle.
  std::string planner = "aloft";
  // docs/model.md §9: dynamics.sd is off (the plan applies at the step it was requested), counted
  // (counted_deliberation_s of execution/deliberation.hpp: operations and their particles ×
  // unit costs ≥ 0 and finite) or measured (the planner's CPU time by cpu_clock);
  // plan_while_flying: keep flying the previous plan while deliberating instead of hovering.
  SimulatedDynamics dynamics;
  // The executor's knobs; its replan_period_s and classify_duration_s are always replaced by
  // `parameters`' (one T_r for the planner's horizon and the executor's clock).
  ExecutorOptions executor;
  // measured only: the search's budget on cpu_clock × dynamics.cost_scale (Deadline::after).
  // Infinite: Deadline::never, i.e. one search at the requested depth as under off and counted.
  double planning_budget_s = std::numeric_limits<double>::infinity();
};

// One replan, for tests and the bench's traces.
struct EpisodePlanRecord {
  double requested_s = 0.0;     // sim time of the request (the belief's moment)
  double effect_s = 0.0;        // requested_s + charged_s (never reached if past the episode's end)
  double deliberation_s = 0.0;  // by the model, before rounding
  double charged_s = 0.0;       // rounded up to whole executor steps
  bool took_effect = false;
  Vec2 position_at_request{0.0, 0.0};
  Vec2 position_at_effect{0.0, 0.0};  // meaningful only when took_effect
  PlanFigures figures;
  bool has_action = false;
  PlanAction action;
};

struct EpisodeResult {
  Score score;  // the simulator's, term by term
  double value = 0.0;
  EpisodeEnd end = EpisodeEnd::running;
  bool finished = false;  // reached a finish area with `finish`
  int classified = 0;
  double sim_time_s = 0.0;
  int plans_made = 0;     // planner calls
  int plans_applied = 0;  // that took effect
  // Over plans_made, as charged (s); 0 with no plans.
  double mean_deliberation_s = 0.0;
  double max_deliberation_s = 0.0;
  // Summed over plans_made, by the model before rounding: under measured the planner's CPU time,
  // what `aloft-bench --fit-costs` regresses on the counts below.
  double total_deliberation_s = 0.0;
  double mean_depth_reached = 0.0;
  // Over plans_made: the samples, search particles and points each replan used (the fixed
  // parameters for the paper's planner; the compute-aware planner's choices otherwise).
  double mean_n_obs = 0.0;
  double mean_n_pfs = 0.0;
  double mean_n_pg = 0.0;
  int plans_skipped = 0;  // T_r ticks the compute-aware planner let pass (DeliberationPolicy)
  int plans_kept = 0;     // replans whose answer continued the plan being flown
  std::uint64_t utility_evaluations = 0;  // summed over plans_made
  std::uint64_t simulation_steps = 0;
  std::uint64_t utility_particle_terms = 0;
  std::uint64_t simulation_particle_steps = 0;
  int refused_commands = 0;
  std::vector<EpisodePlanRecord> plans;
};

// What an episode looked like, sampled for pictures (aloft-plot episode): filled by run_episode
// when it is given one, every `every_s` of sim time and at the end.
struct EpisodeTraceStep {
  double time_s = 0.0;
  Vec2 vehicle{0.0, 0.0};
  Camera camera;                  // the vehicle's camera then
  std::vector<Vec2> truth;        // per agent, its true position
  std::vector<Vec2> belief_mean;  // per agent, the estimator's weighted mean
  Score score;                    // so far
};
struct EpisodeTrace {
  double every_s = 0.5;
  std::vector<EpisodeTraceStep> steps;

  // Whether a step at `time_s` is the next sample: the first, or every_s after the last (less a
  // rounding allowance, so 0.05 s steps land on every tenth).
  bool due(double time_s) const {
    return steps.empty() || time_s >= steps.back().time_s + every_s - 1e-9;
  }
};

// The executor's period in lock-step.
inline constexpr double kEpisodeStep_s = 0.05;

// Runs one episode to its end (finish or duration). Throws std::invalid_argument, naming what,
// for negative or non-finite unit costs, a non-positive planning budget, measured without a
// cpu_clock, a planner the registry does not know, and whatever the Simulator, Estimator,
// PlanningContext, Executor or planner refuse (an invalid scenario, bad parameters).
EpisodeResult run_episode(const Scenario& scenario, const EpisodeOptions& options,
                          std::uint64_t seed, const Clock* cpu_clock = nullptr,
                          EpisodeTrace* trace = nullptr);

}  // namespace aloft
