#include <gtest/gtest.h>

#include <sstream>

#include "aloft/sim/scripted_pilot.hpp"

namespace aloft {
namespace {

Polygon square(double x0, double y0, double x1, double y1) {
  return Polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

// A building between the start and the target, two finish areas of different rewards, a danger.
Scenario demo_world(std::uint64_t seed) {
  Scenario scenario;
  scenario.seed = seed;
  Mission& mission = scenario.mission;
  mission.name = "pilot-test";
  mission.vehicle.start = {10.0, 10.0};
  mission.obstacles.push_back({square(60, 20, 90, 70), true, true});
  mission.obstacles.push_back({square(100, 90, 115, 130), true, false});  // a restricted zone
  mission.finish_areas.push_back({Box{{170, 170}, {190, 190}}, 30.0});
  mission.finish_areas.push_back({Box{{10, 170}, {30, 190}}, 15.0});
  AgentSpec danger;
  danger.id = "d0";
  danger.kind = AgentKind::danger;
  danger.prior.mean = {40, 150};
  AgentSpec target;
  target.id = "t1";
  target.kind = AgentKind::target;
  target.max_speed_mps = 2.0;
  target.prior.mean = {138, 45};
  mission.agents = {danger, target};
  scenario.truth = {{{40, 150}, {0, 0}}, {{145, 40}, {0, 0}}};
  return scenario;
}

TEST(ScriptedPilot, ClassifiesTheTargetAndFinishesInTheBestArea) {
  // Classification closes in from within 0.6 Cl_R = 30 m for up to 20 s, so λ_d ≥ 0.5 (1 − 30/50)
  // = 0.2 /s and P(missed) ≤ e^−4 = 0.018 per episode while the target is held in view; 10
  // episodes miss more than 2 with probability C(10,3) 0.018³ < 1e-3.
  int classified = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Scenario scenario = demo_world(seed);
    const EpisodeSummary summary = run_scripted_episode(scenario);
    EXPECT_TRUE(summary.finished) << "seed " << seed;
    EXPECT_EQ(summary.score.finish_reward, 30.0) << "seed " << seed;  // 30 − trip beats 15 − trip
    EXPECT_EQ(summary.refused_commands, 0) << "seed " << seed;
    EXPECT_LT(summary.sim_time_s, scenario.mission.duration_s);
    EXPECT_NEAR(summary.score.time_cost, 0.2 * summary.sim_time_s, 1e-9);
    EXPECT_EQ(summary.score.classification_reward, 50.0 * summary.classified);
    classified += summary.classified;
  }
  EXPECT_GE(classified, 8);
}

TEST(ScriptedPilot, IsDeterministic) {
  std::ostringstream first, second;
  write_summary_json(run_scripted_episode(demo_world(5)), first);
  write_summary_json(run_scripted_episode(demo_world(5)), second);
  EXPECT_EQ(first.str(), second.str());
}

TEST(ScriptedPilot, RunsToTheDurationWhenThereIsNowhereToFinish) {
  Scenario scenario = demo_world(3);
  scenario.mission.finish_areas.clear();
  scenario.mission.duration_s = 60.0;
  const EpisodeSummary summary = run_scripted_episode(scenario);
  EXPECT_FALSE(summary.finished);
  EXPECT_DOUBLE_EQ(summary.sim_time_s, 60.0);
  EXPECT_NEAR(summary.score.time_cost, 12.0, 1e-9);
  EXPECT_EQ(summary.refused_commands, 0);
}

TEST(ScriptedPilot, SummaryIsOneJsonLine) {
  EpisodeSummary summary;
  summary.score = {1.5, 2.0, 50.0, 30.0};
  summary.sim_time_s = 7.5;
  summary.refused_commands = 2;
  summary.classified = 1;
  summary.finished = true;
  std::ostringstream out;
  write_summary_json(summary, out);
  EXPECT_EQ(
      out.str(),
      "{\"value\": 76.5, \"time_cost\": 1.5, \"danger_cost\": 2, \"classification_reward\": 50, "
      "\"finish_reward\": 30, \"sim_time_s\": 7.5, \"refused_commands\": 2, \"classified\": 1, "
      "\"finished\": true}\n");
}

}  // namespace
}  // namespace aloft
