// The problem picture (tools/plot/problem_picture.*): a replan's scene is built as documented
// (belief at the asked time, a plan with an action from node 0) and drawn at the asked size, with
// the buildings in their colour where they are and the chosen action's colour in it; the SVG
// has the asked size too.
#include "picture_test_support.hpp"
#include "problem_picture.hpp"
#include "world_picture.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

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
  ASSERT_TRUE(image.valid());
  EXPECT_EQ(image.width(), 900);
  EXPECT_EQ(image.height(), 640);
  // Buildings are drawn over the utility field; the problem's paths, the particles and the labels
  // go over them. A path crosses at most one row or column of the 9 × 9 samples, so a building
  // crossed by two still keeps more than 3/4 of them.
  int buildings = 0;
  for (const Obstacle& obstacle : scene.scenario.mission.obstacles) {
    if (!(obstacle.no_fly && obstacle.blocks_sight)) continue;
    EXPECT_GT(image.share_of(canvas, obstacle.polygon, kBuilding), 0.75);
    ++buildings;
  }
  EXPECT_EQ(buildings, 4);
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

}  // namespace
}  // namespace aloft::plot
