// aloft-plot's world picture and canvas (tools/plot/world_picture.*, canvas.*): each format is
// written at the size asked, the picture has pixels of each obstacle kind's colour where that
// obstacle is, and a format or size it cannot draw is refused.
#include "world_picture.hpp"
#include "canvas.hpp"
#include "picture_test_support.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace aloft::plot {
namespace {

using testing::kScenarios;
using testing::kWork;
using testing::Png;

Mission harbour() {
  const ScenarioLoadResult loaded = load_scenario_file(kScenarios + "harbour.yaml");
  EXPECT_TRUE(loaded.scenario);
  return loaded.scenario->mission;
}

TEST(PlotWorld, ThePngHasTheAskedSizeAndEachObstacleInItsColour) {
  const Mission mission = harbour();
  const std::string file = kWork + "/harbour.png";
  Canvas canvas(file, 800, 600);
  world_picture(canvas, mission);

  const Png image(file);
  ASSERT_NO_FATAL_FAILURE(testing::expect_png(image, 800, 600));
  // Buildings and sight blockers are filled flat; nothing else is drawn over them in this picture
  // but an agent's ring or label.
  EXPECT_GT(testing::expect_buildings_drawn(image, canvas, mission), 0);
  // A sight blocker is 0.9 opaque over the world's background: the colour blended, not
  // kSightBlocker itself; Cairo's 8-bit premultiplied blending rounds up to two steps more than a
  // flat fill.
  const Rgb blended{0.9 * kSightBlocker.r + 0.1 * 0.97, 0.9 * kSightBlocker.g + 0.1 * 0.97,
                    0.9 * kSightBlocker.b + 0.1 * 0.95};
  int blockers = 0;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (obstacle.no_fly || !obstacle.blocks_sight) continue;
    EXPECT_GT(image.share_of(canvas, obstacle.polygon, blended, 3.0 / 255), 0.75);
    ++blockers;
  }
  EXPECT_GT(blockers, 0);
  // Not blank: open ground is the world's background, not the page's white.
  const Rgb ground = image.at(canvas.to_picture(Vec2(100.0, 5.0)));
  EXPECT_LT(ground.b, 0.99);
}

TEST(PlotWorld, SvgAndPdfAreWrittenAtTheAskedSize) {
  const Mission mission = harbour();
  {
    Canvas canvas(kWork + "/harbour.svg", 640, 480);
    world_picture(canvas, mission);
  }
  testing::expect_svg(kWork + "/harbour.svg", 640, 480);
  {
    Canvas canvas(kWork + "/harbour.pdf", 640, 480);
    world_picture(canvas, mission);
  }
  const std::string pdf = testing::read_all(kWork + "/harbour.pdf");
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  // The page's box, in points.
  EXPECT_NE(pdf.find("/MediaBox [ 0 0 640 480 ]"), std::string::npos);
}

TEST(PlotWorld, RefusesAnUnknownFormatAndATinyPicture) {
  EXPECT_THROW(Canvas(kWork + "/x.gif", 800, 600), std::invalid_argument);
  EXPECT_THROW(Canvas(kWork + "/x.png", 100, 100), std::invalid_argument);
  EXPECT_EQ(format_of("A.PNG"), Format::png);
}

TEST(PlotWorld, AnUnwritableFileIsAnErrorNamingIt) {
  Canvas canvas("/nonexistent-dir/w.png", 640, 480);
  try {
    world_picture(canvas, harbour());
    FAIL() << "no error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent-dir/w.png"), std::string::npos);
  }
}

}  // namespace
}  // namespace aloft::plot
