#include "aloft/planning/planner.hpp"

#include "replan_steps.hpp"

#include "aloft/belief/particle_set.hpp"
#include "aloft/planning/point_selection.hpp"
#include "aloft/planning/problem.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace aloft::replan_steps {
namespace {

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("replan: " + what);
}

}  // namespace

void check_input(const Mission& mission, const PlannerParameters& parameters,
                 const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
                 const MissionProgress& progress) {
  const std::size_t agents = mission.agents.size();
  if (belief.agents.size() != agents) {
    reject("the belief snapshot has " + std::to_string(belief.agents.size()) +
           " agents but the mission has " + std::to_string(agents));
  }
  if (progress.classified.size() != agents) {
    reject("progress.classified has " + std::to_string(progress.classified.size()) +
           " flags but the mission has " + std::to_string(agents) + " agents");
  }
  for (std::size_t i = 0; i < agents; ++i) {
    if (belief.agents[i].particles.empty()) {
      reject("the belief of agent '" + mission.agents[i].id + "' has no particles");
    }
  }
  if (!agent_position.allFinite()) reject("the agent position is not finite");
  if (!std::isfinite(time_s)) reject("time_s is not finite");
  if (parameters.n_pps < 1) reject("n_pps = " + std::to_string(parameters.n_pps) + " must be >= 1");
  if (parameters.n_pfs < 1) reject("n_pfs = " + std::to_string(parameters.n_pfs) + " must be >= 1");
}

std::vector<ParticleSet> subsample_all(const BeliefSnapshot& belief, int n, Rng& rng) {
  std::vector<ParticleSet> sets;
  sets.reserve(belief.agents.size());
  for (const AgentBelief& agent : belief.agents) {
    sets.push_back(subsample(agent.particles, static_cast<std::size_t>(n), rng));
  }
  return sets;
}

Problem lone_node(const Vec2& agent_position) {
  Problem problem;
  problem.nodes = {agent_position};
  problem.edges_from.assign(1, {});
  return problem;
}

}  // namespace aloft::replan_steps

namespace aloft {

using replan_steps::kSearchStream;
using replan_steps::kSelectionStream;

SearchModel search_model(const PlanningContext& context) {
  SearchModel model;
  model.mission = &context.mission();
  model.sight_blockers = &context.sight_blockers();
  model.observation_model = &context.observation_model();
  for (std::size_t i = 0; i < context.mission().agents.size(); ++i) {
    model.motions.push_back(&context.motion(i));
  }
  model.point_utility = [&context](std::span<const ParticleSet> particles,
                                   const MissionProgress& progress, const Vec2& p) {
    return expected_point_utility(context, particles, progress, p);
  };
  return model;
}

Plan replan(const PlanningContext& context, const PlannerParameters& parameters,
            const BeliefSnapshot& belief, const Vec2& agent_position, double time_s,
            const MissionProgress& progress, const Deadline& deadline, Rng& rng,
            Deepening deepening, double deliberation_delay_s) {
  const Mission& mission = context.mission();
  replan_steps::check_input(mission, parameters, belief, agent_position, time_s, progress);
  const double start_s = deadline.now_s();
  Plan plan;
  plan.figures.depth_requested = parameters.depth;
  if (progress.finished || time_s >= mission.duration_s) {
    plan.problem = replan_steps::lone_node(agent_position);
    return plan;
  }

  Rng selection_rng = rng.split(kSelectionStream);
  Rng search_rng = rng.split(kSearchStream);
  const std::vector<ParticleSet> selection_particles =
      replan_steps::subsample_all(belief, parameters.n_pps, selection_rng);
  PointSelectionResult selection = select_points(context, parameters, selection_particles, progress,
                                                 agent_position, selection_rng);
  std::vector<Vec2> nodes{agent_position};
  nodes.insert(nodes.end(), selection.points.begin(), selection.points.end());
  plan.problem = generate_problem(nodes, context.path_planner(), parameters.prune_alpha,
                                  parameters.prune_rule);

  SearchRoot root;
  root.belief = replan_steps::subsample_all(belief, parameters.n_pfs, search_rng);
  root.time_s = time_s;
  root.progress = progress;
  SearchOptions options = SearchOptions::from(parameters);
  options.deepening = deepening;
  options.deliberation_delay_s = deliberation_delay_s;
  SearchResult result =
      forward_search(search_model(context), plan.problem, root, options, deadline, search_rng);

  plan.has_action = result.has_action;
  plan.action = result.action;
  plan.sequence = std::move(result.sequence);
  plan.figures = result.figures;
  plan.figures.utility_evaluations += selection.utility_evaluations;
  plan.figures.utility_particle_terms += selection.utility_particle_terms;
  plan.figures.time_used_s = deadline.now_s() - start_s;
  plan.figures.deliberation_s = plan.figures.time_used_s;
  plan.figures.n_pg_used = parameters.n_pg;
  plan.figures.n_pps_used = parameters.n_pps;
  plan.figures.n_obs_used = parameters.n_obs;
  plan.figures.n_pfs_used = parameters.n_pfs;
  return plan;
}

}  // namespace aloft
