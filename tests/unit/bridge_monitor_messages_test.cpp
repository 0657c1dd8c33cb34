// What aloftd publishes for monitors (daemon/bridge/monitor_messages.*): ALOFT_BELIEF carries at
// most 100 particles per agent with the whole filter's moments, and ALOFT_PLAN the problem, the
// chosen action by node and id, and the search figures with what the replan chose and bought
// (sizes, iterations, why growth stopped, price, declined step, kept), all surviving the wire; both
// read back as the sample, the problem and the choices they carry, and a corrupt one is refused
// naming the field.
#include "bridge/monitor_messages.hpp"

#include "aloft/planning/planner.hpp"
#include "aloft/world/random_world.hpp"

#include "support/lcm_wire.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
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

// The last agent classified, the others not.
MissionProgress last_classified(const Mission& mission) {
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  progress.classified.back() = true;
  return progress;
}

TEST(BridgeMonitorMessages, BeliefCarriesAnEvenSampleAndTheWholeFiltersMoments) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  const MissionProgress progress = last_classified(mission);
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
      case ActionKind::finish: EXPECT_EQ(a.kind, plan_action_t::KIND_FINISH); break;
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
  // What the (paper's) replan chose and bought.
  EXPECT_EQ(message.n_points, plan.figures.n_pg_used);
  EXPECT_EQ(message.n_obs, plan.figures.n_obs_used);
  EXPECT_EQ(message.n_search_particles, plan.figures.n_pfs_used);
  EXPECT_EQ(message.n_selection_particles, plan.figures.n_pps_used);
  EXPECT_EQ(message.iterations, plan.figures.iterations);
  EXPECT_EQ(message.growth_stop, plan_t::GROWTH_FIXED);

  Plan empty;
  const plan_t none = to_message(empty, mission, {}, 1);
  EXPECT_EQ(none.chosen_action.kind, plan_action_t::KIND_NONE);
  EXPECT_EQ(none.chosen_action.target_node, -1);
}

TEST(BridgeMonitorMessages, PlanCarriesWhatTheReplanChoseAndBought) {
  // Every figure set to a value of its own, as the compute-aware planner fills them.
  const Mission mission = make_random_world(8).mission;
  Plan plan;
  PlanFigures& f = plan.figures;
  f.n_pg_used = 7;
  f.n_pps_used = 30;
  f.n_obs_used = 3;
  f.n_pfs_used = 40;
  f.iterations = 5;
  f.stop = GrowthStop::budget;
  f.price_per_s = 0.25;
  f.declined_gain = 1.5;
  f.declined_cost_s = 0.0125;
  f.has_continuation = true;
  f.continue_value = 12.75;
  f.kept = true;
  const plan_t message = over_the_wire(to_message(plan, mission, {}, 1));
  EXPECT_EQ(message.n_points, 7);
  EXPECT_EQ(message.n_selection_particles, 30);
  EXPECT_EQ(message.n_obs, 3);
  EXPECT_EQ(message.n_search_particles, 40);
  EXPECT_EQ(message.iterations, 5);
  EXPECT_EQ(message.growth_stop, plan_t::GROWTH_BUDGET);
  EXPECT_EQ(message.price_per_s, 0.25);
  EXPECT_EQ(message.declined_gain, 1.5);
  EXPECT_DOUBLE_EQ(message.declined_cost_ms, 12.5);
  EXPECT_TRUE(message.has_continuation);
  EXPECT_EQ(message.continue_value, 12.75);
  EXPECT_TRUE(message.kept);
  // Each stop goes out as its own GROWTH_* code.
  const std::pair<GrowthStop, std::int32_t> codes[] = {
      {GrowthStop::fixed, plan_t::GROWTH_FIXED},
      {GrowthStop::value, plan_t::GROWTH_VALUE},
      {GrowthStop::budget, plan_t::GROWTH_BUDGET},
      {GrowthStop::limits, plan_t::GROWTH_LIMITS},
      {GrowthStop::deadline, plan_t::GROWTH_DEADLINE}};
  for (const auto& [stop, code] : codes) {
    f.stop = stop;
    EXPECT_EQ(to_message(plan, mission, {}, 1).growth_stop, code);
  }
  f.kept = false;
  f.has_continuation = false;
  const plan_t fresh = to_message(plan, mission, {}, 1);
  EXPECT_FALSE(fresh.kept);
  EXPECT_FALSE(fresh.has_continuation);
}

