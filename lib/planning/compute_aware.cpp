#include "aloft/planning/compute_aware.hpp"

#include "replan_steps.hpp"

#include "aloft/planning/forward_search.hpp"
#include "aloft/planning/planner.hpp"
#include "aloft/planning/point_selection.hpp"
#include "aloft/planning/problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aloft {
namespace {

using replan_steps::kSearchStream;
using replan_steps::kSelectionStream;

// Utility evaluations one hill-climbing restart makes, on average, before it has measured any:
// Table 1's point selection made ~4 800 evaluations for 7 points × 10 restarts (docs/results.md).
constexpr double kEvaluationsPerRestart = 69.0;
// The stream the search's root subsamples are drawn from, split from the search's.
constexpr std::uint64_t kRootStream = 0x2007;
// A continuation node this close to a selected point is that point.
constexpr double kSameNode_m = 1.0;

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("plan_compute_aware: " + what);
}

void check_costs(const OperationCosts& costs) {
  for (const double cost : {costs.utility_evaluation_s, costs.utility_particle_s,
                            costs.simulation_step_s, costs.simulation_particle_s}) {
    if (!(std::isfinite(cost) && cost >= 0.0)) {
      reject("a counted unit cost is " + std::to_string(cost) + "; each must be >= 0 and finite");
    }
  }
}

double normal_density(double z) { return std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI); }
double upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

bool same_action(const PlanAction& a, const PlanAction& b) {
  return a.kind == b.kind && a.edge == b.edge && a.target == b.target;
}

// The meta level's bookkeeping of one replan: what it has spent, by the time model.
class Spending {
 public:
  Spending(const DeliberationTerms& terms, const Deadline& deadline, PlanFigures& work)
      : terms_(terms), deadline_(deadline), work_(work), start_s_(deadline.now_s()) {}

  double spent_s() const {
    return terms_.counted ? terms_.counted->seconds(work_) : deadline_.now_s() - start_s_;
  }
  double seconds_of(const SearchIteration& iteration) const {
    return terms_.counted ? terms_.counted->seconds(iteration.work) : iteration.time_s;
  }

 private:
  const DeliberationTerms& terms_;
  const Deadline& deadline_;
  PlanFigures& work_;
  double start_s_;
};

// The dangers' rate of cost at p by the belief (points per second, ≥ 0): minus the dangers' part
// of the point utility. One counted utility evaluation.
double danger_rate(const PlanningContext& context, const std::vector<ParticleSet>& particles,
                   const Vec2& p, PlanFigures& work) {
  const Mission& mission = context.mission();
  bool any = false;
  for (const AgentSpec& agent : mission.agents) any = any || agent.kind == AgentKind::danger;
  if (!any) return 0.0;
  MissionProgress dangers_only;
  dangers_only.classified.assign(mission.agents.size(), true);
  dangers_only.finished = true;
  ++work.utility_evaluations;
  for (const ParticleSet& set : particles) work.utility_particle_terms += set.size();
  return std::max(0.0, -expected_point_utility(context, particles, dangers_only, p));
}

double price_per_s(const PlanningContext& context, const PlannerParameters& parameters,
                   const DeliberationTerms& terms, const std::vector<ParticleSet>& particles,
                   const Vec2& position, PlanFigures& work) {
  if (!terms.hovering) return parameters.flying_price_per_s;
  return context.mission().time_cost_per_s + parameters.hover_price_per_s +
         danger_rate(context, particles, position, work);
}

struct SelectionSize {
  int points = 0;
  int restarts = 0;
  int particles = 0;  // N_pps
};

// The counted cost of one hill-climbing restart over `particles` per agent.
double restart_cost_s(const OperationCosts& c, int particles, std::size_t agents) {
  return kEvaluationsPerRestart *
         (c.utility_evaluation_s +
          c.utility_particle_s * static_cast<double>(particles) * static_cast<double>(agents));
}

