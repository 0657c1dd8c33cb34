// The problem picture (tools/plot/problem_picture.*): a replan's scene is built as documented
// (belief at the asked time, a plan with an action from node 0) and drawn at the asked size, with
// the buildings in their colour where they are and the chosen action's colour in it; the SVG
// has the asked size too.
#include "problem_picture.hpp"
#include "picture_test_support.hpp"
#include "world_picture.hpp"

#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/monitor_messages.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <tuple>

namespace aloft::plot {
namespace {

using testing::kScenarios;
using testing::kWork;
using testing::Png;

ProblemScene scene_at_two_seconds() {
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "default.yaml");
  EXPECT_TRUE(loaded.scenario);
  return problem_scene(*loaded.scenario, 3, 2.0);
}

TEST(PlotProblem, ASceneAtTwoSecondsIsDrawnWithItsBuildingsAndChosenAction) {
  const ProblemScene scene = scene_at_two_seconds();
  EXPECT_NEAR(scene.time_s, 2.0, 1e-9);
  EXPECT_NEAR(scene.belief->time_s, 2.0, 0.1 + 1e-9);  // the last sensor frame, at 10 Hz
  ASSERT_TRUE(scene.plan.has_action);
  EXPECT_GT(scene.plan.problem.nodes.size(), 1u);
  const std::string file = kWork + "/problem.png";
  Canvas canvas(file, 900, 640);
  problem_picture(canvas, scene);

  const Png image(file);
  ASSERT_NO_FATAL_FAILURE(testing::expect_png(image, 900, 640));
  // Buildings are drawn over the utility field; the problem's paths, the particles and the labels
  // go over them.
  EXPECT_EQ(testing::expect_buildings_drawn(image, canvas, scene.scenario.mission), 4);
  EXPECT_TRUE(image.has({0.95, 0.55, 0.0}));  // the chosen action's orange
}

TEST(PlotProblem, ATimeOutsideTheMissionIsRefusedAndLeavesNoFile) {
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "default.yaml");
  ASSERT_TRUE(loaded.scenario);
  for (const double at_s : {-1.0, std::nan(""), 300.0, 1e9}) {
    EXPECT_THROW(problem_scene(*loaded.scenario, 0, at_s), std::invalid_argument) << at_s;
  }
  // An SVG or PDF is written as it is drawn: one whose drawing threw is removed, not left half.
  const std::string file = kWork + "/unfinished.svg";
  try {
    Canvas canvas(file, 640, 480);
    problem_picture(canvas, problem_scene(*loaded.scenario, 0, 1e9));
  } catch (const std::invalid_argument&) {
  }
  EXPECT_FALSE(std::ifstream(file).good());
}

TEST(PlotProblem, TheSvgHasTheAskedSize) {
  const ProblemScene scene = scene_at_two_seconds();
  {
    Canvas canvas(kWork + "/problem.svg", 1000, 700);
    problem_picture(canvas, scene);
  }
  testing::expect_svg(kWork + "/problem.svg", 1000, 700);
}

TEST(PlotProblem, ADaemonsReplanIsReadBackFromItsLcmLog) {
  // A log as aloftd's bus would record it: the mission, a belief, a plan at 2 s, a corrupt plan, a
  // second belief and a plan at 4 s.
  const ProblemScene made = scene_at_two_seconds();
  const Mission& mission = made.scenario.mission;
  MissionProgress progress;
  progress.classified.assign(mission.agents.size(), false);
  progress.classified[static_cast<std::size_t>(testing::first_target(mission))] = true;
  const std::string file = kWork + "/replans.lcmlog";
  {
    lcm::LogFile log(file, "w");
    ASSERT_TRUE(log.good());
    testing::write_event(log, "ALOFT_MISSION", bridge::to_message(mission, 1));
    testing::write_event(log, "ALOFT_BELIEF", bridge::to_message(*made.belief, progress, 1));
    testing::write_event(log, "ALOFT_PLAN",
                         bridge::to_message(made.plan, mission, {1, 2.0, 1, 500}, 1));
    plan_t corrupt = bridge::to_message(made.plan, mission, {2, 3.0, 1, 500}, 1);
    corrupt.node_x_m[0] = std::nan("");
    testing::write_event(log, "ALOFT_PLAN", corrupt);
    BeliefSnapshot later = *made.belief;
    later.time_s = 3.5;
    testing::write_event(log, "ALOFT_BELIEF", bridge::to_message(later, progress, 1));
    testing::write_event(log, "ALOFT_PLAN",
                         bridge::to_message(made.plan, mission, {3, 4.0, 1, 500}, 1));
  }
  // The last plan at or before --at, with the belief before it; before the first plan, the first.
  for (const auto& [at_s, plan_s, belief_s] : {std::tuple{3.0, 2.0, made.belief->time_s},
                                               {10.0, 4.0, 3.5},
                                               {0.0, 2.0, made.belief->time_s}}) {
    const ProblemScene scene = problem_scene_from_log(file, at_s);
    EXPECT_TRUE(scene.from_log);
    EXPECT_EQ(scene.time_s, plan_s) << at_s;
    EXPECT_EQ(scene.belief->time_s, belief_s) << at_s;
    EXPECT_EQ(scene.plan.problem.nodes, made.plan.problem.nodes);
    EXPECT_EQ(scene.plan.action.edge, made.plan.action.edge);
    EXPECT_EQ(scene.progress.classified, progress.classified);
    ASSERT_EQ(scene.notes.size(), 1u);
    EXPECT_EQ(scene.notes[0],
              "ALOFT_PLAN: 1 event(s) skipped, the last: node_x_m/node_y_m[0]: "
              "outside the world or not finite");
  }
  const std::string picture = kWork + "/replan.png";
  {
    Canvas canvas(picture, 900, 640);
    problem_picture(canvas, problem_scene_from_log(file, 10.0));
  }
  const Png image(picture);
  ASSERT_TRUE(image.valid());
  EXPECT_TRUE(image.has({0.95, 0.55, 0.0}));  // the chosen action's orange
  EXPECT_THROW(problem_scene_from_log(kWork + "/none.lcmlog", 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace aloft::plot
