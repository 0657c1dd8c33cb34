// The sweep picture (tools/plot/sweep_picture.*): the swept keys come from the labels, a bad sweep
// is refused with why, and a two-key heat map holds its best and worst cells in the colour
// ramp's two ends; a one-key sweep draws as a line, a two-key one as lines over the key asked,
// one colour per value of the other; the SVG has the asked size.
#include "sweep_picture.hpp"
#include "picture_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft::plot {
namespace {

using testing::kWork;
using testing::Png;

bench::ConfigSummary summary(const std::string& label, double mean) {
  bench::ConfigSummary s;
  s.label = label;
  s.mean_value = mean;
  s.ci95 = 2.0;
  s.episodes = 500;
  return s;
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
  bench::ConfigSummary overflowed = summary("a=1", 0.0);
  overflowed.ci95 = HUGE_VAL;  // ±1e308 values: a finite mean, an infinite spread
  EXPECT_THROW(sweep_of({overflowed}), std::invalid_argument);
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
  const Png image(file);
  ASSERT_NO_FATAL_FAILURE(testing::expect_png(image, 800, 600));
  EXPECT_TRUE(image.has({0.98, 0.90, 0.15}));  // the ramp's top: the best cell
  EXPECT_TRUE(image.has({0.18, 0.10, 0.45}));  // its bottom: the worst
}

std::vector<bench::ConfigSummary> depth_by_n_obs() {
  std::vector<bench::ConfigSummary> grid;
  for (const int depth : {1, 2}) {
    for (const int n_obs : {1, 2, 4}) {
      grid.push_back(summary("depth=" + std::to_string(depth) + " n_obs=" + std::to_string(n_obs),
                             50.0 - depth * n_obs));
    }
  }
  return grid;
}

TEST(PlotSweep, OneKeyDrawsLinesWithConfidenceBars) {
  const std::string file = kWork + "/sweep-line.png";
  {
    Canvas canvas(file, 640, 480);
    sweep_picture(
        canvas,
        sweep_of({summary("depth=1", 51.9), summary("depth=2", 51.0), summary("depth=3", 22.3)}),
        "test line");
  }
  const Png image(file);
  ASSERT_NO_FATAL_FAILURE(testing::expect_png(image, 640, 480));
  EXPECT_TRUE(image.has({0.15, 0.40, 0.85}));   // the first series' colour
  EXPECT_FALSE(image.has({0.85, 0.35, 0.10}));  // and no second series
}

TEST(PlotSweep, TwoKeysDrawAsLinesOverTheAskedKeyOnePerValueOfTheOther) {
  const std::string file = kWork + "/sweep-lines.png";
  {
    Canvas canvas(file, 800, 600);
    sweep_picture(canvas, sweep_of(depth_by_n_obs()), "test lines", "n_obs");
  }
  const Png image(file);
  ASSERT_TRUE(image.valid());
  EXPECT_TRUE(image.has({0.15, 0.40, 0.85}));   // depth=1
  EXPECT_TRUE(image.has({0.85, 0.35, 0.10}));   // depth=2
  EXPECT_FALSE(image.has({0.20, 0.60, 0.25}));  // no third depth
  EXPECT_FALSE(image.has({0.98, 0.90, 0.15}));  // and no heat map
}

TEST(PlotSweep, LinesOverAKeyTheSweepLacksAreRefusedNamingItsKeys) {
  Canvas canvas(kWork + "/sweep-bad.png", 800, 600);
  try {
    sweep_picture(canvas, sweep_of(depth_by_n_obs()), "bad", "n_pfs");
    FAIL() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_STREQ(error.what(), "--lines-over n_pfs: the sweep's keys are depth, n_obs");
  }
}

TEST(PlotSweep, TheSvgHasTheAskedSize) {
  {
    Canvas canvas(kWork + "/sweep.svg", 720, 400);
    sweep_picture(canvas, sweep_of(depth_by_n_obs()), "svg");
  }
  testing::expect_svg(kWork + "/sweep.svg", 720, 400);
}

}  // namespace
}  // namespace aloft::plot