// Points to select, restarts per point and particles: as many as half the affordable deliberation
// pays for (header, item 2) — points first, down to min_n_pg, then restarts, down to one; and
// when every point is affordable with room to spare, N_pps doubled while it fits (up to
// max_n_pfs) under the counted model.
SelectionSize selection_size(const PlannerParameters& parameters, const DeliberationTerms& terms,
                             std::size_t agents, double price) {
  const int most = parameters.n_pg;
  const int fewest = std::min(parameters.min_n_pg, most);
  SelectionSize size{most, parameters.hill_climb_restarts, parameters.n_pps};
  double per_restart_s = std::numeric_limits<double>::quiet_NaN();
  if (terms.counted) {
    per_restart_s = restart_cost_s(*terms.counted, parameters.n_pps, agents);
  } else if (terms.selection_s_per_point) {
    per_restart_s = *terms.selection_s_per_point / parameters.hill_climb_restarts;
  }
  if (!(per_restart_s > 0.0) || !(price > 0.0)) return size;
  const double allowance_s =
      std::min(0.5 * parameters.replan_worth / price, parameters.deliberation_budget_s);
  const double restarts = parameters.hill_climb_restarts;
  const double points = std::floor(allowance_s / (per_restart_s * restarts));
  size.points =
      static_cast<int>(std::clamp(points, static_cast<double>(fewest), static_cast<double>(most)));
  if (points < fewest) {
    const double affordable = std::floor(allowance_s / (per_restart_s * fewest));
    size.restarts = static_cast<int>(std::clamp(affordable, 1.0, restarts));
  }
  if (terms.counted && points >= most) {
    const int cap = std::max(parameters.n_pps, parameters.max_n_pfs);
    while (2 * size.particles <= cap &&
           most * restarts * restart_cost_s(*terms.counted, 2 * size.particles, agents) <=
               allowance_s) {
      size.particles *= 2;
    }
  }
  return size;
}

// The problem's nodes: the agent, the selected points and, when reusing, the continuation.
// Returns the continuation's node index, or -1.
int add_nodes(std::vector<Vec2>& nodes, const std::vector<Vec2>& points,
              const std::optional<Vec2>& continuation) {
  nodes.insert(nodes.end(), points.begin(), points.end());
  if (!continuation || !continuation->allFinite()) return -1;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    if ((nodes[i] - *continuation).norm() <= kSameNode_m) return static_cast<int>(i);
  }
  if ((nodes[0] - *continuation).norm() <= kSameNode_m) return -1;  // already there
  nodes.push_back(*continuation);
  return static_cast<int>(nodes.size()) - 1;
}

// The root action that flies from node 0 to `node`, if the problem has one.
std::optional<PlanAction> fly_to(const Problem& problem, int node) {
  if (node < 0) return std::nullopt;
  for (const int e : problem.edges_from[0]) {
    if (problem.edges[static_cast<std::size_t>(e)].to == node) {
      return PlanAction{ActionKind::fly, e, -1};
    }
  }
  return std::nullopt;
}

struct Step {
  enum Kind { deepen, samples } kind = deepen;
  int depth = 0, n_obs = 0, n_pfs = 0;
  double cost_s = 0.0;
  double gain = 0.0;
};

// The ladder's state: the floor and maxima, and what the iterations so far have shown.
class Growth {
 public:
  Growth(const PlannerParameters& parameters)
      : max_depth_(std::max(parameters.depth, parameters.max_depth)),
        max_n_obs_(std::max(parameters.n_obs, parameters.max_n_obs)),
        max_n_pfs_(std::max(parameters.n_pfs, parameters.max_n_pfs)),
        prior_(parameters.value_change_prior) {}

  // Records a complete iteration and its cost.
  void completed(const SearchIteration& iteration, int n_pfs, double cost_s) {
    if (last_ && iteration.depth == last_->depth + 1 && iteration.n_obs == last_->n_obs &&
        n_pfs == last_n_pfs_) {
      depth_change_ = gap_change(*last_, iteration);
      if (last_cost_s_ > 0.0) depth_cost_ratio_ = cost_s / last_cost_s_;
    }
    last_ = iteration;
    last_n_pfs_ = n_pfs;
    last_cost_s_ = cost_s;
  }

  // The steps open from the last complete iteration, priced and valued.
  std::vector<Step> candidates(const OperationCosts* costs) const {
    std::vector<Step> steps;
    if (!last_ || last_->root_values.size() < 2) return steps;
    const SearchIteration& last = *last_;
    const auto actions = static_cast<double>(last.root_values.size());
    if (last.depth < max_depth_) {
      Step step{Step::deepen, last.depth + 1, last.n_obs, last_n_pfs_};
      const double ratio = depth_cost_ratio_ > 0.0 ? depth_cost_ratio_ : 1.0 + actions * last.n_obs;
      step.cost_s = last_cost_s_ * ratio;
      step.gain = gain(last, depth_change_.value_or(prior_), false);
      steps.push_back(step);
    }
    // More samples only once the depth is at its maximum: at every slowdown measured, depth paid
    // and samples did not (docs/model.md, "Compute-aware planning").
    if (last.depth >= max_depth_ && (last.n_obs < max_n_obs_ || last_n_pfs_ < max_n_pfs_)) {
      Step step{Step::samples, last.depth, std::min(2 * last.n_obs, max_n_obs_),
                std::min(2 * last_n_pfs_, max_n_pfs_)};
      step.cost_s = samples_cost_s(last, step, costs);
      step.gain = gain(last, prior_, true);
      steps.push_back(step);
    }
    return steps;
  }

