// Lock-step episodes (lib/execution/episode.*): determinism per seed, the deliberation models'
// charges, hovering versus flying while deliberating, and the greedy and oracle policies, on short
// hand-built worlds and one short random world.
#include "aloft/config/episode_options.hpp"
#include "aloft/execution/episode.hpp"

#include "aloft/world/random_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace aloft {
namespace {

// An empty 200 m world, the vehicle at (10, 10), one 20 m finish area in the far corner, no
// agents: the planner's only business is to get there, so its plans are long flights.
Scenario corner_world(double duration_s = 60.0) {
  Scenario scenario;
  scenario.mission.name = "corner";
  scenario.mission.duration_s = duration_s;
  scenario.mission.vehicle.start = {10.0, 10.0};
  scenario.mission.finish_areas.push_back({Box{{170.0, 170.0}, {190.0, 190.0}}, 30.0});
  return scenario;
}

// corner_world plus a free target beside the route and a road danger far from it, whose priors
// are honest but wide.
Scenario easy_world() {
  Scenario scenario = corner_world(60.0);
  scenario.seed = 5;
  Mission& mission = scenario.mission;
  mission.roads = RoadNetwork({"a", "b", "c"}, {{150, 0}, {200, 0}, {200, 60}}, {{0, 1}, {1, 2}});
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.max_speed_mps = 2.0;
  target.prior = {{60.0, 50.0}, 15.0};
  mission.agents.push_back(target);
  scenario.truth.push_back({{55.0, 45.0}, {0.0, 0.0}});
  AgentSpec danger;
  danger.id = "d1";
  danger.kind = AgentKind::danger;
  danger.motion = MotionKind::road;
  danger.prior = {{190.0, 5.0}, 15.0};
  mission.agents.push_back(danger);
  scenario.truth.push_back({{195.0, 0.0}, {1.0, 0.0}});
  return scenario;
}

// A clock that moves on by a fixed amount each time it is read.
class SteppingClock : public Clock {
 public:
  explicit SteppingClock(double step_s) : step_s_(step_s) {}
  double now_s() const override {
    const double now = now_s_;
    now_s_ += step_s_;
    return now;
  }

 private:
  double step_s_;
  mutable double now_s_ = 0.0;
};

void expect_identical(const EpisodeResult& a, const EpisodeResult& b) {
  EXPECT_EQ(a.score.time_cost, b.score.time_cost);
  EXPECT_EQ(a.score.danger_cost, b.score.danger_cost);
  EXPECT_EQ(a.score.classification_reward, b.score.classification_reward);
  EXPECT_EQ(a.score.finish_reward, b.score.finish_reward);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.end, b.end);
  EXPECT_EQ(a.classified, b.classified);
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.plans_made, b.plans_made);
  EXPECT_EQ(a.plans_applied, b.plans_applied);
  EXPECT_EQ(a.mean_deliberation_s, b.mean_deliberation_s);
  EXPECT_EQ(a.max_deliberation_s, b.max_deliberation_s);
  EXPECT_EQ(a.mean_depth_reached, b.mean_depth_reached);
  EXPECT_EQ(a.utility_evaluations, b.utility_evaluations);
  EXPECT_EQ(a.simulation_steps, b.simulation_steps);
  EXPECT_EQ(a.refused_commands, b.refused_commands);
  ASSERT_EQ(a.plans.size(), b.plans.size());
  for (std::size_t i = 0; i < a.plans.size(); ++i) {
    EXPECT_EQ(a.plans[i].requested_s, b.plans[i].requested_s) << "plan " << i;
    EXPECT_EQ(a.plans[i].position_at_request, b.plans[i].position_at_request) << "plan " << i;
    EXPECT_EQ(a.plans[i].figures.expected_value, b.plans[i].figures.expected_value) << "plan " << i;
  }
}