Plan a_plan(const Mission& mission, const BeliefSnapshot& belief) {
  const PlannerParameters parameters;
  const PlanningContext context(mission, parameters);
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  Rng rng(3);
  return replan(context, parameters, belief, mission.vehicle.start, belief.time_s, progress,
                Deadline::never(), rng);
}

TEST(BridgeMonitorMessages, ABeliefReadsBackAsItsSampleRenormalised) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  const MissionProgress progress = last_classified(mission);
  const belief_t message = over_the_wire(to_message(*belief, progress, 77));
  const Decoded<DecodedBelief> back = from_message(message, mission);
  ASSERT_TRUE(back.value) << back.error;
  EXPECT_EQ(back.value->belief.time_s, belief->time_s);
  EXPECT_EQ(back.value->progress.classified, progress.classified);
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    const ParticleSet& set = back.value->belief.agents[i].particles;
    ASSERT_EQ(set.size(), 100u);
    EXPECT_EQ(set.x[1], belief->agents[i].particles.x[5]);  // every 5th of 500
    double total = 0.0;
    for (const double w : set.weight) total += w;
    EXPECT_NEAR(total, 1.0, 1e-12);
    EXPECT_EQ(back.value->belief.agents[i].kind, mission.agents[i].kind);
  }
}

TEST(BridgeMonitorMessages, APlanReadsBackAsItsProblemAndChosenAction) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  const Plan plan = a_plan(mission, *belief);
  ASSERT_TRUE(plan.has_action);
  const plan_t message = over_the_wire(to_message(plan, mission, {1, 2.5, 1.0, 500.0}, 1));
  const Decoded<DecodedPlan> back = from_message(message, mission);
  ASSERT_TRUE(back.value) << back.error;
  EXPECT_EQ(back.value->time_s, 2.5);
  const Problem& problem = back.value->plan.problem;
  EXPECT_EQ(problem.nodes, plan.problem.nodes);
  ASSERT_EQ(problem.edges.size(), plan.problem.edges.size());
  for (std::size_t e = 0; e < problem.edges.size(); ++e) {
    EXPECT_EQ(problem.edges[e].path.waypoints, plan.problem.edges[e].path.waypoints);
    EXPECT_EQ(problem.edges[e].path.length_m, plan.problem.edges[e].path.length_m);
  }
  ASSERT_TRUE(back.value->plan.has_action);
  EXPECT_EQ(back.value->plan.action.kind, plan.action.kind);
  EXPECT_EQ(back.value->plan.action.edge, plan.action.edge);
  EXPECT_EQ(back.value->plan.action.target, plan.action.target);
  const PlanFigures& figures = back.value->plan.figures;
  EXPECT_EQ(figures.depth_reached, plan.figures.depth_reached);
  EXPECT_EQ(figures.expected_value, plan.figures.expected_value);
  EXPECT_EQ(figures.n_pg_used, plan.figures.n_pg_used);
  EXPECT_EQ(figures.n_obs_used, plan.figures.n_obs_used);
  EXPECT_EQ(figures.n_pfs_used, plan.figures.n_pfs_used);
  EXPECT_EQ(figures.n_pps_used, plan.figures.n_pps_used);
  EXPECT_EQ(figures.iterations, plan.figures.iterations);
  EXPECT_EQ(figures.stop, plan.figures.stop);
  EXPECT_EQ(figures.kept, plan.figures.kept);
}

TEST(BridgeMonitorMessages, APlansChoicesReadBack) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  Plan plan = a_plan(mission, *belief);
  plan.figures.stop = GrowthStop::deadline;
  plan.figures.price_per_s = 0.5;
  plan.figures.declined_gain = 2.0;
  plan.figures.declined_cost_s = 0.25;
  plan.figures.has_continuation = true;
  plan.figures.continue_value = -3.0;
  plan.figures.kept = true;
  const Decoded<DecodedPlan> back =
      from_message(over_the_wire(to_message(plan, mission, {}, 1)), mission);
  ASSERT_TRUE(back.value) << back.error;
  const PlanFigures& figures = back.value->plan.figures;
  EXPECT_EQ(figures.stop, GrowthStop::deadline);
  EXPECT_EQ(figures.price_per_s, 0.5);
  EXPECT_EQ(figures.declined_gain, 2.0);
  EXPECT_DOUBLE_EQ(figures.declined_cost_s, 0.25);
  EXPECT_TRUE(figures.has_continuation);
  EXPECT_EQ(figures.continue_value, -3.0);
  EXPECT_TRUE(figures.kept);
}