 private:
  // The rms change of the gaps to the best from `before` to `after` (actions in both).
  static double gap_change(const SearchIteration& before, const SearchIteration& after) {
    const double best_before = best_value(before), best_after = best_value(after);
    double sum = 0.0;
    int count = 0;
    for (const RootActionValue& a : after.root_values) {
      for (const RootActionValue& b : before.root_values) {
        if (!same_action(a.action, b.action)) continue;
        const double change = (best_after - a.value) - (best_before - b.value);
        sum += change * change;
        ++count;
      }
    }
    return count > 0 ? std::sqrt(sum / count) : 0.0;
  }

  static double best_value(const SearchIteration& iteration) {
    double best = -std::numeric_limits<double>::infinity();
    for (const RootActionValue& v : iteration.root_values) best = std::max(best, v.value);
    return best;
  }

  // The step's expected gain: the value of computation with σ = `change` for every alternative,
  // or, for more samples, each gap's standard error ÷ √2 (the prior where N_obs = 1 shows none).
  static double gain(const SearchIteration& last, double change, bool samples) {
    const auto best = std::max_element(
        last.root_values.begin(), last.root_values.end(),
        [](const RootActionValue& a, const RootActionValue& b) { return a.value < b.value; });
    std::vector<double> gaps, changes;
    for (auto it = last.root_values.begin(); it != last.root_values.end(); ++it) {
      if (it == best) continue;
      gaps.push_back(best->value - it->value);
      double sigma = change;
      if (samples && last.n_obs > 1) {
        sigma = std::sqrt(0.5 * (it->standard_error * it->standard_error +
                                 best->standard_error * best->standard_error));
      }
      changes.push_back(sigma);
    }
    return value_of_computation(gaps, changes);
  }

  // More samples multiply every level's branching: the tree by (N_obs' / N_obs)^depth, and each
  // simulation step's particles by N_pfs' / N_pfs.
  double samples_cost_s(const SearchIteration& last, const Step& step,
                        const OperationCosts* costs) const {
    const double tree_ratio =
        std::pow(static_cast<double>(step.n_obs) / last.n_obs, static_cast<double>(last.depth));
    const double particle_ratio = static_cast<double>(step.n_pfs) / last_n_pfs_;
    if (costs == nullptr) return last_cost_s_ * tree_ratio * particle_ratio;
    PlanFigures predicted;
    const auto scale = [](std::uint64_t count, double ratio) {
      return static_cast<std::uint64_t>(std::ceil(static_cast<double>(count) * ratio));
    };
    predicted.utility_evaluations = scale(last.work.utility_evaluations, tree_ratio);
    predicted.simulation_steps = scale(last.work.simulation_steps, tree_ratio);
    predicted.utility_particle_terms =
        scale(last.work.utility_particle_terms, tree_ratio * particle_ratio);
    predicted.simulation_particle_steps =
        scale(last.work.simulation_particle_steps, tree_ratio * particle_ratio);
    return costs->seconds(predicted);
  }

  int max_depth_, max_n_obs_, max_n_pfs_;
  double prior_;
  std::optional<SearchIteration> last_;
  int last_n_pfs_ = 0;
  double last_cost_s_ = 0.0;
  std::optional<double> depth_change_;
  double depth_cost_ratio_ = 0.0;
};

void answer_with(const SearchIteration& iteration, int n_pfs, Plan& plan) {
  plan.has_action = !iteration.sequence.empty();
  plan.figures.n_pfs_used = n_pfs;
  plan.sequence = iteration.sequence;
  if (plan.has_action) plan.action = plan.sequence.front();
  plan.figures.depth_reached = iteration.depth;
  plan.figures.n_obs_used = iteration.n_obs;
  plan.figures.expected_value = iteration.value;
}

