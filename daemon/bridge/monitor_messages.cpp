#include "bridge/monitor_messages.hpp"

#include "bridge/world_checks.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace aloft::bridge {
namespace {

agent_belief_t agent_message(const AgentBelief& agent, bool classified) {
  agent_belief_t out;
  out.agent_id = agent.id;
  const ParticleSet& set = agent.particles;
  out.particle_count = static_cast<std::int32_t>(set.size());
  out.effective_sample_size = agent.effective_sample_size;
  out.classified = classified;
  double total = 0.0;
  for (const double w : set.weight) total += w;
  const std::size_t stride =
      std::max<std::size_t>(1, (set.size() + kBeliefSamples - 1) / kBeliefSamples);
  for (std::size_t j = 0; j < set.size(); j += stride) {
    out.x_m.push_back(set.x[j]);
    out.y_m.push_back(set.y[j]);
    out.weight.push_back(total > 0.0 ? set.weight[j] / total : 0.0);
  }
  out.num_samples = static_cast<std::int32_t>(out.x_m.size());
  out.mean_x_m = agent.moments.mean.x();
  out.mean_y_m = agent.moments.mean.y();
  out.covariance_xx_m2 = agent.moments.covariance(0, 0);
  out.covariance_xy_m2 = agent.moments.covariance(0, 1);
  out.covariance_yy_m2 = agent.moments.covariance(1, 1);
  return out;
}

plan_action_t action_message(const PlanAction& action, const Plan& plan, const Mission& mission) {
  plan_action_t out;
  out.target_node = -1;
  switch (action.kind) {
    case ActionKind::fly:
      out.kind = plan_action_t::KIND_FLY;
      if (action.edge >= 0 && action.edge < static_cast<int>(plan.problem.edges.size()))
        out.target_node = plan.problem.edges[action.edge].to;
      break;
    case ActionKind::classify:
      out.kind = plan_action_t::KIND_CLASSIFY;
      if (action.target >= 0 && action.target < static_cast<int>(mission.agents.size()))
        out.target_id = mission.agents[action.target].id;
      break;
    case ActionKind::finish: out.kind = plan_action_t::KIND_FINISH; break;
  }
  return out;
}

}  // namespace

belief_t to_message(const BeliefSnapshot& belief, const MissionProgress& progress,
                    std::int64_t utime) {
  belief_t out;
  out.utime = utime;
  out.sim_time_s = belief.time_s;
  const bool parallel = progress.classified.size() == belief.agents.size();
  for (std::size_t i = 0; i < belief.agents.size(); ++i) {
    out.agents.push_back(agent_message(belief.agents[i], parallel && progress.classified[i]));
  }
  out.num_agents = static_cast<std::int32_t>(out.agents.size());
  return out;
}

plan_t to_message(const Plan& plan, const Mission& mission, const PlanMessageContext& context,
                  std::int64_t utime) {
  plan_t out;
  out.utime = utime;
  out.sequence = context.sequence;
  out.sim_time_s = context.time_s;
  for (const Vec2& node : plan.problem.nodes) {
    out.node_x_m.push_back(node.x());
    out.node_y_m.push_back(node.y());
  }
  out.num_nodes = static_cast<std::int32_t>(out.node_x_m.size());
  for (const ProblemEdge& edge : plan.problem.edges) {
    plan_edge_t e;
    e.from_node = edge.from;
    e.to_node = edge.to;
    e.length_m = edge.path.length_m;
    for (const Vec2& w : edge.path.waypoints) {
      e.x_m.push_back(w.x());
      e.y_m.push_back(w.y());
    }
    e.num_vertices = static_cast<std::int32_t>(e.x_m.size());
    out.edges.push_back(std::move(e));
  }
  out.num_edges = static_cast<std::int32_t>(out.edges.size());
  if (plan.has_action) {
    out.chosen_action = action_message(plan.action, plan, mission);
  } else {
    out.chosen_action.kind = plan_action_t::KIND_NONE;
    out.chosen_action.target_node = -1;
  }
  for (const PlanAction& action : plan.sequence)
    out.action_sequence.push_back(action_message(action, plan, mission));
  out.num_actions = static_cast<std::int32_t>(out.action_sequence.size());
  out.depth_reached = plan.figures.depth_reached;
  out.nodes_expanded = static_cast<std::int64_t>(plan.figures.nodes_expanded);
  out.point_utility_evaluations = static_cast<std::int64_t>(plan.figures.utility_evaluations);
  out.simulation_steps = static_cast<std::int64_t>(plan.figures.simulation_steps);
  out.plan_time_ms = context.plan_time_ms;
  out.deadline_ms = context.deadline_ms;
  out.expected_value = plan.figures.expected_value;
  const PlanFigures& f = plan.figures;
  out.n_points = f.n_pg_used;
  out.n_obs = f.n_obs_used;
  out.n_search_particles = f.n_pfs_used;
  out.n_selection_particles = f.n_pps_used;
  out.iterations = f.iterations;
  out.growth_stop = static_cast<std::int32_t>(f.stop);  // numbered alike (a test checks)
  out.price_per_s = f.price_per_s;
  out.declined_gain = f.declined_gain;
  out.declined_cost_ms = 1e3 * f.declined_cost_s;
  out.has_continuation = f.has_continuation;
  out.continue_value = f.continue_value;
  out.kept = f.kept;
  return out;
}

