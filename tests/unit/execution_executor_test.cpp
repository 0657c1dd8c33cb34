#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "aloft/execution/executor.hpp"
#include "aloft/sim/simulator.hpp"

namespace aloft {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt_s = 0.05;

// An open 200 m world, the vehicle at (10, 10); a danger (agent 0) and a target (agent 1), both
// free and at rest far away from the flight unless a test moves them.
Scenario scenario() {
  Scenario s;
  s.mission.name = "executor-test";
  s.mission.vehicle.start = {10.0, 10.0};
  AgentSpec danger;
  danger.id = "d0";
  danger.kind = AgentKind::danger;
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.max_speed_mps = 2.0;
  s.mission.agents = {danger, target};
  s.truth = {{{190.0, 190.0}, {0.0, 0.0}}, {{190.0, 10.0}, {0.0, 0.0}}};
  return s;
}

AgentBelief agent_at(AgentKind kind, const std::vector<Vec2>& points) {
  AgentBelief a;
  a.kind = kind;
  a.particles.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    a.particles.x[i] = points[i].x();
    a.particles.y[i] = points[i].y();
    a.particles.vx[i] = a.particles.vy[i] = 0.0;
    a.particles.weight[i] = 1.0 / static_cast<double>(points.size());
  }
  return a;
}

BeliefSnapshot belief(const std::vector<Vec2>& danger, const std::vector<Vec2>& target) {
  BeliefSnapshot b;
  b.agents = {agent_at(AgentKind::danger, danger), agent_at(AgentKind::target, target)};
  return b;
}

MissionProgress progress(bool target_classified = false, bool finished = false) {
  return {{false, target_classified}, finished};
}

// Nodes (10, 10), (50, 10), (50, 50); edge 0: 0 → 1 straight, edge 1: 1 → 2 straight, edge 2:
// 0 → 2 by way of (50, 10).
std::shared_ptr<const Plan> plan_of(std::vector<PlanAction> sequence) {
  auto plan = std::make_shared<Plan>();
  plan->problem.nodes = {{10.0, 10.0}, {50.0, 10.0}, {50.0, 50.0}};
  plan->problem.edges = {{0, 1, {{{10.0, 10.0}, {50.0, 10.0}}, 40.0}},
                         {1, 2, {{{50.0, 10.0}, {50.0, 50.0}}, 40.0}},
                         {0, 2, {{{10.0, 10.0}, {50.0, 10.0}, {50.0, 50.0}}, 80.0}}};
  plan->has_action = !sequence.empty();
  if (!sequence.empty()) plan->action = sequence.front();
  plan->sequence = std::move(sequence);
  return plan;
}

PlanAction fly(int edge) { return {ActionKind::fly, edge, -1}; }
PlanAction classify(int target) { return {ActionKind::classify, -1, target}; }
PlanAction finish() { return {ActionKind::finish, -1, -1}; }