// The best completed root action of an abandoned first iteration (depth_reached stays 0).
void answer_from_partial(const SearchIteration& iteration, Plan& plan) {
  if (iteration.root_values.empty()) return;
  const auto best = std::max_element(
      iteration.root_values.begin(), iteration.root_values.end(),
      [](const RootActionValue& a, const RootActionValue& b) { return a.value < b.value; });
  plan.has_action = true;
  plan.action = best->action;
  plan.sequence.assign(1, best->action);
  plan.figures.n_obs_used = iteration.n_obs;
  plan.figures.expected_value = best->value;
}

// Of the open steps, the one of the largest expected gain − price · cost, when that is positive
// and the step fits in `room_s`; `declined` is the best step not taken.
struct Choice {
  const Step* chosen = nullptr;
  const Step* declined = nullptr;
  bool over_budget = false;  // a step that would have paid did not fit
};

Choice choose_step(const std::vector<Step>& steps, double price, double room_s) {
  Choice choice;
  const auto net = [price](const Step& step) { return step.gain - price * step.cost_s; };
  for (const Step& step : steps) {
    if (!choice.over_budget && (choice.declined == nullptr || net(step) > net(*choice.declined))) {
      choice.declined = &step;
    }
    if (net(step) <= 0.0) continue;
    if (step.cost_s > room_s) {
      choice.over_budget = true;
      choice.declined = &step;
      continue;
    }
    if (choice.chosen == nullptr || net(step) > net(*choice.chosen)) choice.chosen = &step;
  }
  return choice;
}

// Grows the search from its complete floor `answer` one step at a time while a step pays
// (header, item 4); returns the last complete iteration, which `plan` then holds.
template <typename RoomFn, typename RunFn>
SearchIteration grow(SearchIteration answer, const PlannerParameters& parameters,
                     const DeliberationTerms& terms, double price, RoomFn room_s, RunFn run,
                     const Spending& spending, Plan& plan) {
  PlanFigures& work = plan.figures;
  Growth growth(parameters);
  int n_pfs = parameters.n_pfs;
  growth.completed(answer, n_pfs, spending.seconds_of(answer));
  work.stop = GrowthStop::limits;
  for (;;) {
    const std::vector<Step> steps = growth.candidates(terms.counted ? &*terms.counted : nullptr);
    if (steps.empty()) return answer;
    const Choice choice = choose_step(steps, price, room_s());
    if (choice.chosen == nullptr) {
      work.stop = choice.over_budget ? GrowthStop::budget : GrowthStop::value;
      work.declined_gain = choice.declined->gain;
      work.declined_cost_s = choice.declined->cost_s;
      return answer;
    }
    const Step step = *choice.chosen;
    SearchIteration next = run(step);
    if (!next.completed) {
      work.deadline_hit = true;
      work.stop = GrowthStop::deadline;
      return answer;
    }
    answer = std::move(next);
    n_pfs = step.n_pfs;
    answer_with(answer, n_pfs, plan);
    growth.completed(answer, n_pfs, spending.seconds_of(answer));
  }
}

// Plan reuse's figures: the search's value of flying on with the plan being flown, and whether
// the answer does.
void record_continuation(const SearchIteration& answer, const PlanAction& continuing, Plan& plan) {
  for (const RootActionValue& v : answer.root_values) {
    if (!same_action(v.action, continuing)) continue;
    plan.figures.has_continuation = true;
    plan.figures.continue_value = v.value;
  }
  plan.figures.kept = plan.has_action && same_action(plan.action, continuing);
}

}  // namespace

double value_of_computation(const std::vector<double>& gaps, const std::vector<double>& changes) {
  if (gaps.size() != changes.size()) {
    throw std::invalid_argument("value_of_computation: " + std::to_string(gaps.size()) +
                                " gaps but " + std::to_string(changes.size()) + " changes");
  }
  double best = 0.0;
  for (std::size_t i = 0; i < gaps.size(); ++i) {
    const double sigma = changes[i];
    const double gap = std::max(0.0, gaps[i]);
    if (!(sigma > 0.0) || !std::isfinite(sigma) || !std::isfinite(gap)) continue;
    const double z = gap / sigma;
    best = std::max(best, sigma * normal_density(z) - gap * upper_tail(z));
  }
  return best;
}

