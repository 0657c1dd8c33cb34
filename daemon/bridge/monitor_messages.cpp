#include "bridge/monitor_messages.hpp"

#include <algorithm>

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
    case ActionKind::finish:
      out.kind = plan_action_t::KIND_FINISH;
      break;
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
  return out;
}

}  // namespace aloft::bridge
