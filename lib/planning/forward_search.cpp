#include "aloft/planning/forward_search.hpp"

#include "aloft/belief/observation_update.hpp"
#include "aloft/belief/resampling.hpp"
#include "aloft/world/camera.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace aloft {
namespace {

// Stream ids for Rng::split, so the search's engines never coincide with another consumer's.
constexpr std::uint64_t kSearchStream = 0x5EA4C4;
constexpr std::uint64_t kDelayStream = 0x0DE1A7;  // the root's advance, split from kSearchStream's
// A flight whose length exceeds a whole number of steps by less than this fraction of a step gets
// no extra sliver of a step (rounding in path lengths would otherwise add one now and then).
constexpr double kStepRoundingFraction = 1e-9;
// docs/model.md §4: resample when the effective sample size falls below half the particle count.
constexpr double kResampleFraction = 0.5;
// F's flights to finish areas see the dangers predicted to the middle of each of this many parts.
constexpr int kDangerChunks = 2;

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("forward_search: " + what);
}

bool positive_finite(double value) { return value > 0.0 && std::isfinite(value); }

void check_model(const SearchModel& model) {
  if (model.mission == nullptr) reject("SearchModel::mission is null");
  if (model.sight_blockers == nullptr) reject("SearchModel::sight_blockers is null");
  if (model.observation_model == nullptr) reject("SearchModel::observation_model is null");
  const std::size_t agents = model.mission->agents.size();
  if (model.motions.size() != agents) {
    reject("SearchModel::motions has " + std::to_string(model.motions.size()) +
           " entries but the mission has " + std::to_string(agents) + " agents");
  }
  for (std::size_t i = 0; i < agents; ++i) {
    if (model.motions[i] == nullptr)
      reject("SearchModel::motions[" + std::to_string(i) + "] is null");
  }
  if (!positive_finite(model.mission->vehicle.speed_mps))
    reject("the vehicle speed is not positive");
}

void check_root(const SearchModel& model, const SearchRoot& root) {
  const std::vector<AgentSpec>& agents = model.mission->agents;
  if (root.belief.size() != agents.size()) {
    reject("the belief has " + std::to_string(root.belief.size()) +
           " particle sets but the mission has " + std::to_string(agents.size()) + " agents");
  }
  if (root.progress.classified.size() != agents.size()) {
    reject("progress.classified has " + std::to_string(root.progress.classified.size()) +
           " flags but the mission has " + std::to_string(agents.size()) + " agents");
  }
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const ParticleSet& set = root.belief[i];
    const std::string where = "belief of agent '" + agents[i].id + "'";
    if (set.empty()) reject(where + " has no particles");
    if (set.motion != model.motions[i]->kind) reject(where + " has the wrong motion kind");
    const std::size_t n = set.size();
    const bool road = set.motion == MotionKind::road;
    const bool consistent =
        set.x.size() == n && set.y.size() == n && set.vx.size() == (road ? 0 : n) &&
        set.vy.size() == (road ? 0 : n) && set.link.size() == (road ? n : 0) &&
        set.distance_m.size() == (road ? n : 0) && set.speed_mps.size() == (road ? n : 0) &&
        set.direction.size() == (road ? n : 0);
    if (!consistent) reject(where + ": its arrays disagree in length");
  }
  if (!std::isfinite(root.time_s)) reject("the root time is not finite");
}

void check_problem(const Problem& problem) {
  const auto nodes = static_cast<int>(problem.nodes.size());
  if (nodes == 0) reject("the problem has no nodes (node 0 must be the agent)");
  if (problem.edges_from.size() != problem.nodes.size()) {
    reject("problem.edges_from has " + std::to_string(problem.edges_from.size()) + " lists for " +
           std::to_string(nodes) + " nodes");
  }
  for (int node = 0; node < nodes; ++node) {
    if (!problem.nodes[node].allFinite())
      reject("problem node " + std::to_string(node) + " is not finite");
    for (const int e : problem.edges_from[node]) {
      const std::string where = "problem.edges_from[" + std::to_string(node) + "]";
      if (e < 0 || e >= static_cast<int>(problem.edges.size())) {
        reject(where + " names edge " + std::to_string(e) + ", which does not exist");
      }
      const ProblemEdge& edge = problem.edges[e];
      if (edge.from != node)
        reject(where + " lists edge " + std::to_string(e) + ", which leaves another node");
      if (edge.to < 0 || edge.to >= nodes) reject("edge " + std::to_string(e) + " goes to no node");
      if (edge.path.waypoints.empty()) reject("edge " + std::to_string(e) + " has an empty path");
      for (const Vec2& w : edge.path.waypoints) {
        if (!w.allFinite()) reject("edge " + std::to_string(e) + " has a non-finite waypoint");
      }
    }
  }
}