Plan plan_compute_aware(const PlanningContext& context, const PlannerParameters& parameters,
                        const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
                        const MissionProgress& progress, const DeliberationTerms& terms,
                        const Deadline& deadline, Rng& rng) {
  const Mission& mission = context.mission();
  replan_steps::check_input(mission, parameters, belief, agent_position, time_s, progress);
  if (terms.counted) check_costs(*terms.counted);
  Plan plan;
  PlanFigures& work = plan.figures;
  work.depth_requested = parameters.depth;
  work.n_pps_used = parameters.n_pps;
  if (progress.finished || time_s >= mission.duration_s) {
    plan.problem = replan_steps::lone_node(agent_position);
    return plan;
  }
  const double clock_start_s = deadline.now_s();
  const Spending spending(terms, deadline, work);
  // The budget as a deadline in the time model: the counted clock, or the caller's clock.
  std::optional<CountedClock> counted_clock;
  Deadline budget;
  if (terms.counted) {
    counted_clock.emplace(*terms.counted, work);
    budget = Deadline{&*counted_clock, parameters.deliberation_budget_s};
  } else if (deadline.clock != nullptr) {
    budget = Deadline{deadline.clock,
                      std::min(deadline.at_s, deadline.now_s() + parameters.deliberation_budget_s)};
  }

  Rng selection_rng = rng.split(kSelectionStream);
  Rng search_rng = rng.split(kSearchStream);
  std::vector<ParticleSet> selection_particles =
      replan_steps::subsample_all(belief, parameters.n_pps, selection_rng);
  const double price =
      price_per_s(context, parameters, terms, selection_particles, agent_position, work);
  work.price_per_s = price;

  PlannerParameters sized = parameters;
  const SelectionSize size = selection_size(parameters, terms, mission.agents.size(), price);
  sized.n_pg = size.points;
  sized.hill_climb_restarts = size.restarts;
  sized.n_pps = size.particles;
  if (size.particles != parameters.n_pps) {
    selection_particles = replan_steps::subsample_all(belief, size.particles, selection_rng);
  }
  work.n_pg_used = sized.n_pg;
  work.n_pps_used = sized.n_pps;
  const PointSelectionResult selection =
      select_points(context, sized, selection_particles, progress, agent_position, selection_rng);
  work.utility_evaluations += selection.utility_evaluations;
  work.utility_particle_terms += selection.utility_particle_terms;
  work.selection_s = spending.spent_s();
  std::vector<Vec2> nodes{agent_position};
  const int continuation_node =
      add_nodes(nodes, selection.points, parameters.reuse_plan ? terms.continuation : std::nullopt);
  plan.problem = generate_problem(nodes, context.path_planner(), parameters.prune_alpha,
                                  parameters.prune_rule);
  const std::optional<PlanAction> continuing = fly_to(plan.problem, continuation_node);

  SearchOptions options = SearchOptions::from(parameters);
  options.deliberation_delay_s = terms.deliberation_delay_s;
  const SearchModel model = search_model(context);
  // The floor is what every replan searches: only the caller's deadline may cut it. The budget
  // bounds the growth beyond it.
  SearchSession session(model, plan.problem, options, deadline, work);
  // Each N_pfs draws its root from a copy of one stream of its own, so a larger one is a fresh
  // draw that does not depend on which sizes came before, and the search's streams stay apart.
  const Rng root_stream = search_rng.split(kRootStream);
  const auto root_of = [&](int n_pfs) {
    Rng draw = root_stream;
    SearchRoot root;
    root.belief = replan_steps::subsample_all(belief, n_pfs, draw);
    root.time_s = time_s;
    root.progress = progress;
    return root;
  };

  SearchIteration answer =
      session.run(root_of(parameters.n_pfs), parameters.depth, parameters.n_obs, search_rng);
  ++work.iterations;
  if (budget.clock != nullptr) session.set_deadline(budget);
  if (!answer.completed) {
    work.deadline_hit = true;
    work.stop = GrowthStop::deadline;
    answer_from_partial(answer, plan);
  } else {
    answer_with(answer, parameters.n_pfs, plan);
    const auto room_s = [&] {
      double room = parameters.deliberation_budget_s - spending.spent_s();
      if (budget.clock != nullptr) room = std::min(room, budget.at_s - budget.clock->now_s());
      return room;
    };
    const auto run = [&](const Step& step) {
      ++work.iterations;
      return session.run(root_of(step.n_pfs), step.depth, step.n_obs, search_rng);
    };
    answer = grow(answer, parameters, terms, price, room_s, run, spending, plan);
  }
  if (continuing) record_continuation(answer, *continuing, plan);
  work.deliberation_s = spending.spent_s();
  work.time_used_s = deadline.now_s() - clock_start_s;
  return plan;
}

}  // namespace aloft
