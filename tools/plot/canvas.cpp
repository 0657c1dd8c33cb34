#include "canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-svg.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace aloft::plot {
namespace {

bool ends_with(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(),
                    [](char a, char b) { return std::tolower(a) == std::tolower(b); });
}

// The largest of 1, 2, 5 × 10^k metres that fits in `max_m`.
double round_length(double max_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (const double step : {5.0, 2.0, 1.0}) {
    if (step * decade <= max_m) return step * decade;
  }
  return decade;
}

const Rgb kInk{0.1, 0.1, 0.1};

}  // namespace

Format format_of(const std::string& file) {
  if (ends_with(file, ".png")) return Format::png;
  if (ends_with(file, ".svg")) return Format::svg;
  if (ends_with(file, ".pdf")) return Format::pdf;
  throw std::invalid_argument(file +
                              ": the picture's format comes from its extension: .png, "
                              ".svg or .pdf");
}

Canvas::Canvas(const std::string& file, int width, int height)
    : file_(file), format_(format_of(file)), width_(width), height_(height) {
  if (width < 2 * kMargin + kLegendWidth + 10 || height < 2 * kMargin + 10) {
    throw std::invalid_argument("a picture of " + std::to_string(width) + " x " +
                                std::to_string(height) + " is too small for the map and legend");
  }
  switch (format_) {
    case Format::png:
      surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
      break;
    case Format::svg: surface_ = cairo_svg_surface_create(file.c_str(), width, height); break;
    case Format::pdf: surface_ = cairo_pdf_surface_create(file.c_str(), width, height); break;
  }
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS) {
    const std::string why = cairo_status_to_string(cairo_surface_status(surface_));
    cairo_surface_destroy(surface_);
    throw std::runtime_error(file + ": cannot create the picture: " + why);
  }
  cr_ = cairo_create(surface_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
}

Canvas::~Canvas() {
  if (cr_ != nullptr) cairo_destroy(cr_);
  if (surface_ != nullptr) cairo_surface_destroy(surface_);
  // SVG and PDF surfaces write their file as they go: a picture never finished (its drawing
  // threw) leaves no half-written file behind. A PNG is written only by finish().
  if (!finished_ && format_ != Format::png) std::remove(file_.c_str());
}

void Canvas::set_world(const Box& world) {
  world_ = world;
  const double panel_w = width_ - kLegendWidth - 2 * kMargin;
  const double panel_h = height_ - 2 * kMargin;
  const double span_x = std::max(1e-9, world.max.x() - world.min.x());
  const double span_y = std::max(1e-9, world.max.y() - world.min.y());
  scale_ = std::min(panel_w / span_x, panel_h / span_y);
  // Centred in the panel.
  origin_ = Vec2(kMargin + 0.5 * (panel_w - scale_ * span_x),
                 kMargin + 0.5 * (panel_h - scale_ * span_y));
}

Vec2 Canvas::to_picture(const Vec2& p) const {
  return Vec2(origin_.x() + scale_ * (p.x() - world_.min.x()),
              origin_.y() + scale_ * (world_.max.y() - p.y()));
}

void Canvas::polygon_path(const Polygon& polygon) {
  cairo_new_path(cr_);
  for (const Vec2& v : polygon.vertices()) {
    const Vec2 q = to_picture(v);
    cairo_line_to(cr_, q.x(), q.y());
  }
  cairo_close_path(cr_);
}

void Canvas::stroke_polyline(const std::vector<Vec2>& points) {
  cairo_new_path(cr_);
  for (const Vec2& p : points) {
    const Vec2 q = to_picture(p);
    cairo_line_to(cr_, q.x(), q.y());
  }
  cairo_stroke(cr_);
}

void Canvas::circle_path(const Vec2& centre, double radius_m) {
  const Vec2 q = to_picture(centre);
  cairo_new_path(cr_);
  cairo_arc(cr_, q.x(), q.y(), metres_to_picture(radius_m), 0.0, 2.0 * std::numbers::pi);
}

void Canvas::set_colour(const Rgb& c, double alpha) {
  cairo_set_source_rgba(cr_, c.r, c.g, c.b, alpha);
}

void Canvas::text(const Vec2& at, const std::string& text, double size_pt, const Rgb& colour) {
  set_colour(colour);
  cairo_set_font_size(cr_, size_pt);
  cairo_move_to(cr_, at.x(), at.y());
  cairo_show_text(cr_, text.c_str());
}