TEST(Executor, FliesAnEdgeWithTheSimulatorAndAsksForAReplanOnArrival) {
  Simulator sim(scenario());
  Executor executor(sim.mission());
  // A danger belief beside the route, so the greedy camera turns as the vehicle passes it.
  const BeliefSnapshot b = belief({{30.0, 40.0}}, {{190.0, 10.0}});
  executor.set_plan(plan_of({fly(2)}), 0.0);

  Command previous;
  bool have_previous = false;
  int heading_changes = 0, spurious = 0;
  bool saw_period = false;
  std::optional<double> arrived_s;
  for (int k = 0; k < 400 && !arrived_s; ++k) {
    const ExecutorOutput out = executor.tick(sim.time_s(), sim.vehicle_position(), b, progress());
    if (k == 0) {
      EXPECT_EQ(out.command.action, Action::fly);
      ASSERT_EQ(out.command.waypoints.size(), 2u);  // the first waypoint (the node left) skipped
      EXPECT_EQ(out.command.waypoints[0], Vec2(50.0, 10.0));
      EXPECT_EQ(out.command.waypoints[1], Vec2(50.0, 50.0));
      EXPECT_FALSE(out.status.needs_replan);
    }
    // The sequence id changes exactly when the command's content does (remaining waypoints only
    // ever shrink from the front).
    if (have_previous) {
      const bool same_id = out.command.sequence == previous.sequence;
      EXPECT_EQ(same_id, !out.status.new_command);
      if (same_id) {
        EXPECT_EQ(out.command.camera_heading_rad, previous.camera_heading_rad);
        EXPECT_EQ(out.command.action, previous.action);
      } else {
        EXPECT_GT(out.command.sequence, previous.sequence);
        if (out.command.camera_heading_rad != previous.camera_heading_rad)
          ++heading_changes;
        else if (out.command.action == previous.action)
          ++spurious;
      }
    }
    if (out.status.replan_reason == ReplanReason::period) saw_period = true;
    if (out.status.action_complete) {
      arrived_s = sim.time_s();
      EXPECT_TRUE(out.status.needs_replan);
      EXPECT_EQ(out.status.replan_reason, ReplanReason::action_complete);
      EXPECT_EQ(out.status.mode, ExecutorMode::hovering);
      EXPECT_EQ(out.command.action, Action::hover);
      EXPECT_TRUE(out.status.new_command);
    } else {
      EXPECT_EQ(out.status.mode, ExecutorMode::acting);
    }
    previous = out.command;
    have_previous = true;
    sim.step(kDt_s, out.command);
  }
  ASSERT_TRUE(arrived_s.has_value());
  EXPECT_EQ(sim.refused_commands(), 0) << sim.last_refusal();
  EXPECT_LE((sim.vehicle_position() - Vec2(50.0, 50.0)).norm(), 1.0);
  // 80 m at 8 m/s is 10 s; the executor sees arrival within 1 m (1/8 s early) at a 0.05 s tick,
  // so 9.85…10.0 s. Later would mean a re-sent command sent the vehicle back to a passed waypoint.
  EXPECT_GE(*arrived_s, 9.85);
  EXPECT_LE(*arrived_s, 10.0 + 1e-9);
  EXPECT_TRUE(saw_period);  // T_r = 2 s passed during the flight without a new plan
  EXPECT_GE(heading_changes, 2);
  EXPECT_EQ(spurious, 0);  // no new id without a new heading or action (passing (50, 10) is none)
}

// Review of issue 15: aloftd made a new executor at every new mission, whose ids began at 1
// again, and the vehicle refused them as going back until its command-loss timeout.
TEST(Executor, AnExecutorTakingOverGoesOnFromThePreviousOnesSequence) {
  const Scenario s = scenario();
  const BeliefSnapshot b = belief({{40.0, 10.0}}, {{0.0, 10.0}});
  Executor first(s.mission);
  first.set_plan(plan_of({classify(1)}), 0.0);
  const ExecutorOutput before = first.tick(0.0, {10.0, 10.0}, b, progress());
  EXPECT_EQ(first.next_sequence(), before.command.sequence + 1);
  ExecutorOptions options;
  options.first_sequence = first.next_sequence();
  Executor second(s.mission, options);
  second.set_plan(plan_of({classify(1)}), 0.0);
  const ExecutorOutput after = second.tick(0.0, {10.0, 10.0}, b, progress());
  EXPECT_GT(after.command.sequence, before.command.sequence);
}
TEST(Executor, ClassifyHoversWithTheCameraOnTheTarget) {
  const Scenario s = scenario();
  Executor executor(s.mission);
  // A strong danger east (greedy would look there), the target west of the vehicle.
  const BeliefSnapshot b = belief({{40.0, 10.0}}, {{-10.0 + 10.0, 10.0}, {-9.0 + 10.0, 10.0}});
  executor.set_plan(plan_of({classify(1)}), 0.0);
  double t = 0.0;
  ExecutorOutput out = executor.tick(t, {10.0, 10.0}, b, progress());
  EXPECT_EQ(out.command.action, Action::classify);
  EXPECT_EQ(out.command.target, 1);
  EXPECT_TRUE(out.command.waypoints.empty());
  EXPECT_NEAR(out.command.camera_heading_rad, kPi, 1e-12);
  const std::uint64_t id = out.command.sequence;
  for (int k = 1; k < 20; ++k) {  // up to 0.95 s: not yet complete
    t += kDt_s;
    out = executor.tick(t, {10.0, 10.0}, b, progress());
    EXPECT_FALSE(out.status.action_complete) << t;
    EXPECT_EQ(out.command.sequence, id);  // nothing changed: the same command goes on
  }
  t += kDt_s;  // 20 additions of 0.05: 1.0 up to rounding
  out = executor.tick(t, {10.0, 10.0}, b, progress());
  EXPECT_TRUE(out.status.action_complete);
  EXPECT_EQ(out.status.replan_reason, ReplanReason::action_complete);
  EXPECT_EQ(out.command.action, Action::hover);
  EXPECT_NE(out.command.sequence, id);

  // Classified early: complete at once.
  executor.set_plan(plan_of({classify(1)}), t);
  out = executor.tick(t, {10.0, 10.0}, b, progress());
  EXPECT_FALSE(out.status.action_complete);
  out = executor.tick(t + 0.1, {10.0, 10.0}, b, progress(true));
  EXPECT_TRUE(out.status.action_complete);
}