void check_options(const SearchOptions& options) {
  if (options.depth < 1) reject("depth = " + std::to_string(options.depth) + " must be >= 1");
  if (options.n_obs < 1) reject("n_obs = " + std::to_string(options.n_obs) + " must be >= 1");
  if (!positive_finite(options.tau_plan_s)) {
    reject("tau_plan_s = " + std::to_string(options.tau_plan_s) + " must be positive and finite");
  }
  if (!positive_finite(options.classify_duration_s)) {
    reject("classify_duration_s = " + std::to_string(options.classify_duration_s) +
           " must be positive and finite");
  }
  if (!(options.deliberation_delay_s >= 0.0) || !std::isfinite(options.deliberation_delay_s)) {
    reject("deliberation_delay_s = " + std::to_string(options.deliberation_delay_s) +
           " must be zero or positive and finite");
  }
}

// Walks a polyline at increasing distances from its start.
class PathCursor {
 public:
  explicit PathCursor(const std::vector<Vec2>& waypoints) : waypoints_(waypoints) {}

  // The point at `distance_m` along the path (clamped to its end); distances must not decrease.
  Vec2 at(double distance_m) {
    while (segment_ + 1 < waypoints_.size()) {
      const Vec2& a = waypoints_[segment_];
      const Vec2& b = waypoints_[segment_ + 1];
      const double length = (b - a).norm();
      if (distance_m - start_m_ <= length) {
        return length > 0.0 ? Vec2(a + (b - a) * ((distance_m - start_m_) / length)) : a;
      }
      start_m_ += length;
      ++segment_;
    }
    return waypoints_.back();
  }

 private:
  const std::vector<Vec2>& waypoints_;
  std::size_t segment_ = 0;
  double start_m_ = 0.0;  // path distance at waypoints_[segment_]
};

double polyline_length(const std::vector<Vec2>& waypoints) {
  double length = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i)
    length += (waypoints[i] - waypoints[i - 1]).norm();
  return length;
}

struct State {
  std::vector<ParticleSet> belief;
  std::vector<double> unclassified;  // per agent: probability a target is still unclassified
  int node = 0;
  double time_s = 0.0;
  bool over = false;  // finished, or the mission's time ran out
};

