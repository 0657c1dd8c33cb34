// The episode picture (tools/plot/episode_picture.*): the traced episode is the bench's own (same
// value as run_episode without a trace), sampled to its end, and drawn at the asked size with the
// flown track's colour in it.
#include "episode_picture.hpp"

#include "aloft/config/config.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"

#include <lcm/lcm-cpp.hpp>
#include <stdexcept>
#include <vector>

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

template <typename Message>
void write(lcm::LogFile& log, const std::string& channel, const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = 0;
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(bytes.size());
  event.data = bytes.data();
  ASSERT_EQ(log.writeEvent(&event), 0);
}

TEST(PlotEpisode, ADaemonRunIsReadBackFromItsLcmLog) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/default.yaml");
  ASSERT_TRUE(loaded.scenario);
  const std::string file = kWork + "/run.lcmlog";
  {
    lcm::LogFile log(file, "w");
    ASSERT_TRUE(log.good());
    write(log, "ALOFT_VEHICLE_STATE", bridge::to_message(bridge::VehicleState{}, 1));  // too early
    write(log, "ALOFT_MISSION", bridge::to_message(loaded.scenario->mission, 1));
    for (int k = 1; k <= 40; ++k) {  // 2 s of states at 20 Hz along x
      bridge::VehicleState state;
      state.time_s = 0.05 * k;
      state.position = {10.0 + k, 10.0};
      write(log, "ALOFT_VEHICLE_STATE", bridge::to_message(state, 1));
    }
    bridge::ScoreReport report;
    report.time_s = 2.0;
    report.score = {0.4, 0.0, 50.0, 0.0};
    report.classified_targets = 1;
    write(log, "ALOFT_SCORE", bridge::to_message(report, 1));
  }
  const EpisodeScene scene = episode_scene_from_log(file);
  EXPECT_EQ(scene.scenario.mission.name, loaded.scenario->mission.name);
  // Sampled every 0.5 s from the first state after the mission (0.05 s), and the last one.
  ASSERT_EQ(scene.trace.steps.size(), 5u);
  EXPECT_DOUBLE_EQ(scene.trace.steps.front().time_s, 0.05);
  EXPECT_EQ(scene.trace.steps.back().vehicle, Vec2(50.0, 10.0));
  EXPECT_DOUBLE_EQ(scene.result.value, 49.6);
  EXPECT_EQ(scene.result.classified, 1);
  EXPECT_THROW(episode_scene_from_log(kWork + "/none.lcmlog"), std::invalid_argument);
}

}  // namespace
}  // namespace aloft::plot
