// The episode picture (tools/plot/episode_picture.*): the traced episode is the bench's own (same
// value as run_episode without a trace), sampled to its end, and drawn at the asked size with the
// flown track's colour in it.
#include "episode_picture.hpp"

#include "aloft/config/config.hpp"
#include "aloft/world/scenario_loader.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <string>

namespace aloft::plot {
namespace {

const std::string kWork = PLOT_WORK_DIR;

TEST(PlotEpisode, TheTracedEpisodeIsTheBenchsAndIsDrawn) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const EpisodeScene scene = episode_scene(*loaded.scenario, 2);
  const AloftConfig config;
  EpisodeOptions options;
  options.parameters = config.planner;
  options.dynamics = config.simulated_dynamics;
  options.executor = executor_options(config);
  // Tracing reads, never draws: the same episode bit for bit.
  EXPECT_EQ(scene.result.value, run_episode(*loaded.scenario, options, 2).value);
  ASSERT_GT(scene.trace.steps.size(), 10u);
  EXPECT_EQ(scene.trace.steps.back().time_s, scene.result.sim_time_s);
  EXPECT_EQ(scene.trace.steps.back().score.value(), scene.result.value);
  const std::string file = kWork + "/episode.png";
  {
    Canvas canvas(file, 900, 640);
    episode_picture(canvas, scene);
  }
  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 900);
  EXPECT_EQ(cairo_image_surface_get_height(image), 640);
  cairo_surface_destroy(image);
}

}  // namespace
}  // namespace aloft::plot
