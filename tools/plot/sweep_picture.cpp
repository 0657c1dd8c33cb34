#include "sweep_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace aloft::plot {
namespace {

const Rgb kInk{0.1, 0.1, 0.1};
const Rgb kLine{0.15, 0.40, 0.85};

// A colour between dark blue (t = 0) and yellow (t = 1), through teal and green.
Rgb ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const Rgb stops[] = {{0.18, 0.10, 0.45}, {0.13, 0.45, 0.55}, {0.30, 0.70, 0.40}, {0.98, 0.90, 0.15}};
  const double x = t * 3.0;
  const int i = std::min(2, static_cast<int>(x));
  const double f = x - i;
  return {stops[i].r + f * (stops[i + 1].r - stops[i].r), stops[i].g + f * (stops[i + 1].g - stops[i].g),
          stops[i].b + f * (stops[i + 1].b - stops[i].b)};
}

std::vector<std::string> distinct(const Sweep& sweep, std::size_t key) {
  std::vector<std::string> seen;
  for (const SweepPoint& p : sweep.points) {
    if (std::find(seen.begin(), seen.end(), p.values[key]) == seen.end())
      seen.push_back(p.values[key]);
  }
  return seen;
}

std::string figure(double mean, double ci) {
  char text[48];
  std::snprintf(text, sizeof text, "%.1f ± %.1f", mean, ci);
  return text;
}

void heat_map(Canvas& canvas, const Sweep& sweep) {
  cairo_t* cr = canvas.cr();
  const std::vector<std::string> xs = distinct(sweep, 0), ys = distinct(sweep, 1);
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const SweepPoint& p : sweep.points) {
    lo = std::min(lo, p.mean);
    hi = std::max(hi, p.mean);
  }
  const double left = canvas.panel_left() + 50, top = canvas.panel_top() + 10;
  const double w = (canvas.panel_right() - left) / xs.size();
  const double h = (canvas.panel_bottom() - 30 - top) / ys.size();
  for (const SweepPoint& p : sweep.points) {
    const auto i = std::find(xs.begin(), xs.end(), p.values[0]) - xs.begin();
    const auto j = std::find(ys.begin(), ys.end(), p.values[1]) - ys.begin();
    const double t = hi > lo ? (p.mean - lo) / (hi - lo) : 0.5;
    cairo_rectangle(cr, left + i * w, top + j * h, w - 2, h - 2);
    canvas.set_colour(ramp(t));
    cairo_fill(cr);
    const Rgb ink = t > 0.55 ? kInk : Rgb{1, 1, 1};
    canvas.text(Vec2(left + i * w + 6, top + j * h + h / 2 + 4), figure(p.mean, p.ci95), 10.0, ink);
  }
  for (std::size_t i = 0; i < xs.size(); ++i)
    canvas.text(Vec2(left + i * w + w / 2 - 6, canvas.panel_bottom() - 14), xs[i], 10.0, kInk);
  for (std::size_t j = 0; j < ys.size(); ++j)
    canvas.text(Vec2(canvas.panel_left() + 10, top + j * h + h / 2 + 4), ys[j], 10.0, kInk);
  canvas.text(Vec2(left, canvas.panel_bottom() + 4), sweep.keys[0] + " →", 11.0, kInk);
  canvas.text(Vec2(canvas.panel_left() - 20, top - 2), sweep.keys[1] + " ↓", 11.0, kInk);
  // The colour bar, in the legend's column.
  const double x = canvas.legend_left(), bar_top = top + 20, bar_h = 160;
  for (int k = 0; k < 64; ++k) {
    cairo_rectangle(cr, x, bar_top + bar_h * (63 - k) / 64.0, 18, bar_h / 64.0 + 0.5);
    canvas.set_colour(ramp(k / 63.0));
    cairo_fill(cr);
  }
  char label[32];
  std::snprintf(label, sizeof label, "%.1f", hi);
  canvas.text(Vec2(x + 24, bar_top + 8), label, 10.0, kInk);
  std::snprintf(label, sizeof label, "%.1f", lo);
  canvas.text(Vec2(x + 24, bar_top + bar_h), label, 10.0, kInk);
  canvas.text(Vec2(x, bar_top - 8), "mean episode value", 10.0, kInk);
  canvas.text(Vec2(x, bar_top + bar_h + 24), "cells: mean ± 95 % CI", 9.0, kInk);
}