TEST(Executor, FinishIsSentAndEndsTheEpisode) {
  Scenario s = scenario();
  s.mission.finish_areas = {{{{0.0, 0.0}, {20.0, 20.0}}, 30.0}};
  Simulator sim(s);
  Executor executor(sim.mission());
  const BeliefSnapshot b = belief({{190.0, 190.0}}, {{190.0, 10.0}});
  executor.set_plan(plan_of({finish()}), 0.0);
  ExecutorOutput out = executor.tick(0.0, sim.vehicle_position(), b, progress());
  EXPECT_EQ(out.command.action, Action::finish);
  EXPECT_EQ(out.status.mode, ExecutorMode::acting);
  sim.step(kDt_s, out.command);
  EXPECT_EQ(sim.episode_end(), EpisodeEnd::finished);
  out = executor.tick(sim.time_s(), sim.vehicle_position(), b, progress(false, true));
  EXPECT_EQ(out.status.mode, ExecutorMode::finished);
  EXPECT_FALSE(out.status.needs_replan);
  EXPECT_FALSE(out.status.new_command);
}

TEST(Executor, ADeferredPeriodRequestComesBackOnePeriodLaterWithThePlanKept) {
  const Scenario s = scenario();
  ExecutorOptions options;
  options.classify_duration_s = 100.0;  // an action that outlasts several periods
  Executor executor(s.mission, options);
  const BeliefSnapshot b = belief({{190.0, 190.0}}, {{30.0, 10.0}});
  executor.set_plan(plan_of({classify(1)}), 0.0);
  double t = 0.0;
  for (int k = 0; k < 40; ++k, t += kDt_s) executor.tick(t, {10.0, 10.0}, b, progress());
  const ExecutorOutput due = executor.tick(t, {10.0, 10.0}, b, progress());
  ASSERT_EQ(due.status.replan_reason, ReplanReason::period);
  executor.defer_replan(t);
  const ExecutorOutput after = executor.tick(t, {10.0, 10.0}, b, progress());
  EXPECT_FALSE(after.status.needs_replan);
  EXPECT_EQ(after.status.mode, ExecutorMode::acting);
  EXPECT_EQ(after.command.sequence, due.command.sequence);  // the same action goes on
  const double deferred_s = t;
  for (; t < deferred_s + 1.9; t += kDt_s) {
    EXPECT_FALSE(executor.tick(t, {10.0, 10.0}, b, progress()).status.needs_replan) << t;
  }
  t = deferred_s + 2.0;
  EXPECT_EQ(executor.tick(t, {10.0, 10.0}, b, progress()).status.replan_reason,
            ReplanReason::period);
  EXPECT_THROW(executor.defer_replan(std::nan("")), std::invalid_argument);
}

TEST(Executor, ReplanPeriodRaisesNeedsReplanUntilTheNextPlan) {
  const Scenario s = scenario();
  ExecutorOptions options;
  options.classify_duration_s = 100.0;  // an action that outlasts T_r
  Executor executor(s.mission, options);
  const BeliefSnapshot b = belief({{190.0, 190.0}}, {{30.0, 10.0}});
  executor.set_plan(plan_of({classify(1)}), 0.0);
  double t = 0.0;
  for (int k = 0; k < 40; ++k, t += kDt_s)  // 0 … 1.95 s
    EXPECT_FALSE(executor.tick(t, {10.0, 10.0}, b, progress()).status.needs_replan) << t;
  ExecutorOutput out = executor.tick(t, {10.0, 10.0}, b, progress());  // 2.0 up to rounding
  EXPECT_TRUE(out.status.needs_replan);
  EXPECT_EQ(out.status.replan_reason, ReplanReason::period);
  EXPECT_EQ(out.status.mode, ExecutorMode::acting);  // the action goes on meanwhile
  out = executor.tick(t + kDt_s, {10.0, 10.0}, b, progress());
  EXPECT_TRUE(out.status.needs_replan);  // a level, until set_plan
  executor.set_plan(plan_of({classify(1)}), t + kDt_s);
  EXPECT_FALSE(executor.tick(t + kDt_s, {10.0, 10.0}, b, progress()).status.needs_replan);
}

