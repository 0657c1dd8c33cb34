// What aloftd publishes for monitors (daemon/bridge/monitor_messages.*): ALOFT_BELIEF carries at
// most 100 particles per agent with the whole filter's moments, and ALOFT_PLAN the problem, the
// chosen action by node and id, and the search figures, all surviving the wire.
#include "bridge/monitor_messages.hpp"

#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"

#include "support/lcm_wire.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;
using test::over_the_wire;

std::shared_ptr<const BeliefSnapshot> belief_after_a_second(const Mission& mission) {
  Rng rng(5);
  Estimator estimator(mission, rng);
  const std::vector<std::optional<Vec2>> none(mission.agents.size());
  for (int k = 0; k < 10; ++k)
    estimator.tick(0.1, Camera::omnidirectional(mission.vehicle.start, 60.0), none, rng);
  return estimator.snapshot();
}

TEST(BridgeMonitorMessages, BeliefCarriesAnEvenSampleAndTheWholeFiltersMoments) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  progress.classified.back() = true;
  const belief_t message = over_the_wire(to_message(*belief, progress, 77));
  EXPECT_EQ(message.utime, 77);
  EXPECT_EQ(message.sim_time_s, belief->time_s);
  ASSERT_EQ(message.num_agents, static_cast<int>(mission.agents.size()));
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    const agent_belief_t& a = message.agents[i];
    const AgentBelief& b = belief->agents[i];
    EXPECT_EQ(a.agent_id, b.id);
    EXPECT_EQ(a.particle_count, static_cast<int>(b.particles.size()));
    // 500 particles, every 5th: exactly 100, the first one first.
    EXPECT_EQ(a.num_samples, 100);
    EXPECT_EQ(a.x_m[0], b.particles.x[0]);
    EXPECT_EQ(a.y_m[1], b.particles.y[5]);
    double total = 0.0, sample = 0.0;
    for (const double w : b.particles.weight) total += w;
    for (std::size_t j = 0; j < b.particles.size(); j += 5) sample += b.particles.weight[j] / total;
    double carried = 0.0;
    for (const double w : a.weight) carried += w;
    EXPECT_NEAR(carried, sample, 1e-12);  // one sum in another order
    EXPECT_EQ(a.mean_x_m, b.moments.mean.x());
    EXPECT_EQ(a.covariance_xy_m2, b.moments.covariance(0, 1));
    EXPECT_EQ(a.effective_sample_size, b.effective_sample_size);
    EXPECT_EQ(a.classified != 0, i + 1 == mission.agents.size());
  }
}

TEST(BridgeMonitorMessages, PlanCarriesTheProblemTheActionsAndTheFigures) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  PlannerParameters parameters;
  parameters.depth = 2;
  parameters.n_obs = 2;
  const PlanningContext context(mission, parameters);
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  Rng rng(3);
  const Plan plan = replan(context, parameters, *belief, mission.vehicle.start, belief->time_s,
                           progress, Deadline::never(), rng);
  ASSERT_TRUE(plan.has_action);
  const plan_t message =
      over_the_wire(to_message(plan, mission, {12, belief->time_s, 3.5, 500.0}, 1));
  EXPECT_EQ(message.sequence, 12);
  ASSERT_EQ(message.num_nodes, static_cast<int>(plan.problem.nodes.size()));
  EXPECT_EQ(message.node_x_m[0], mission.vehicle.start.x());
  ASSERT_EQ(message.num_edges, static_cast<int>(plan.problem.edges.size()));
  for (std::size_t e = 0; e < plan.problem.edges.size(); ++e) {
    EXPECT_EQ(message.edges[e].from_node, plan.problem.edges[e].from);
    EXPECT_EQ(message.edges[e].to_node, plan.problem.edges[e].to);
    EXPECT_EQ(message.edges[e].num_vertices,
              static_cast<int>(plan.problem.edges[e].path.waypoints.size()));
  }
  ASSERT_EQ(message.num_actions, static_cast<int>(plan.sequence.size()));
  const auto expect_action = [&](const plan_action_t& a, const PlanAction& b) {
    switch (b.kind) {
      case ActionKind::fly:
        EXPECT_EQ(a.kind, plan_action_t::KIND_FLY);
        EXPECT_EQ(a.target_node, plan.problem.edges[b.edge].to);
        break;
      case ActionKind::classify:
        EXPECT_EQ(a.kind, plan_action_t::KIND_CLASSIFY);
        EXPECT_EQ(a.target_id, mission.agents[b.target].id);
        break;
      case ActionKind::finish:
        EXPECT_EQ(a.kind, plan_action_t::KIND_FINISH);
        break;
    }
  };
  expect_action(message.chosen_action, plan.action);
  for (std::size_t k = 0; k < plan.sequence.size(); ++k)
    expect_action(message.action_sequence[k], plan.sequence[k]);
  EXPECT_EQ(message.depth_reached, plan.figures.depth_reached);
  EXPECT_EQ(message.point_utility_evaluations,
            static_cast<std::int64_t>(plan.figures.utility_evaluations));
  EXPECT_EQ(message.simulation_steps, static_cast<std::int64_t>(plan.figures.simulation_steps));
  EXPECT_EQ(message.plan_time_ms, 3.5);
  EXPECT_EQ(message.deadline_ms, 500.0);
  EXPECT_EQ(message.expected_value, plan.figures.expected_value);

  Plan empty;
  const plan_t none = to_message(empty, mission, {}, 1);
  EXPECT_EQ(none.chosen_action.kind, plan_action_t::KIND_NONE);
  EXPECT_EQ(none.chosen_action.target_node, -1);
}

}  // namespace
}  // namespace aloft::bridge
