// What aloft-plot's tests read back from a written picture (a PNG's size and pixels, an SVG's
// declared size, whether an area of the picture holds a colour), and how they write an LCM log.
// Test-only; one thread.
#pragma once

#include "canvas.hpp"
#include "lcm_codec.hpp"
#include "world_picture.hpp"

#include "aloft/geometry/polygon.hpp"
#include "aloft/world/scenario.hpp"

#include <cairo.h>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace aloft::plot::testing {

inline const std::string kWork = PLOT_WORK_DIR;
inline const std::string kScenarios = std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/";

inline std::string read_all(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A PNG read back with Cairo; invalid() when the file is no PNG Cairo can read.
class Png {
 public:
  explicit Png(const std::string& file)
      : image_(cairo_image_surface_create_from_png(file.c_str())) {}
  ~Png() { cairo_surface_destroy(image_); }
  Png(const Png&) = delete;
  Png& operator=(const Png&) = delete;

  bool valid() const { return cairo_surface_status(image_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(image_); }
  int height() const { return cairo_image_surface_get_height(image_); }

  // The pixel's colour, 0..1 per channel (the pictures are opaque: no premultiplying to undo).
  Rgb at(int x, int y) const {
    const unsigned char* row =
        cairo_image_surface_get_data(image_) +
        static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(image_);
    const std::uint32_t p = reinterpret_cast<const std::uint32_t*>(row)[x];
    return {((p >> 16) & 0xFF) / 255.0, ((p >> 8) & 0xFF) / 255.0, (p & 0xFF) / 255.0};
  }
  Rgb at(const Vec2& picture) const {
    return at(static_cast<int>(std::lround(picture.x())),
              static_cast<int>(std::lround(picture.y())));
  }

  // Whether some pixel is `colour`, within one 8-bit step per channel (a flat fill's rounding).
  bool has(const Rgb& colour) const {
    for (int y = 0; y < height(); ++y) {
      for (int x = 0; x < width(); ++x) {
        if (same(at(x, y), colour)) return true;
      }
    }
    return false;
  }

  // Of a 9 × 9 grid over the polygon's bounds, the share of the points inside it (more than 1.5
  // pixels from its edge, so no anti-aliased rim counts) whose pixel is `colour`. A line or a few
  // dots drawn over the polygon lower it a little; a picture without the polygon makes it 0.
  // `tolerance` per channel, 0..1.
  double share_of(const Canvas& canvas, const Polygon& polygon, const Rgb& colour,
                  double tolerance = 1.0 / 255) const {
    const Box box = polygon.bounds();
    const double rim_m = 1.5 / canvas.metres_to_picture(1.0);
    int inside = 0, matching = 0;
    for (int i = 1; i <= 9; ++i) {
      for (int j = 1; j <= 9; ++j) {
        const Vec2 p(box.min.x() + (box.max.x() - box.min.x()) * i / 10.0,
                     box.min.y() + (box.max.y() - box.min.y()) * j / 10.0);
        if (!polygon.contains(p) || polygon.distance_to_boundary(p) < rim_m) continue;
        ++inside;
        if (same(at(canvas.to_picture(p)), colour, tolerance)) ++matching;
      }
    }
    return inside == 0 ? 0.0 : static_cast<double>(matching) / inside;
  }

  static bool same(const Rgb& a, const Rgb& b, double tolerance = 1.0 / 255) {
    return std::abs(a.r - b.r) <= tolerance && std::abs(a.g - b.g) <= tolerance &&
           std::abs(a.b - b.b) <= tolerance;
  }

 private:
  cairo_surface_t* image_;
};

// The index of the mission's first target agent; -1 when it has none.
inline int first_target(const Mission& mission) {
  for (std::size_t i = 0; i < mission.agents.size(); ++i)
    if (mission.agents[i].kind == AgentKind::target) return static_cast<int>(i);
  return -1;
}

// Appends `message` to an lcm-logger file as an event on `channel`.
template <typename Message>
void write_event(lcm::LogFile& log, const std::string& channel, const Message& message) {
  std::vector<std::uint8_t> bytes = bus::encode(message);
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = 0;
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(bytes.size());
  event.data = bytes.data();
  ASSERT_EQ(log.writeEvent(&event), 0);
}

// A PNG Cairo reads, of the asked size (wrap in ASSERT_NO_FATAL_FAILURE: a picture that is not
// one has no pixels to look at).
inline void expect_png(const Png& image, int width, int height) {
  ASSERT_TRUE(image.valid());
  EXPECT_EQ(image.width(), width);
  EXPECT_EQ(image.height(), height);
}

// Each building of `mission` (no fly, no sight) in the building colour where it is: more than 3/4
// of its samples (Png::share_of). A path, track or ring drawn over one crosses at most one row or
// column of the 9 × 9 samples, so a building crossed twice still passes. Returns how many it
// checked.
inline int expect_buildings_drawn(const Png& image, const Canvas& canvas, const Mission& mission) {
  int buildings = 0;
  for (const Obstacle& obstacle : mission.obstacles) {
    if (!(obstacle.no_fly && obstacle.blocks_sight)) continue;
    EXPECT_GT(image.share_of(canvas, obstacle.polygon, kBuilding), 0.75)
        << "building " << buildings;
    ++buildings;
  }
  return buildings;
}

// An SVG file of the asked size in points, with something drawn in it.
inline void expect_svg(const std::string& file, int width, int height) {
  const std::string svg = read_all(file);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << file;
  const std::string size =
      "width=\"" + std::to_string(width) + "pt\" height=\"" + std::to_string(height) + "pt\"";
  EXPECT_NE(svg.find(size), std::string::npos) << file << " lacks " << size;
  EXPECT_NE(svg.find("<path"), std::string::npos) << file << " draws nothing";
}

}  // namespace aloft::plot::testing