class Search {
 public:
  Search(const SearchModel& model, const Problem& problem, const SearchOptions& options,
         const Deadline& deadline, PlanFigures& figures)
      : model_(model),
        mission_(*model.mission),
        problem_(problem),
        options_(options),
        deadline_(deadline),
        figures_(figures) {
    edge_lengths_.reserve(problem.edges.size());
    for (const ProblemEdge& edge : problem.edges)
      edge_lengths_.push_back(polyline_length(edge.path.waypoints));
    one_try_probability_.assign(mission_.agents.size(), 0.0);
    for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
      const AgentSpec& agent = mission_.agents[i];
      if (agent.kind == AgentKind::danger) has_dangers_ = true;
      if (agent.kind != AgentKind::target) continue;
      targets_.push_back(i);
      one_try_probability_[i] = -std::expm1(-agent.lambda_max_per_s * options.classify_duration_s);
    }
    utility_progress_.classified.assign(mission_.agents.size(), true);
    utility_progress_.finished = true;  // F carries the finish term
  }

  // The root as the plan will find it when it takes effect: the world has moved on by the
  // deliberation delay while the agent hovered (beliefs predicted, no observation: the real ones
  // reach the estimator, not this plan; one counted simulation step). The hover's reward is the
  // same for every action, so it is left out of their values.
  void advance_to_effect(State& root, Rng rng) {
    const double delay_s =
        std::min(options_.deliberation_delay_s, mission_.duration_s - root.time_s);
    if (!(delay_s > 0.0)) return;
    ++figures_.simulation_steps;
    figures_.simulation_particle_steps += particle_count(root);
    for (std::size_t i = 0; i < root.belief.size(); ++i)
      model_.motions[i]->predict(root.belief[i], delay_s, rng);
    root.time_s += delay_s;
    root.over = root.time_s >= mission_.duration_s;
  }

  // One iteration at `depth` from `root`. False when the deadline stopped it; then only the
  // root actions in `root_values` (those completed) are meaningful.
  bool run(const State& root, int depth, int n_obs, Rng rng) {
    aborted_ = false;
    n_obs_ = n_obs;
    root_values_.clear();
    states_.resize(static_cast<std::size_t>(depth) + 1);
    pv_.assign(static_cast<std::size_t>(depth) + 1, {});
    continuation_.assign(static_cast<std::size_t>(depth) + 1, {});
    // Sized before the recursion: a level holds a reference to its list while deeper levels run.
    actions_.resize(static_cast<std::size_t>(depth) + 1);
    if (!scratch_fits(root)) prepare_scratch(root);
    states_[0] = root;
    value_ = expand(0, depth, rng);
    return !aborted_;
  }

  double value() const { return value_; }
  const std::vector<PlanAction>& principal_variation() const { return pv_[0]; }
  const std::vector<RootActionValue>& root_values() const { return root_values_; }

 private:
  bool scratch_fits(const State& root) const {
    if (scratch_.size() != root.belief.size()) return false;
    for (std::size_t i = 0; i < scratch_.size(); ++i) {
      if (scratch_[i].size() != root.belief[i].size()) return false;
    }
    return true;
  }

  void prepare_scratch(const State& root) {
    scratch_ = root.belief;
    std::size_t largest = 0;
    for (const ParticleSet& set : root.belief) largest = std::max(largest, set.size());
    indices_.resize(largest);
  }

  bool out_of_time() {
    if (!aborted_ && deadline_.expired()) aborted_ = true;
    return aborted_;
  }

  void actions_at(const State& state, std::vector<PlanAction>& actions) const {
    actions.clear();
    for (const int e : problem_.edges_from[state.node]) actions.push_back({ActionKind::fly, e, -1});
    const Vec2& position = problem_.nodes[state.node];
    for (const std::size_t t : targets_) {
      if (state.unclassified[t] > 0.0 &&
          can_classify(state.belief[t], mission_.agents[t], position)) {
        actions.push_back({ActionKind::classify, -1, static_cast<int>(t)});
      }
    }
    if (finish_reward(state.node)) actions.push_back({ActionKind::finish, -1, -1});
  }

  // Whether classifying from `position` can make progress: some particle within Cl_R in sight.
  bool can_classify(const ParticleSet& set, const AgentSpec& agent, const Vec2& position) const {
    const double radius_sq = agent.classification_radius_m * agent.classification_radius_m;
    const double range_sq = mission_.vehicle.camera_range_m * mission_.vehicle.camera_range_m;
    for (std::size_t j = 0, n = set.size(); j < n; ++j) {
      const Vec2 p(set.x[j], set.y[j]);
      const double d_sq = (p - position).squaredNorm();
      if (d_sq < radius_sq && d_sq <= range_sq && model_.sight_blockers->clear(position, p))
        return true;
    }
    return false;
  }

  // The largest reward of the finish areas containing the node; nothing when there is none.
  std::optional<double> finish_reward(int node) const {
    std::optional<double> best;
    for (const FinishArea& area : mission_.finish_areas) {
      if (area.area.contains(problem_.nodes[node]))
        best = std::max(best.value_or(area.reward), area.reward);
    }
    return best;
  }

  // The value of states_[level] searched `remaining` more actions deep; sets pv_[level].
  double expand(std::size_t level, int remaining, const Rng& rng) {
    ++figures_.nodes_expanded;
    pv_[level].clear();
    if (out_of_time()) return 0.0;
    // Each level keeps its own action list: the recursion below would overwrite a shared one.
    std::vector<PlanAction>& actions = actions_[level];
    actions_at(states_[level], actions);
    if (actions.empty()) {
      Rng heuristic_stream = rng;
      return heuristic(states_[level], heuristic_stream);
    }
    double best = -std::numeric_limits<double>::infinity();
    for (const PlanAction& action : actions) {
      const double value = action_value(level, remaining, action, rng);
      if (aborted_) return 0.0;
      if (level == 0) root_values_.push_back({action, value, last_standard_error_});
      if (value > best) {
        best = value;
        pv_[level].assign(1, action);
        pv_[level].insert(pv_[level].end(), continuation_[level].begin(),
                          continuation_[level].end());
      }
    }
    return best;
  }

  // Mean over N_obs sampled observation sequences of the action's reward plus what follows it;
  // continuation_[level] gets what sequence 0 chose below.
  double action_value(std::size_t level, int remaining, const PlanAction& action, const Rng& rng) {
    continuation_[level].clear();
    last_standard_error_ = 0.0;
    if (action.kind == ActionKind::finish) return *finish_reward(states_[level].node);
    double sum = 0.0, sum_squares = 0.0;
    for (int k = 0; k < n_obs_; ++k) {
      Rng node_stream = rng;
      Rng sequence = node_stream.split(static_cast<std::uint64_t>(k));
      State& child = states_[level + 1];
      child = states_[level];
      double value = simulate(child, action, sequence);
      if (aborted_) return 0.0;
      if (!child.over) {
        value +=
            remaining > 1 ? expand(level + 1, remaining - 1, sequence) : heuristic(child, sequence);
        if (aborted_) return 0.0;
        if (k == 0 && remaining > 1) continuation_[level] = pv_[level + 1];
      }
      sum += value;
      sum_squares += value * value;
    }
    const double n = n_obs_;
    const double mean = sum / n;
    // The standard error of the mean over the sequences (deeper levels overwrite it, so it is
    // read at the root only, right after this returns).
    last_standard_error_ =
        n_obs_ > 1 ? std::sqrt(std::max(0.0, (sum_squares - n * mean * mean) / (n - 1.0)) / n)
                   : 0.0;
    return mean;
  }

  double simulate(State& state, const PlanAction& action, Rng& rng) {
    if (action.kind == ActionKind::fly) return fly(state, action.edge, rng);
    return hover(state, options_.classify_duration_s, action.target, rng);
  }

  double fly(State& state, int edge_index, Rng& rng) {
    const ProblemEdge& edge = problem_.edges[edge_index];
    const double length_m = edge_lengths_[edge_index];
    const double speed = mission_.vehicle.speed_mps;
    const double step_m = speed * options_.tau_plan_s;
    const double whole = length_m / step_m;
    const auto steps = static_cast<long>(std::max(1.0, std::ceil(whole - kStepRoundingFraction)));
    PathCursor cursor(edge.path.waypoints);
    double reward = 0.0, done_m = 0.0;
    for (long s = 1; s <= steps && !state.over; ++s) {
      if (out_of_time()) return 0.0;
      const double target_m = s == steps ? length_m : static_cast<double>(s) * step_m;
      double dt = (target_m - done_m) / speed;
      const double left_s = mission_.duration_s - state.time_s;
      if (dt >= left_s) {
        dt = std::max(0.0, left_s);
        state.over = true;
      }
      done_m += dt * speed;
      reward += step(state, cursor.at(done_m), dt, -1, rng);
    }
    if (!state.over) state.node = edge.to;
    return reward;
  }

  double hover(State& state, double duration_s, int target, Rng& rng) {
    const Vec2 position = problem_.nodes[state.node];
    const auto steps = static_cast<long>(
        std::max(1.0, std::ceil(duration_s / options_.tau_plan_s - kStepRoundingFraction)));
    double reward = 0.0, done_s = 0.0;
    for (long s = 1; s <= steps && !state.over; ++s) {
      if (out_of_time()) return 0.0;
      const double target_s =
          s == steps ? duration_s : static_cast<double>(s) * options_.tau_plan_s;
      double dt = target_s - done_s;
      const double left_s = mission_.duration_s - state.time_s;
      if (dt >= left_s) {
        dt = std::max(0.0, left_s);
        state.over = true;
      }
      done_s += dt;
      reward += step(state, position, dt, target, rng);
    }
    return reward;
  }

  // One simulation step of dt ending with the agent at `position`; `classifying` is the target of
  // a classify action (−1: none). Returns the step's expected reward.
  double step(State& state, const Vec2& position, double dt, int classifying, Rng& rng) {
    ++figures_.simulation_steps;
    figures_.simulation_particle_steps += particle_count(state);
    const std::size_t agents = mission_.agents.size();
    for (std::size_t i = 0; i < agents; ++i) model_.motions[i]->predict(state.belief[i], dt, rng);
    const Camera camera = Camera::omnidirectional(position, mission_.vehicle.camera_range_m);
    double reward = -mission_.time_cost_per_s * dt;
    for (std::size_t i = 0; i < agents; ++i) {
      const AgentSpec& agent = mission_.agents[i];
      if (agent.kind == AgentKind::danger) {
        reward -= dt * danger_rate(state.belief[i], agent, position);
      } else if (static_cast<int>(i) == classifying) {
        const double p = classification_probability(state.belief[i], agent, camera, dt);
        reward += agent.reward * p * state.unclassified[i];
        state.unclassified[i] *= 1.0 - p;
      }
    }
    for (std::size_t i = 0; i < agents; ++i) observe(state.belief[i], i, camera, rng);
    state.time_s += dt;
    return reward;
  }

  // Σ_j w_j C_max max(0, 1 − d_j / C_R) over the particles that see the agent.
  double danger_rate(const ParticleSet& set, const AgentSpec& agent, const Vec2& position) const {
    if (!(agent.cost_radius_m > 0.0)) return 0.0;
    const double radius_sq = agent.cost_radius_m * agent.cost_radius_m;
    double rate = 0.0;
    for (std::size_t j = 0, n = set.size(); j < n; ++j) {
      const Vec2 p(set.x[j], set.y[j]);
      const double d_sq = (p - position).squaredNorm();
      if (d_sq >= radius_sq || !model_.sight_blockers->clear(p, position)) continue;
      rate += set.weight[j] * (1.0 - std::sqrt(d_sq) / agent.cost_radius_m);
    }
    return agent.c_max_per_s * rate;
  }

  // Σ_j w_j (1 − exp(−λ_d,j dt)) over the particles the omnidirectional camera sees.
  double classification_probability(const ParticleSet& set, const AgentSpec& agent,
                                    const Camera& camera, double dt) const {
    if (!(agent.classification_radius_m > 0.0)) return 0.0;
    double p = 0.0;
    for (std::size_t j = 0, n = set.size(); j < n; ++j) {
      const Vec2 q(set.x[j], set.y[j]);
      const double d = (q - camera.position()).norm();
      if (d >= agent.classification_radius_m || !camera.visible(q, *model_.sight_blockers))
        continue;
      const double lambda = agent.lambda_max_per_s * (1.0 - d / agent.classification_radius_m);
      p += set.weight[j] * -std::expm1(-lambda * dt);
    }
    return std::clamp(p, 0.0, 1.0);
  }

  // Samples one observation of agent i from its own particles and updates them with it.
  void observe(ParticleSet& set, std::size_t i, const Camera& camera, Rng& rng) {
    const std::size_t n = set.size();
    const double u = rng.uniform();
    double cumulative = 0.0;
    std::size_t pick = n - 1;
    for (std::size_t j = 0; j < n; ++j) {
      cumulative += set.weight[j];
      if (u < cumulative) {
        pick = j;
        break;
      }
    }
    const ObservationModel& model = *model_.observation_model;
    const SightBlockers& blockers = *model_.sight_blockers;
    const std::optional<Vec2> detection =
        model.draw(camera, blockers, Vec2(set.x[pick], set.y[pick]), rng);
    weigh_culled(model, camera, blockers, set.x, set.y, detection, set.weight);
    const NormalisedWeights normalised = normalise_weights(set.weight);
    if (normalised.effective_sample_size < kResampleFraction * static_cast<double>(n)) {
      resample(set, i, rng);
    }
  }

  void resample(ParticleSet& set, std::size_t i, Rng& rng) {
    const std::size_t n = set.size();
    const std::span<std::size_t> picks(indices_.data(), n);
    systematic_indices(set.weight, rng.uniform(), picks);
    ParticleSet& target = scratch_[i];
    for (std::size_t j = 0; j < n; ++j) target.copy_state(set, picks[j], j);
    std::swap(set, target);
    set.set_uniform_weights();
  }

  double heuristic(const State& state, Rng& rng) {
    return finish_term(state, rng) + belief_term(state);
  }

  // F (see the header): the best of never finishing and each reachable finish area, reached by a
  // straight flight charged the dangers' belief cost. Areas are tried best danger-free value
  // first; danger only lowers a value, so the first that cannot beat the best so far ends the loop.
  double finish_term(const State& state, Rng& rng) {
    const Vec2& p = problem_.nodes[state.node];
    const double left_s = mission_.duration_s - state.time_s;
    const double speed = mission_.vehicle.speed_mps;
    double best = -mission_.time_cost_per_s * left_s;
    finish_candidates_.clear();
    for (const FinishArea& area : mission_.finish_areas) {
      const Vec2 goal = area.area.clamp(p);
      const double t = (goal - p).norm() / speed;
      if (t <= left_s) {
        finish_candidates_.push_back({area.reward - mission_.time_cost_per_s * t, goal});
      }
    }
    std::sort(finish_candidates_.begin(), finish_candidates_.end(),
              [](const FinishCandidate& a, const FinishCandidate& b) {
                return a.optimistic > b.optimistic;
              });
    for (const FinishCandidate& candidate : finish_candidates_) {
      if (candidate.optimistic <= best) break;
      const double floor = best - candidate.optimistic;
      best = std::max(
          best, candidate.optimistic + danger_on_the_way(state, p, candidate.goal, floor, rng));
    }
    return best;
  }

  // The dangers' point utility (≤ 0) integrated along the straight flight from `from` to `to`,
  // sampled at the middle of each τ_plan; stops early once it falls to `floor` (the area can no
  // longer win). Without a point utility: 0.
  double danger_on_the_way(const State& state, const Vec2& from, const Vec2& to, double floor,
                           Rng& rng) {
    if (!model_.point_utility || !has_dangers_) return 0.0;
    const double speed = mission_.vehicle.speed_mps;
    const double length_m = (to - from).norm();
    const double step_m = speed * options_.tau_plan_s;
    const auto steps = static_cast<long>(std::ceil(length_m / step_m - kStepRoundingFraction));
    if (steps <= 0) return 0.0;
    heuristic_belief_.assign(state.belief.begin(), state.belief.end());
    for (const std::size_t t : targets_) utility_progress_.classified[t] = true;
    // The flight in kDangerChunks equal parts; each part's samples see the dangers predicted to
    // the part's middle.
    double sum = 0.0, predicted_s = 0.0;
    long s = 0;
    for (int chunk = 0; chunk < kDangerChunks && sum > floor; ++chunk) {
      const double chunk_begin_m = length_m * chunk / kDangerChunks;
      const double chunk_end_m = length_m * (chunk + 1) / kDangerChunks;
      const double middle_s = 0.5 * (chunk_begin_m + chunk_end_m) / speed;
      predict_dangers(middle_s - predicted_s, rng);
      predicted_s = middle_s;
      for (; s < steps && sum > floor; ++s) {
        const double begin_m = static_cast<double>(s) * step_m;
        if (begin_m >= chunk_end_m && chunk + 1 < kDangerChunks) break;
        const double end_m = s + 1 == steps ? length_m : begin_m + step_m;
        const Vec2 at = from + (0.5 * (begin_m + end_m) / length_m) * (to - from);
        sum += (end_m - begin_m) / speed * point_utility(heuristic_belief_, at);
      }
    }
    return sum;
  }

  // Predicts heuristic_belief_'s dangers by dt (one counted simulation step over their
  // particles); targets stay as they are (F ignores them).
  void predict_dangers(double dt_s, Rng& rng) {
    ++figures_.simulation_steps;
    for (std::size_t i = 0; i < heuristic_belief_.size(); ++i) {
      if (mission_.agents[i].kind != AgentKind::danger) continue;
      figures_.simulation_particle_steps += heuristic_belief_[i].size();
      model_.motions[i]->predict(heuristic_belief_[i], dt_s, rng);
    }
  }

  double belief_term(const State& state) {
    if (!model_.point_utility) return 0.0;
    const Vec2& p = problem_.nodes[state.node];
    for (const std::size_t t : targets_) utility_progress_.classified[t] = true;
    const double dangers = point_utility(state, p);
    double value = options_.classify_duration_s * dangers;
    for (const std::size_t t : targets_) {
      const double q = state.unclassified[t];
      if (!(q > 0.0)) continue;
      utility_progress_.classified[t] = false;
      const double with_target = point_utility(state, p);
      utility_progress_.classified[t] = true;
      value += one_try_probability_[t] * q * (with_target - dangers);
    }
    return value;
  }

  static std::uint64_t particle_count(const State& state) {
    std::uint64_t count = 0;
    for (const ParticleSet& set : state.belief) count += set.size();
    return count;
  }

  double point_utility(const State& state, const Vec2& p) { return point_utility(state.belief, p); }

  double point_utility(std::span<const ParticleSet> belief, const Vec2& p) {
    ++figures_.utility_evaluations;
    for (const ParticleSet& set : belief) figures_.utility_particle_terms += set.size();
    return model_.point_utility(belief, utility_progress_, p);
  }

  const SearchModel& model_;
  const Mission& mission_;
  const Problem& problem_;
  const SearchOptions& options_;
  const Deadline& deadline_;
  PlanFigures& figures_;
  std::vector<double> edge_lengths_;
  std::vector<std::size_t> targets_;
  bool has_dangers_ = false;  // without any, F's flights cost no danger and need no prediction
  // Per agent: 1 − exp(−λ_max · classify_duration_s) for targets, the weight of U_ot in B.
  std::vector<double> one_try_probability_;

  // Working storage, sized once and reused, so the search allocates little after its first node.
  std::vector<State> states_;                     // states_[level]: the node searched at level
  std::vector<std::vector<PlanAction>> actions_;  // per level
  std::vector<std::vector<PlanAction>> pv_;       // per level: best action and what follows
  std::vector<std::vector<PlanAction>> continuation_;
  std::vector<ParticleSet> scratch_;  // resampling targets, one per agent
  std::vector<std::size_t> indices_;
  MissionProgress utility_progress_;
  struct FinishCandidate {
    double optimistic = 0.0;  // R_fa − c_t · t_a, no danger
    Vec2 goal{0.0, 0.0};      // the area's point nearest the node
  };
  std::vector<FinishCandidate> finish_candidates_;
  std::vector<ParticleSet> heuristic_belief_;  // F's dangers, predicted to mid-flight
  std::vector<RootActionValue> root_values_;
  bool aborted_ = false;
  double value_ = 0.0;
  int n_obs_ = 1;
  double last_standard_error_ = 0.0;
};