TEST(EpisodeTest, SameSeedSameEpisodeBitForBitAndAnotherSeedDiffers) {
  Scenario world = make_random_world(3);
  world.mission.duration_s = 30.0;
  const EpisodeOptions options;  // aloft planner, counted, Table 1
  const EpisodeResult a = run_episode(world, options, 11);
  const EpisodeResult b = run_episode(world, options, 11);
  ASSERT_GT(a.plans_made, 1);
  expect_identical(a, b);

  // Another seed changes the estimator's and the planner's draws (not the world's truth).
  const EpisodeResult c = run_episode(world, options, 12);
  const bool differs = c.utility_evaluations != a.utility_evaluations ||
                       c.simulation_steps != a.simulation_steps || c.value != a.value ||
                       c.plans_made != a.plans_made;
  EXPECT_TRUE(differs);
}

TEST(EpisodeTest, CountedChargesTheFormulaAndPaysForItInTime) {
  const Scenario world = corner_world();
  EpisodeOptions off;
  off.dynamics.sd = SimulatedDynamicsMode::off;
  EpisodeOptions counted = off;
  counted.dynamics.sd = SimulatedDynamicsMode::counted;
  // Large (a replan of some 3500 utility evaluations costs about a second of hovering) yet small
  // enough that the paid run still finishes within the minute.
  counted.dynamics.utility_evaluation_cost_s = 3e-4;
  counted.dynamics.simulation_step_cost_s = 5e-4;
  counted.dynamics.utility_particle_cost_s = 2e-5;
  counted.dynamics.simulation_particle_cost_s = 3e-5;

  const EpisodeResult free_run = run_episode(world, off, 1);
  const EpisodeResult paid_run = run_episode(world, counted, 1);
  ASSERT_TRUE(free_run.finished);
  ASSERT_FALSE(free_run.plans.empty());
  ASSERT_FALSE(paid_run.plans.empty());
  for (const EpisodePlanRecord& record : free_run.plans) {
    EXPECT_EQ(record.charged_s, 0.0);
    EXPECT_TRUE(record.took_effect);
  }
  EXPECT_EQ(free_run.max_deliberation_s, 0.0);

  const EpisodePlanRecord& first = paid_run.plans.front();
  EXPECT_EQ(first.requested_s, 0.0);
  const SimulatedDynamics& costs = counted.dynamics;
  const double formula_s =
      static_cast<double>(first.figures.utility_evaluations) * costs.utility_evaluation_cost_s +
      static_cast<double>(first.figures.utility_particle_terms) * costs.utility_particle_cost_s +
      static_cast<double>(first.figures.simulation_steps) * costs.simulation_step_cost_s +
      static_cast<double>(first.figures.simulation_particle_steps) *
          costs.simulation_particle_cost_s;
  ASSERT_GT(formula_s, kEpisodeStep_s);
  EXPECT_EQ(first.deliberation_s, formula_s);
  // Rounded up to whole steps: at most one step more, never less.
  const double steps = first.charged_s / kEpisodeStep_s;
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
  EXPECT_GE(first.charged_s, formula_s - 1e-9);
  EXPECT_LT(first.charged_s, formula_s + kEpisodeStep_s);
  // The first plan cannot act before its deliberation has ended; the vehicle waited at the start.
  EXPECT_DOUBLE_EQ(first.effect_s, first.charged_s);
  ASSERT_TRUE(first.took_effect);
  EXPECT_EQ(first.position_at_effect, world.mission.vehicle.start);
  EXPECT_GE(paid_run.max_deliberation_s, first.charged_s);

  // Hovering costs c_t per second: the paid run finishes later and pays more. It cannot finish
  // before the first charge plus the shortest flight to the area (160·√2 m at v).
  ASSERT_TRUE(paid_run.finished);
  EXPECT_GT(paid_run.score.time_cost, free_run.score.time_cost);
  const double shortest_flight_s = 160.0 * std::sqrt(2.0) / world.mission.vehicle.speed_mps;
  EXPECT_GE(paid_run.score.time_cost,
            world.mission.time_cost_per_s * (first.charged_s + shortest_flight_s) - 1e-9);
  EXPECT_GT(paid_run.mean_deliberation_s, 0.0);
  EXPECT_EQ(paid_run.finished, free_run.finished);
}

