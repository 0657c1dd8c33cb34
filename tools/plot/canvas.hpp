// Canvas: one Cairo drawing surface for aloft-plot, whichever the format (PNG, SVG or PDF by the
// output file's extension), with the world-to-picture transform of a map panel and the shared
// furniture: a legend, a scale bar, a title. The drawing code is the same for every format.
// Owns its Cairo surface and context; one thread.
#pragma once

#include "aloft/geometry/polygon.hpp"
#include "aloft/geometry/vec2.hpp"

#include <cairo.h>

#include <string>
#include <vector>

namespace aloft::plot {

enum class Format { png, svg, pdf };

// The format named by a file's extension (.png, .svg, .pdf); throws std::invalid_argument for
// another.
Format format_of(const std::string& file);

struct Rgb {
  double r = 0.0, g = 0.0, b = 0.0;
};

// What one legend row shows.
// fill: a filled box; outline: a box's edge; dot: a filled circle; line: a stroke; ring: a
// circle's edge; triangle: the start's marker; point: a white circle edged in the colour.
enum class Swatch { fill, outline, dot, line, ring, triangle, point };
struct LegendEntry {
  std::string label;
  Rgb colour;
  Swatch swatch = Swatch::fill;
};

class Canvas {
 public:
  // A width × height picture (pixels for PNG, points for SVG and PDF) written to `file` by
  // finish(). The map panel takes the left part; the right kLegendWidth is for the legend.
  Canvas(const std::string& file, int width, int height);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // Maps `world` (metres, y up) into the map panel, uniformly scaled, y flipped.
  void set_world(const Box& world);
  Vec2 to_picture(const Vec2& p) const;
  double metres_to_picture(double metres) const { return metres * scale_; }

  cairo_t* cr() { return cr_; }
  // The map panel, in picture coordinates (y down): what set_world fills and charts draw in.
  double panel_left() const { return kMargin; }
  double panel_top() const { return kMargin; }
  double panel_right() const { return width_ - kLegendWidth - kMargin; }
  double panel_bottom() const { return height_ - kMargin; }
  double legend_left() const { return width_ - kLegendWidth + 10; }
  void polygon_path(const Polygon& polygon);
  // Strokes the polyline through `points` (world metres) in the current colour and line width.
  void stroke_polyline(const std::vector<Vec2>& points);
  void circle_path(const Vec2& centre, double radius_m);
  void set_colour(const Rgb& c, double alpha = 1.0);
  void text(const Vec2& at_picture, const std::string& text, double size_pt, const Rgb& colour);

  void title(const std::string& text);
  void scale_bar();
  // The legend's rows from the top of its column; returns the picture y below the last row.
  double legend(const std::vector<LegendEntry>& entries);
  // The start's marker (an upward triangle) at a picture position.
  void start_marker(const Vec2& at_picture, const Rgb& colour);

  // Writes the file (PNG: now; SVG and PDF: as the surface closes). Throws std::runtime_error,
  // naming the file, when Cairo cannot write it.
  void finish();

  static constexpr double kLegendWidth = 190.0;
  static constexpr double kMargin = 36.0;

 private:
  std::string file_;
  Format format_;
  int width_, height_;
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  Box world_{{0, 0}, {1, 1}};
  double scale_ = 1.0;  // picture units per metre
  Vec2 origin_{0, 0};   // picture position of the world's min corner's x and max corner's y
  bool finished_ = false;
};

}  // namespace aloft::plot