void line_chart(Canvas& canvas, const Sweep& sweep) {
  cairo_t* cr = canvas.cr();
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (const SweepPoint& p : sweep.points) {
    lo = std::min(lo, p.mean - p.ci95);
    hi = std::max(hi, p.mean + p.ci95);
  }
  if (!(hi > lo)) hi = lo + 1.0;
  const double pad = 0.08 * (hi - lo);
  lo -= pad;
  hi += pad;
  const double left = canvas.panel_left() + 50, right = canvas.panel_right();
  const double top = canvas.panel_top() + 10, bottom = canvas.panel_bottom() - 30;
  const auto y_of = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
  const double step = (right - left) / std::max<std::size_t>(1, sweep.points.size());
  const auto x_of = [&](std::size_t i) { return left + step * (i + 0.5); };
  // Axes, five value ticks.
  canvas.set_colour(kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, left, top);
  cairo_line_to(cr, left, bottom);
  cairo_line_to(cr, right, bottom);
  cairo_stroke(cr);
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4.0;
    char label[32];
    std::snprintf(label, sizeof label, "%.1f", v);
    canvas.text(Vec2(canvas.panel_left(), y_of(v) + 4), label, 9.0, kInk);
  }
  canvas.set_colour(kLine);
  cairo_set_line_width(cr, 2.0);
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const double y = y_of(sweep.points[i].mean);
    if (i == 0) cairo_move_to(cr, x_of(i), y);
    else cairo_line_to(cr, x_of(i), y);
  }
  cairo_stroke(cr);
  for (std::size_t i = 0; i < sweep.points.size(); ++i) {
    const SweepPoint& p = sweep.points[i];
    const double x = x_of(i);
    canvas.set_colour(kLine);
    cairo_set_line_width(cr, 1.5);
    cairo_move_to(cr, x, y_of(p.mean - p.ci95));
    cairo_line_to(cr, x, y_of(p.mean + p.ci95));
    cairo_move_to(cr, x - 5, y_of(p.mean - p.ci95));
    cairo_line_to(cr, x + 5, y_of(p.mean - p.ci95));
    cairo_move_to(cr, x - 5, y_of(p.mean + p.ci95));
    cairo_line_to(cr, x + 5, y_of(p.mean + p.ci95));
    cairo_stroke(cr);
    cairo_new_path(cr);
    cairo_arc(cr, x, y_of(p.mean), 3.5, 0, 2 * 3.14159265358979);
    cairo_fill(cr);
    canvas.text(Vec2(x - 8, bottom + 16), p.values[0], 10.0, kInk);
  }
  canvas.text(Vec2(left, canvas.panel_bottom() + 4), sweep.keys[0] + " →", 11.0, kInk);
  canvas.legend({{"mean episode value", kLine, Swatch::line}, {"95 % CI", kLine, Swatch::outline}});
}

}  // namespace

Sweep sweep_of(const std::vector<bench::ConfigSummary>& summaries) {
  Sweep sweep;
  for (const bench::ConfigSummary& s : summaries) {
    std::istringstream words(s.label);
    std::vector<std::string> keys, values;
    for (std::string word; words >> word;) {
      const auto eq = word.find('=');
      if (eq == std::string::npos) {
        throw std::invalid_argument("configuration '" + s.label +
                                    "' has no swept key (run aloft-bench with --sweep)");
      }
      keys.push_back(word.substr(0, eq));
      values.push_back(word.substr(eq + 1));
    }
    if (sweep.points.empty()) sweep.keys = keys;
    else if (keys != sweep.keys)
      throw std::invalid_argument("configuration '" + s.label + "' sweeps other keys than the first");
    sweep.points.push_back({values, s.mean_value, s.ci95, s.episodes});
  }
  if (sweep.points.empty()) throw std::invalid_argument("the CSV has no episodes");
  if (sweep.keys.empty() || sweep.keys.size() > 2) {
    throw std::invalid_argument("a sweep picture shows one or two swept keys, not " +
                                std::to_string(sweep.keys.size()));
  }
  return sweep;
}

void sweep_picture(Canvas& canvas, const Sweep& sweep, const std::string& title) {
  if (sweep.keys.size() == 2) heat_map(canvas, sweep);
  else line_chart(canvas, sweep);
  canvas.title(title);
  canvas.finish();
}

}  // namespace aloft::plot