TEST(BridgeMonitorMessages, CorruptBeliefsAndPlansAreRefusedNamingTheField) {
  const Mission mission = make_random_world(8).mission;
  const auto belief = belief_after_a_second(mission);
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  const belief_t good_belief = to_message(*belief, progress, 1);
  belief_t b = good_belief;
  b.agents[0].x_m[3] = std::nan("");
  EXPECT_EQ(from_message(b, mission).error,
            "agents[0].x_m/y_m[3]: outside the world or not finite");
  b = good_belief;
  b.agents[1].agent_id = "nobody";
  EXPECT_EQ(from_message(b, mission).error, "agents[1].agent_id: 'nobody' unknown or twice");
  b = good_belief;
  b.agents.pop_back();
  b.num_agents -= 1;
  EXPECT_EQ(from_message(b, mission).error.rfind("agents: no '", 0), 0u);
  b = good_belief;
  for (double& w : b.agents[0].weight) w = 0.0;
  EXPECT_EQ(from_message(b, mission).error, "agents[0].weight: the sample weighs nothing");

  const plan_t good_plan = to_message(a_plan(mission, *belief), mission, {}, 1);
  plan_t p = good_plan;
  p.node_y_m[1] = 1e9;
  EXPECT_EQ(from_message(p, mission).error,
            "node_x_m/node_y_m[1]: outside the world or not finite");
  p = good_plan;
  p.edges[0].to_node = p.num_nodes;
  EXPECT_EQ(from_message(p, mission).error, "edges[0]: from_node/to_node not a node");
  p = good_plan;
  p.chosen_action.kind = plan_action_t::KIND_FLY;
  p.chosen_action.target_node = 0;  // no edge from node 0 to itself
  EXPECT_EQ(from_message(p, mission).error, "chosen_action.target_node: no edge from node 0 to 0");
  p = good_plan;
  p.chosen_action.kind = 9;
  EXPECT_EQ(from_message(p, mission).error, "chosen_action.kind: 9 unknown");
  // The replan's figures.
  for (const std::int32_t stop : {-1, 5}) {
    p = good_plan;
    p.growth_stop = stop;
    EXPECT_EQ(from_message(p, mission).error, "growth_stop: " + std::to_string(stop) + " unknown");
  }
  p = good_plan;
  p.n_obs = -2;
  EXPECT_EQ(from_message(p, mission).error, "n_obs: -2 is negative");
  p = good_plan;
  p.n_points = -1;
  EXPECT_EQ(from_message(p, mission).error, "n_points: -1 is negative");
  p = good_plan;
  p.n_search_particles = -1;
  EXPECT_EQ(from_message(p, mission).error, "n_search_particles: -1 is negative");
  p = good_plan;
  p.n_selection_particles = -1;
  EXPECT_EQ(from_message(p, mission).error, "n_selection_particles: -1 is negative");
  p = good_plan;
  p.iterations = -1;
  EXPECT_EQ(from_message(p, mission).error, "iterations: -1 is negative");
  p = good_plan;
  p.depth_reached = -1;
  EXPECT_EQ(from_message(p, mission).error, "depth_reached: -1 is negative");
  p = good_plan;
  p.price_per_s = -0.1;
  EXPECT_EQ(from_message(p, mission).error, "price_per_s: negative or not finite");
  p = good_plan;
  p.declined_cost_ms = std::nan("");
  EXPECT_EQ(from_message(p, mission).error, "declined_cost_ms: negative or not finite");
  p = good_plan;
  p.declined_gain = std::numeric_limits<double>::infinity();
  EXPECT_EQ(from_message(p, mission).error, "declined_gain: not finite");
  p = good_plan;
  p.continue_value = std::nan("");
  EXPECT_EQ(from_message(p, mission).error, "continue_value: not finite");
}

}  // namespace
}  // namespace aloft::bridge