TEST(EpisodeTest, PlanWhileFlyingKeepsMovingWhileUnderHoverTheVehicleWaits) {
  const Scenario world = corner_world();
  EpisodeOptions hover;
  hover.dynamics.sd = SimulatedDynamicsMode::counted;
  hover.dynamics.utility_evaluation_cost_s = 1e-3;
  hover.dynamics.simulation_step_cost_s = 1e-3;
  EpisodeOptions flying = hover;
  flying.dynamics.plan_while_flying = true;

  const EpisodeResult hovered = run_episode(world, hover, 2);
  const EpisodeResult flew = run_episode(world, flying, 2);
  ASSERT_GE(hovered.plans.size(), 2u);
  ASSERT_GE(flew.plans.size(), 2u);
  int checked = 0;
  for (std::size_t i = 0; i < hovered.plans.size(); ++i) {
    const EpisodePlanRecord& record = hovered.plans[i];
    if (!record.took_effect || record.charged_s == 0.0) continue;
    EXPECT_EQ(record.position_at_effect, record.position_at_request) << "plan " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1);
  // The second plan is requested mid-flight (T_r after the first took effect, 200 m from the
  // goal at 8 m/s): flying on, the vehicle covers speed × charged time while the planner thinks.
  const EpisodePlanRecord& second = flew.plans[1];
  ASSERT_TRUE(second.took_effect);
  ASSERT_GT(second.charged_s, 0.0);
  const double moved_m = (second.position_at_effect - second.position_at_request).norm();
  EXPECT_NEAR(moved_m, world.mission.vehicle.speed_mps * second.charged_s, 1e-6);
  // And it arrives sooner for it.
  EXPECT_LT(flew.score.time_cost, hovered.score.time_cost);
}

TEST(EpisodeTest, AnticipationHandsTheLastChargedTimeToTheSearchOnlyWhenTheAgentHovers) {
  const Scenario world = corner_world();
  EpisodeOptions blind;
  blind.parameters.anticipate_deliberation = false;
  blind.dynamics.sd = SimulatedDynamicsMode::counted;
  blind.dynamics.utility_evaluation_cost_s = 1e-3;
  blind.dynamics.simulation_step_cost_s = 1e-3;
  EpisodeOptions anticipating = blind;
  anticipating.parameters.anticipate_deliberation = true;

  const EpisodeResult a = run_episode(world, blind, 3);
  const EpisodeResult b = run_episode(world, anticipating, 3);
  ASSERT_GE(a.plans.size(), 2u);
  ASSERT_GE(b.plans.size(), 2u);
  // The first plan has no last one to go by: the same search. The second starts from the root
  // advanced by the first's charged time, one counted simulation step more (no agents here, so the
  // actions, and their steps, are the same).
  EXPECT_EQ(b.plans[0].figures.simulation_steps, a.plans[0].figures.simulation_steps);
  EXPECT_EQ(b.plans[0].charged_s, a.plans[0].charged_s);
  EXPECT_EQ(b.plans[1].requested_s, a.plans[1].requested_s);
  EXPECT_EQ(b.plans[1].figures.simulation_steps, a.plans[1].figures.simulation_steps + 1);

  // Flying while planning, or deliberation free: nothing to anticipate, the same episode.
  for (const bool flying : {true, false}) {
    EpisodeOptions x = blind, y = anticipating;
    if (flying) {
      x.dynamics.plan_while_flying = y.dynamics.plan_while_flying = true;
    } else {
      x.dynamics.sd = y.dynamics.sd = SimulatedDynamicsMode::off;
    }
    expect_identical(run_episode(world, x, 3), run_episode(world, y, 3));
  }
}