State root_state(const SearchRoot& root, const Mission& mission) {
  State state;
  state.belief = root.belief;
  for (ParticleSet& set : state.belief) normalise_weights(set.weight);
  state.unclassified.assign(mission.agents.size(), 0.0);
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    if (mission.agents[i].kind == AgentKind::target && !root.progress.classified[i]) {
      state.unclassified[i] = 1.0;
    }
  }
  state.time_s = root.time_s;
  state.over = root.progress.finished || root.time_s >= mission.duration_s;
  return state;
}

bool deepens(const SearchOptions& options, const Deadline& deadline) {
  switch (options.deepening) {
    case Deepening::always: return true;
    case Deepening::never: return false;
    case Deepening::automatic: break;
  }
  return deadline.clock != nullptr;
}

// The counts of `after` less those of `before`.
PlanFigures difference(const PlanFigures& after, const PlanFigures& before) {
  PlanFigures work;
  work.nodes_expanded = after.nodes_expanded - before.nodes_expanded;
  work.utility_evaluations = after.utility_evaluations - before.utility_evaluations;
  work.simulation_steps = after.simulation_steps - before.simulation_steps;
  work.utility_particle_terms = after.utility_particle_terms - before.utility_particle_terms;
  work.simulation_particle_steps =
      after.simulation_particle_steps - before.simulation_particle_steps;
  return work;
}

