// aloft-plot's pictures (tools/plot): each format is written at the size asked, and the world
// picture has pixels of the building colour where a building is.
#include "canvas.hpp"
#include "world_picture.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aloft::plot {
namespace {

const std::string kWork = PLOT_WORK_DIR;

Mission harbour() {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/harbour.yaml");
  EXPECT_TRUE(loaded.scenario);
  return loaded.scenario->mission;
}

std::string read_all(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The pixel's colour, 0..1 per channel.
Rgb pixel(cairo_surface_t* image, const Vec2& at) {
  const int stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  const auto x = static_cast<int>(std::lround(at.x())), y = static_cast<int>(std::lround(at.y()));
  const auto* p = reinterpret_cast<const std::uint32_t*>(data + y * stride) + x;
  return {((*p >> 16) & 0xFF) / 255.0, ((*p >> 8) & 0xFF) / 255.0, (*p & 0xFF) / 255.0};
}

TEST(Plot, TheWorldPngHasTheAskedSizeAndABuildingWhereTheWarehouseIs) {
  const Mission mission = harbour();
  const std::string file = kWork + "/harbour.png";
  Canvas canvas(file, 800, 600);
  world_picture(canvas, mission);
  // The first warehouse, [20, 60] × [120, 150]: its middle, in the picture.
  const Vec2 inside = canvas.to_picture(Vec2(40.0, 135.0));

  cairo_surface_t* image = cairo_image_surface_create_from_png(file.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(image), 800);
  EXPECT_EQ(cairo_image_surface_get_height(image), 600);
  const Rgb there = pixel(image, inside);
  // One 8-bit step of rounding per channel.
  EXPECT_NEAR(there.r, kBuilding.r, 1.0 / 255);
  EXPECT_NEAR(there.g, kBuilding.g, 1.0 / 255);
  EXPECT_NEAR(there.b, kBuilding.b, 1.0 / 255);
  // Not blank: most of the map is the world's background, not the page's white.
  const Rgb middle = pixel(image, canvas.to_picture(Vec2(100.0, 5.0)));
  EXPECT_LT(middle.b, 0.99);
  cairo_surface_destroy(image);
}

TEST(Plot, SvgAndPdfAreWrittenAtTheAskedSize) {
  const Mission mission = harbour();
  {
    Canvas canvas(kWork + "/harbour.svg", 640, 480);
    world_picture(canvas, mission);
  }
  const std::string svg = read_all(kWork + "/harbour.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("width=\"640pt\" height=\"480pt\""), std::string::npos);
  EXPECT_GT(svg.find("<path"), 0u);
  {
    Canvas canvas(kWork + "/harbour.pdf", 640, 480);
    world_picture(canvas, mission);
  }
  EXPECT_EQ(read_all(kWork + "/harbour.pdf").rfind("%PDF-", 0), 0u);
}

TEST(Plot, RefusesAnUnknownFormatAndATinyPicture) {
  EXPECT_THROW(Canvas(kWork + "/x.gif", 800, 600), std::invalid_argument);
  EXPECT_THROW(Canvas(kWork + "/x.png", 100, 100), std::invalid_argument);
  EXPECT_EQ(format_of("A.PNG"), Format::png);
}

}  // namespace
}  // namespace aloft::plot