TEST(Executor, WithoutAPlanItHoversAndOnlyHeadingChangesMakeNewCommands) {
  const Scenario s = scenario();
  Executor executor(s.mission);
  const BeliefSnapshot north = belief({{10.0, 40.0}}, {{190.0, 10.0}});
  ExecutorOutput out = executor.tick(0.0, {10.0, 10.0}, north, progress());
  EXPECT_EQ(out.status.mode, ExecutorMode::no_plan);
  EXPECT_TRUE(out.status.needs_replan);
  EXPECT_EQ(out.status.replan_reason, ReplanReason::no_plan);
  EXPECT_EQ(out.command.action, Action::hover);
  EXPECT_NEAR(out.command.camera_heading_rad, 0.5 * kPi, 1e-12);
  const std::uint64_t first = out.command.sequence;

  out = executor.tick(0.05, {10.0, 10.0}, north, progress());
  EXPECT_EQ(out.command.sequence, first);  // identical heading: no new id
  EXPECT_FALSE(out.status.new_command);

  const BeliefSnapshot east = belief({{40.0, 10.0}}, {{190.0, 10.0}});
  out = executor.tick(0.10, {10.0, 10.0}, east, progress());
  EXPECT_GT(out.command.sequence, first);
  EXPECT_NEAR(out.command.camera_heading_rad, 0.0, 1e-12);

  // Nothing in range: the heading is kept, and so is the command.
  const std::uint64_t east_id = out.command.sequence;
  const BeliefSnapshot far = belief({{190.0, 190.0}}, {{190.0, 10.0}});
  out = executor.tick(0.15, {10.0, 10.0}, far, progress());
  EXPECT_EQ(out.command.sequence, east_id);
  EXPECT_EQ(out.status.camera.relevance, 0.0);
}

TEST(Executor, ContinueSequenceFliesTheNextEdgeWhileTheReplanIsAsked) {
  const Scenario s = scenario();
  const BeliefSnapshot b = belief({{190.0, 190.0}}, {{190.0, 10.0}});
  for (const bool go_on : {false, true}) {
    ExecutorOptions options;
    options.continue_sequence = go_on;
    Executor executor(s.mission, options);
    executor.set_plan(plan_of({fly(0), fly(1)}), 0.0);
    executor.tick(0.0, {10.0, 10.0}, b, progress());
    const ExecutorOutput out = executor.tick(5.0, {50.0, 10.0}, b, progress());
    EXPECT_TRUE(out.status.needs_replan);
    EXPECT_EQ(out.status.replan_reason, ReplanReason::action_complete);
    if (go_on) {
      EXPECT_EQ(out.status.mode, ExecutorMode::acting);
      EXPECT_EQ(out.status.action_index, 1);
      EXPECT_EQ(out.command.action, Action::fly);
      ASSERT_EQ(out.command.waypoints.size(), 1u);
      EXPECT_EQ(out.command.waypoints[0], Vec2(50.0, 50.0));
    } else {
      EXPECT_EQ(out.status.mode, ExecutorMode::hovering);
      EXPECT_EQ(out.command.action, Action::hover);
    }
  }
}

TEST(Executor, BadPlansAndTicksAreRefusedByName) {
  const Scenario s = scenario();
  Executor executor(s.mission);
  const BeliefSnapshot b = belief({{190.0, 190.0}}, {{190.0, 10.0}});
  const auto good = plan_of({fly(0)});
  executor.set_plan(good, 0.0);
  try {
    executor.set_plan(plan_of({fly(5)}), 0.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("edge 5"), std::string::npos) << e.what();
  }
  EXPECT_EQ(executor.plan(), good);                                                     // kept
  EXPECT_THROW(executor.set_plan(plan_of({classify(0)}), 0.0), std::invalid_argument);  // a danger
  executor.tick(1.0, {10.0, 10.0}, b, progress());
  EXPECT_THROW(executor.tick(0.5, {10.0, 10.0}, b, progress()), std::invalid_argument);
  EXPECT_THROW(executor.tick(1.5, {NAN, 10.0}, b, progress()), std::invalid_argument);
  EXPECT_THROW(executor.tick(1.5, {10.0, 10.0}, BeliefSnapshot{}, progress()),
               std::invalid_argument);
  ExecutorOptions bad;
  bad.replan_period_s = 0.0;
  EXPECT_THROW(Executor(s.mission, bad), std::invalid_argument);
}

}  // namespace
}  // namespace aloft