// The best completed root action of an abandoned first iteration.
void answer_from_partial(const std::vector<RootActionValue>& values, SearchResult& result) {
  if (values.empty()) return;
  const auto best = std::max_element(
      values.begin(), values.end(),
      [](const RootActionValue& a, const RootActionValue& b) { return a.value < b.value; });
  result.has_action = true;
  result.action = best->action;
  result.sequence.assign(1, best->action);
  result.root_values = values;
  result.figures.expected_value = best->value;
}

}  // namespace

SearchOptions SearchOptions::from(const PlannerParameters& parameters) {
  SearchOptions options;
  options.depth = parameters.depth;
  options.n_obs = parameters.n_obs;
  options.tau_plan_s = parameters.tau_plan_s;
  options.classify_duration_s = parameters.classify_duration_s;
  return options;
}

struct SearchSession::Impl {
  Impl(const SearchModel& model, const Problem& problem, const SearchOptions& options,
       const Deadline& deadline, PlanFigures& figures)
      : options(options),
        deadline(deadline),
        search(model, problem, this->options, this->deadline, figures) {}
  SearchOptions options;
  Deadline deadline;  // the search reads it, so set_deadline takes effect at the next run
  Search search;
};

SearchSession::SearchSession(const SearchModel& model, const Problem& problem,
                             const SearchOptions& options, const Deadline& deadline,
                             PlanFigures& figures)
    : model_(model), figures_(figures) {
  check_model(model);
  check_problem(problem);
  check_options(options);
  impl_ = std::make_unique<Impl>(model, problem, options, deadline, figures);
}