void Canvas::title(const std::string& text_line) {
  text(Vec2(kMargin, kMargin * 0.65), text_line, 14.0, kInk);
}

void Canvas::scale_bar() {
  const double length_m = round_length(0.25 * (world_.max.x() - world_.min.x()));
  const double length = metres_to_picture(length_m);
  const double x = kMargin, y = height_ - kMargin * 0.45;
  set_colour(kInk);
  cairo_set_line_width(cr_, 2.0);
  cairo_move_to(cr_, x, y);
  cairo_line_to(cr_, x + length, y);
  cairo_move_to(cr_, x, y - 4);
  cairo_line_to(cr_, x, y + 4);
  cairo_move_to(cr_, x + length, y - 4);
  cairo_line_to(cr_, x + length, y + 4);
  cairo_stroke(cr_);
  char label[32];
  std::snprintf(label, sizeof label, "%g m", length_m);
  text(Vec2(x + length + 6, y + 4), label, 10.0, kInk);
}

void Canvas::start_marker(const Vec2& at, const Rgb& colour) {
  cairo_new_path(cr_);
  cairo_move_to(cr_, at.x(), at.y() - 8);
  cairo_line_to(cr_, at.x() - 6, at.y() + 5);
  cairo_line_to(cr_, at.x() + 6, at.y() + 5);
  cairo_close_path(cr_);
  set_colour(colour);
  cairo_fill(cr_);
}

double Canvas::legend(const std::vector<LegendEntry>& entries) {
  const double x = width_ - kLegendWidth + 10, row = 18.0;
  double y = kMargin + 6;
  for (const LegendEntry& entry : entries) {
    set_colour(entry.colour, entry.swatch == Swatch::fill ? 0.85 : 1.0);
    cairo_new_path(cr_);
    switch (entry.swatch) {
      case Swatch::fill:
        cairo_rectangle(cr_, x, y - 9, 16, 11);
        cairo_fill(cr_);
        break;
      case Swatch::outline:
        cairo_set_line_width(cr_, 2.0);
        cairo_rectangle(cr_, x + 1, y - 8, 14, 9);
        cairo_stroke(cr_);
        break;
      case Swatch::dot:
        cairo_arc(cr_, x + 8, y - 3.5, 4, 0, 2 * std::numbers::pi);
        cairo_fill(cr_);
        break;
      case Swatch::line:
        cairo_set_line_width(cr_, 3.0);
        cairo_move_to(cr_, x, y - 3.5);
        cairo_line_to(cr_, x + 16, y - 3.5);
        cairo_stroke(cr_);
        break;
      case Swatch::ring:
        cairo_set_line_width(cr_, 1.5);
        cairo_arc(cr_, x + 8, y - 3.5, 6, 0, 2 * std::numbers::pi);
        cairo_stroke(cr_);
        break;
      case Swatch::triangle: start_marker(Vec2(x + 8, y - 2), entry.colour); break;
      case Swatch::point:
        cairo_arc(cr_, x + 8, y - 3.5, 4.5, 0, 2 * std::numbers::pi);
        set_colour({1, 1, 1});
        cairo_fill_preserve(cr_);
        set_colour(entry.colour);
        cairo_set_line_width(cr_, 1.2);
        cairo_stroke(cr_);
        break;
    }
    text(Vec2(x + 24, y), entry.label, 10.0, kInk);
    y += row;
  }
  return y - row + 8;
}

void Canvas::finish() {
  if (finished_) return;
  finished_ = true;
  cairo_surface_flush(surface_);
  if (format_ == Format::png) {
    const cairo_status_t status = cairo_surface_write_to_png(surface_, file_.c_str());
    if (status != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(file_ + ": cannot write: " + cairo_status_to_string(status));
    return;
  }
  cairo_destroy(cr_);
  cr_ = nullptr;
  cairo_surface_finish(surface_);
  const cairo_status_t status = cairo_surface_status(surface_);
  cairo_surface_destroy(surface_);
  surface_ = nullptr;
  if (status != CAIRO_STATUS_SUCCESS) {
    std::remove(file_.c_str());  // what was written of it is not a picture
    throw std::runtime_error(file_ + ": cannot write: " + cairo_status_to_string(status));
  }
}

}  // namespace aloft::plot
