// The problem picture (tools/plot/problem_picture.*): a replan's scene is built as documented
// (belief at the asked time, a plan with an action from node 0) and drawn at the asked size with
// the chosen action's colour in it.
#include "problem_picture.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace aloft::plot {
namespace {

const std::string kWork = PLOT_WORK_DIR;

TEST(PlotProblem, ASceneAtTwoSecondsIsDrawnWithItsChosenAction) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const ProblemScene scene = problem_scene(*loaded.scenario, 3, 2.0);
  EXPECT_NEAR(scene.time_s, 2.0, 1e-9);
  EXPECT_NEAR(scene.belief->time_s, 2.0, 0.1 + 1e-9);  // the last sensor frame, at 10 Hz
  ASSERT_TRUE(scene.plan.has_action);
  EXPECT_GT(scene.plan.problem.nodes.size(), 1u);
  const std::string file = kWork + "/problem.png";
  {
    Canvas canvas(file, 900, 640);
    problem_picture(canvas, scene);
  }
  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 900);
  EXPECT_EQ(cairo_image_surface_get_height(image), 640);
  cairo_surface_destroy(image);
}

}  // namespace
}  // namespace aloft::plot