namespace {

int agent_index(const Mission& mission, const std::string& id) {
  for (std::size_t i = 0; i < mission.agents.size(); ++i)
    if (mission.agents[i].id == id) return static_cast<int>(i);
  return -1;
}

// The agent's sample as free-motion particles, weights renormalised; or why not.
std::string particles_of(const agent_belief_t& agent, const Mission& mission, ParticleSet& set) {
  const auto n = static_cast<std::size_t>(agent.num_samples);
  if (agent.num_samples <= 0 || agent.x_m.size() != n || agent.y_m.size() != n ||
      agent.weight.size() != n)
    return "num_samples: " + std::to_string(agent.num_samples) + ", none or not the arrays' size";
  set.motion = MotionKind::free;
  set.resize(n);
  double total = 0.0;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2 p(agent.x_m[j], agent.y_m[j]);
    if (!finite(p) || !inside_world(p, mission))
      return "x_m/y_m[" + std::to_string(j) + "]: outside the world or not finite";
    if (!(agent.weight[j] >= 0.0) || !std::isfinite(agent.weight[j]))
      return "weight[" + std::to_string(j) + "]: negative or not finite";
    set.x[j] = p.x();
    set.y[j] = p.y();
    set.vx[j] = set.vy[j] = 0.0;
    set.weight[j] = agent.weight[j];
    total += agent.weight[j];
  }
  if (!(total > 0.0)) return "weight: the sample weighs nothing";
  for (double& w : set.weight) w /= total;
  return "";
}

// What the replan chose and bought, into `figures`; or why not (the first bad field).
std::string figures_of(const plan_t& message, PlanFigures& figures) {
  const std::pair<const char*, std::int32_t> counts[] = {
      {"depth_reached", message.depth_reached},
      {"n_points", message.n_points},
      {"n_obs", message.n_obs},
      {"n_search_particles", message.n_search_particles},
      {"n_selection_particles", message.n_selection_particles},
      {"iterations", message.iterations}};
  for (const auto& [field, count] : counts) {
    if (count < 0) return std::string(field) + ": " + std::to_string(count) + " is negative";
  }
  if (message.growth_stop < plan_t::GROWTH_FIXED || message.growth_stop > plan_t::GROWTH_DEADLINE)
    return "growth_stop: " + std::to_string(message.growth_stop) + " unknown";
  const std::pair<const char*, double> costs[] = {{"price_per_s", message.price_per_s},
                                                  {"declined_cost_ms", message.declined_cost_ms}};
  for (const auto& [field, value] : costs) {
    if (!std::isfinite(value) || value < 0.0)
      return std::string(field) + ": negative or not finite";
  }
  const std::pair<const char*, double> values[] = {{"declined_gain", message.declined_gain},
                                                   {"continue_value", message.continue_value}};
  for (const auto& [field, value] : values) {
    if (!std::isfinite(value)) return std::string(field) + ": not finite";
  }
  figures.depth_reached = message.depth_reached;
  figures.expected_value = message.expected_value;
  figures.n_pg_used = message.n_points;
  figures.n_obs_used = message.n_obs;
  figures.n_pfs_used = message.n_search_particles;
  figures.n_pps_used = message.n_selection_particles;
  figures.iterations = message.iterations;
  figures.stop = static_cast<GrowthStop>(message.growth_stop);
  figures.price_per_s = message.price_per_s;
  figures.declined_gain = message.declined_gain;
  figures.declined_cost_s = 1e-3 * message.declined_cost_ms;
  figures.has_continuation = message.has_continuation != 0;
  figures.continue_value = message.continue_value;
  figures.kept = message.kept != 0;
  return "";
}

}  // namespace