SearchSession::~SearchSession() = default;

void SearchSession::set_deadline(const Deadline& deadline) { impl_->deadline = deadline; }

SearchIteration SearchSession::run(const SearchRoot& root, int depth, int n_obs, const Rng& rng) {
  check_root(model_, root);
  if (depth < 1) reject("depth = " + std::to_string(depth) + " must be >= 1");
  if (n_obs < 1) reject("n_obs = " + std::to_string(n_obs) + " must be >= 1");
  SearchIteration iteration;
  iteration.depth = depth;
  iteration.n_obs = n_obs;
  const PlanFigures before = figures_;
  const Deadline& deadline = impl_->deadline;
  const double start_s = deadline.now_s();
  State state = root_state(root, *model_.mission);
  const Rng base = Rng(rng).split(kSearchStream);
  if (!state.over) {
    Rng delay_stream = base;
    impl_->search.advance_to_effect(state, delay_stream.split(kDelayStream));
  }
  if (state.over) {
    iteration.completed = true;
  } else {
    Rng stream = base;
    iteration.completed =
        impl_->search.run(state, depth, n_obs, stream.split(static_cast<std::uint64_t>(depth)));
    iteration.root_values = impl_->search.root_values();
    if (iteration.completed) {
      iteration.sequence = impl_->search.principal_variation();
      iteration.value = impl_->search.value();
    }
  }
  iteration.work = difference(figures_, before);
  iteration.time_s = deadline.now_s() - start_s;
  return iteration;
}