TEST(EpisodeTest, GreedyFliesStraightToTheFinishAndScoresItsReward) {
  const Scenario world = corner_world();
  EpisodeOptions options;
  options.planner = "greedy";
  const EpisodeResult result = run_episode(world, options, 4);
  ASSERT_TRUE(result.finished);
  EXPECT_EQ(result.utility_evaluations, 0u);
  EXPECT_EQ(result.refused_commands, 0);
  EXPECT_EQ(result.score.finish_reward, 30.0);
  EXPECT_EQ(result.score.danger_cost, 0.0);

  // The goal is the area's nearest point moved tolerance + 1 m = 2 m in: (172, 172), a straight
  // flight of L = 162·√2 m. The executor sees arrival at the first step boundary within 1 m of the
  // goal, so at t ≥ (L − 1)/v and t ≤ L/v + one step; the finish command's first substep then
  // finishes (one more step). Between those the score is R_fa − c_t · t.
  const Mission& mission = world.mission;
  const double v = mission.vehicle.speed_mps;
  const double length_m = 162.0 * std::sqrt(2.0);
  const double earliest_s = (length_m - options.executor.arrival_tolerance_m) / v + kEpisodeStep_s;
  const double latest_s = length_m / v + 2.0 * kEpisodeStep_s;
  EXPECT_GE(result.sim_time_s, earliest_s - 1e-9);
  EXPECT_LE(result.sim_time_s, latest_s + 1e-9);
  EXPECT_NEAR(result.value, 30.0 - mission.time_cost_per_s * result.sim_time_s, 1e-9);
  EXPECT_NEAR(result.value, 30.0 - mission.time_cost_per_s * length_m / v,
              mission.time_cost_per_s * 2.0 * kEpisodeStep_s);
}

TEST(EpisodeTest, OracleRunsAndFinishesInAnEasyWorld) {
  const Scenario world = easy_world();
  EpisodeOptions options;
  options.planner = "oracle";
  options.dynamics.sd = SimulatedDynamicsMode::off;
  const EpisodeResult result = run_episode(world, options, 6);
  EXPECT_TRUE(result.finished);
  EXPECT_GT(result.plans_made, 0);
  EXPECT_EQ(result.refused_commands, 0);
  EXPECT_GT(result.score.finish_reward, 0.0);
}

TEST(EpisodeTest, MeasuredChargesTheClocksAdvance) {
  const Scenario world = corner_world(30.0);
  EpisodeOptions options;
  options.dynamics.sd = SimulatedDynamicsMode::measured;
  const SteppingClock clock(0.5);  // read once before and once after each replan
  const EpisodeResult result = run_episode(world, options, 8, &clock);
  ASSERT_FALSE(result.plans.empty());
  for (const EpisodePlanRecord& record : result.plans) {
    EXPECT_EQ(record.deliberation_s, 0.5);
    EXPECT_NEAR(record.charged_s, 0.5, 1e-12);
  }
  EXPECT_NEAR(result.mean_deliberation_s, 0.5, 1e-12);

  EXPECT_THROW(run_episode(world, options, 8, nullptr), std::invalid_argument);
}

TEST(EpisodeTest, BadOptionsAreRefused) {
  const Scenario world = corner_world(5.0);
  EpisodeOptions options;
  options.dynamics.utility_evaluation_cost_s = -1.0;
  EXPECT_THROW(run_episode(world, options, 1), std::invalid_argument);
  options = {};
  options.dynamics.simulation_step_cost_s = std::nan("");
  EXPECT_THROW(run_episode(world, options, 1), std::invalid_argument);
  options = {};
  options.dynamics.simulation_particle_cost_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(run_episode(world, options, 1), std::invalid_argument);
  options = {};
  options.planning_budget_s = 0.0;
  EXPECT_THROW(run_episode(world, options, 1), std::invalid_argument);
}

TEST(EpisodeTest, AnUnknownPlannerIsRefusedByName) {
  EpisodeOptions options;
  options.planner = "paper";
  try {
    run_episode(corner_world(5.0), options, 1);
    FAIL() << "run_episode flew planner 'paper'";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(),
                 "run_episode: planner: unknown planner 'paper'; known: aloft, greedy, oracle");
  }
}

TEST(EpisodeTest, TheConfigsPlannerKindIsTheEpisodesPlanner) {
  AloftConfig config;
  EXPECT_EQ(episode_options(config).planner, "aloft");
  config.planner_kind = "greedy";
  EXPECT_EQ(episode_options(config).planner, "greedy");
}

}  // namespace
}  // namespace aloft