Decoded<DecodedBelief> from_message(const belief_t& message, const Mission& mission) {
  if (!std::isfinite(message.sim_time_s) || message.sim_time_s < 0.0)
    return Decoded<DecodedBelief>::fail("sim_time_s: negative or not finite");
  if (message.num_agents != static_cast<std::int32_t>(message.agents.size()))
    return Decoded<DecodedBelief>::fail("num_agents: not the array's size");
  DecodedBelief out;
  out.belief.time_s = message.sim_time_s;
  out.belief.agents.resize(mission.agents.size());
  out.progress.classified.assign(mission.agents.size(), false);
  std::vector<bool> seen(mission.agents.size(), false);
  for (std::size_t k = 0; k < message.agents.size(); ++k) {
    const agent_belief_t& agent = message.agents[k];
    const std::string field = "agents[" + std::to_string(k) + "]";
    const int i = agent_index(mission, agent.agent_id);
    if (i < 0 || seen[i])
      return Decoded<DecodedBelief>::fail(field + ".agent_id: '" + agent.agent_id +
                                          "' unknown or twice");
    seen[i] = true;
    AgentBelief& belief = out.belief.agents[i];
    belief.id = agent.agent_id;
    belief.kind = mission.agents[i].kind;
    const std::string why = particles_of(agent, mission, belief.particles);
    if (!why.empty()) return Decoded<DecodedBelief>::fail(field + "." + why);
    belief.effective_sample_size = agent.effective_sample_size;
    belief.moments.mean = Vec2(agent.mean_x_m, agent.mean_y_m);
    out.progress.classified[i] = agent.classified;
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) return Decoded<DecodedBelief>::fail("agents: no '" + mission.agents[i].id + "'");
  }
  return Decoded<DecodedBelief>::ok(std::move(out));
}

Decoded<DecodedPlan> from_message(const plan_t& message, const Mission& mission) {
  using Result = Decoded<DecodedPlan>;
  if (!std::isfinite(message.sim_time_s) || message.sim_time_s < 0.0)
    return Result::fail("sim_time_s: negative or not finite");
  const auto nodes = static_cast<std::size_t>(std::max(0, message.num_nodes));
  if (message.num_nodes <= 0 || message.node_x_m.size() != nodes ||
      message.node_y_m.size() != nodes)
    return Result::fail("num_nodes: none or not the arrays' size");
  if (message.num_edges != static_cast<std::int32_t>(message.edges.size()))
    return Result::fail("num_edges: not the array's size");
  DecodedPlan out;
  out.time_s = message.sim_time_s;
  Problem& problem = out.plan.problem;
  for (std::size_t n = 0; n < nodes; ++n) {
    const Vec2 p(message.node_x_m[n], message.node_y_m[n]);
    if (!finite(p) || !inside_world(p, mission))
      return Result::fail("node_x_m/node_y_m[" + std::to_string(n) +
                          "]: outside the world or not finite");
    problem.nodes.push_back(p);
  }
  problem.edges_from.resize(nodes);
  for (std::size_t k = 0; k < message.edges.size(); ++k) {
    const plan_edge_t& e = message.edges[k];
    const std::string field = "edges[" + std::to_string(k) + "]";
    if (e.from_node < 0 || e.to_node < 0 || e.from_node >= message.num_nodes ||
        e.to_node >= message.num_nodes)
      return Result::fail(field + ": from_node/to_node not a node");
    const auto vertices = static_cast<std::size_t>(std::max(0, e.num_vertices));
    if (e.num_vertices < 2 || e.x_m.size() != vertices || e.y_m.size() != vertices)
      return Result::fail(field + ".num_vertices: under 2 or not the arrays' size");
    ProblemEdge edge;
    edge.from = e.from_node;
    edge.to = e.to_node;
    edge.path.length_m = e.length_m;
    for (std::size_t v = 0; v < vertices; ++v) {
      const Vec2 p(e.x_m[v], e.y_m[v]);
      if (!finite(p) || !inside_world(p, mission))
        return Result::fail(field + ".x_m/y_m[" + std::to_string(v) +
                            "]: outside the world or not finite");
      edge.path.waypoints.push_back(p);
    }
    problem.edges_from[static_cast<std::size_t>(edge.from)].push_back(static_cast<int>(k));
    problem.edges.push_back(std::move(edge));
  }
  const plan_action_t& action = message.chosen_action;
  switch (action.kind) {
    case plan_action_t::KIND_NONE: break;
    case plan_action_t::KIND_FLY: {
      for (const int k : problem.edges_from[0]) {
        if (problem.edges[static_cast<std::size_t>(k)].to == action.target_node) {
          out.plan.action = {ActionKind::fly, k, -1};
          out.plan.has_action = true;
        }
      }
      if (!out.plan.has_action)
        return Result::fail("chosen_action.target_node: no edge from node 0 to " +
                            std::to_string(action.target_node));
      break;
    }
    case plan_action_t::KIND_CLASSIFY: {
      const int target = agent_index(mission, action.target_id);
      if (target < 0 || mission.agents[target].kind != AgentKind::target)
        return Result::fail("chosen_action.target_id: '" + action.target_id +
                            "' is not an observation target");
      out.plan.action = {ActionKind::classify, -1, target};
      out.plan.has_action = true;
      break;
    }
    case plan_action_t::KIND_FINISH:
      out.plan.action = {ActionKind::finish, -1, -1};
      out.plan.has_action = true;
      break;
    default: return Result::fail("chosen_action.kind: " + std::to_string(action.kind) + " unknown");
  }
  if (out.plan.has_action) out.plan.sequence.push_back(out.plan.action);
  const std::string why = figures_of(message, out.plan.figures);
  if (!why.empty()) return Result::fail(why);
  return Result::ok(std::move(out));
}

}  // namespace aloft::bridge
