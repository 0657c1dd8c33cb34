// The sweep picture (tools/plot/sweep_picture.*): the swept keys come from the labels, a bad sweep
// is refused with why, and a two-key heat map holds its best and worst cells in the colour
// ramp's two ends; a one-key sweep draws as lines.
#include "sweep_picture.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft::plot {
namespace {

const std::string kWork = PLOT_WORK_DIR;

bench::ConfigSummary summary(const std::string& label, double mean) {
  bench::ConfigSummary s;
  s.label = label;
  s.mean_value = mean;
  s.ci95 = 2.0;
  s.episodes = 500;
  return s;
}

// Whether some pixel of the image has this colour, within one 8-bit step per channel.
bool has_colour(cairo_surface_t* image, double r, double g, double b) {
  const int w = cairo_image_surface_get_width(image), h = cairo_image_surface_get_height(image);
  const int stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + y * stride);
    for (int x = 0; x < w; ++x) {
      const double pr = ((row[x] >> 16) & 0xFF) / 255.0, pg = ((row[x] >> 8) & 0xFF) / 255.0,
                   pb = (row[x] & 0xFF) / 255.0;
      if (std::abs(pr - r) <= 1.0 / 255 && std::abs(pg - g) <= 1.0 / 255 &&
          std::abs(pb - b) <= 1.0 / 255)
        return true;
    }
  }
  return false;
}

TEST(PlotSweep, TheKeysComeFromTheLabels) {
  const Sweep sweep = sweep_of({summary("n_pfs=1 n_pps=1", 50), summary("n_pfs=1 n_pps=2", 49)});
  EXPECT_EQ(sweep.keys, (std::vector<std::string>{"n_pfs", "n_pps"}));
  ASSERT_EQ(sweep.points.size(), 2u);
  EXPECT_EQ(sweep.points[1].values, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(sweep.points[1].mean, 49);
}

TEST(PlotSweep, RefusesWhatIsNoSweepOfOneOrTwoKeys) {
  EXPECT_THROW(sweep_of({summary("base", 1)}), std::invalid_argument);
  EXPECT_THROW(sweep_of({summary("a=1", 1), summary("b=2", 1)}), std::invalid_argument);
  EXPECT_THROW(sweep_of({summary("a=1 b=1 c=1", 1)}), std::invalid_argument);
  EXPECT_THROW(sweep_of({}), std::invalid_argument);
}

TEST(PlotSweep, AHeatMapHoldsItsBestAndWorstCellsInTheRampsEnds) {
  std::vector<bench::ConfigSummary> grid;
  for (const int a : {1, 2, 4}) {
    for (const int b : {1, 2, 4}) {
      grid.push_back(summary("n_pfs=" + std::to_string(a) + " n_pps=" + std::to_string(b),
                             50.0 - a - 0.5 * b));
    }
  }
  const std::string file = kWork + "/sweep-heat.png";
  {
    Canvas canvas(file, 800, 600);
    sweep_picture(canvas, sweep_of(grid), "test grid");
  }
  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 800);
  EXPECT_EQ(cairo_image_surface_get_height(image), 600);
  EXPECT_TRUE(has_colour(image, 0.98, 0.90, 0.15));  // the ramp's top: the best cell
  EXPECT_TRUE(has_colour(image, 0.18, 0.10, 0.45));  // its bottom: the worst
  cairo_surface_destroy(image);
}

TEST(PlotSweep, OneKeyDrawsLinesWithConfidenceBars) {
  const std::string file = kWork + "/sweep-line.png";
  {
    Canvas canvas(file, 640, 480);
    sweep_picture(canvas, sweep_of({summary("depth=1", 51.9), summary("depth=2", 51.0),
                                    summary("depth=3", 22.3)}),
                  "test line");
  }
  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 640);
  EXPECT_TRUE(has_colour(image, 0.15, 0.40, 0.85));  // the line's colour
  cairo_surface_destroy(image);
}

}  // namespace
}  // namespace aloft::plot