SearchResult forward_search(const SearchModel& model, const Problem& problem,
                            const SearchRoot& root, const SearchOptions& options,
                            const Deadline& deadline, Rng& rng) {
  check_model(model);
  check_root(model, root);
  check_problem(problem);
  check_options(options);
  SearchResult result;
  result.figures.depth_requested = options.depth;
  const double start_s = deadline.now_s();
  State state = root_state(root, *model.mission);
  if (state.over) return result;

  Search search(model, problem, options, deadline, result.figures);
  const Rng base = rng.split(kSearchStream);
  Rng delay_stream = base;
  search.advance_to_effect(state, delay_stream.split(kDelayStream));
  if (state.over) return result;
  const int first = deepens(options, deadline) ? 1 : options.depth;
  for (int depth = first; depth <= options.depth; ++depth) {
    Rng stream = base;
    if (!search.run(state, depth, options.n_obs, stream.split(static_cast<std::uint64_t>(depth)))) {
      result.figures.deadline_hit = true;
      if (depth == first) answer_from_partial(search.root_values(), result);
      break;
    }
    result.figures.depth_reached = depth;
    result.sequence = search.principal_variation();
    result.root_values = search.root_values();
    result.has_action = !result.sequence.empty();
    if (result.has_action) result.action = result.sequence.front();
    result.figures.expected_value = search.value();
  }
  result.figures.time_used_s = deadline.now_s() - start_s;
  return result;
}

}  // namespace aloft
