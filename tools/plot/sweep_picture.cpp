#include "sweep_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aloft::plot {
namespace {

const Rgb kInk{0.1, 0.1, 0.1};

// A colour between dark blue (t = 0) and yellow (t = 1), through teal and green.
Rgb ramp(double t) {
  t = std::clamp(t, 0.0, 1.0);
  const Rgb stops[] = {
      {0.18, 0.10, 0.45}, {0.13, 0.45, 0.55}, {0.30, 0.70, 0.40}, {0.98, 0.90, 0.15}};
  const double x = t * 3.0;
  const int i = std::min(2, static_cast<int>(x));
  const double f = x - i;
  return {stops[i].r + f * (stops[i + 1].r - stops[i].r),
          stops[i].g + f * (stops[i + 1].g - stops[i].g),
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

// The step between an axis's ticks: 1, 2 or 5 × 10^k, for four to ten ticks over `span`.
double tick_step(double span) {
  const double decade = std::pow(10.0, std::floor(std::log10(span / 4.0)));
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    if (span / (step * decade) <= 10.0) return step * decade;
  }
  return 10.0 * decade;
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& word : words) out += (out.empty() ? "" : ", ") + word;
  return out;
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
  canvas.text(Vec2(x, bar_top - 8), "mean episode value (points)", 10.0, kInk);
  canvas.text(Vec2(x, bar_top + bar_h + 24), "cells: mean ± 95 % CI", 9.0, kInk);
}

// The series' colours, in order; the first is a one-key sweep's.
const Rgb kSeries[] = {{0.15, 0.40, 0.85}, {0.85, 0.35, 0.10}, {0.20, 0.60, 0.25},
                       {0.55, 0.25, 0.70}, {0.80, 0.15, 0.45}, {0.10, 0.60, 0.65},
                       {0.55, 0.45, 0.10}, {0.35, 0.35, 0.35}};

// Lines over key `over`: one per value of the other key (or one line for a one-key sweep), each
// point with its 95 % CI as a bar; the series are spread a little sideways so bars don't hide
// each other.
void line_chart(Canvas& canvas, const Sweep& sweep, std::size_t over) {
  cairo_t* cr = canvas.cr();
  const std::vector<std::string> xs = distinct(sweep, over);
  const std::size_t other = 1 - over;  // only read for two keys
  const std::vector<std::string> series =
      sweep.keys.size() == 2 ? distinct(sweep, other) : std::vector<std::string>{""};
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
  const double top = canvas.panel_top() + 24, bottom = canvas.panel_bottom() - 30;
  const auto y_of = [&](double v) { return bottom - (v - lo) / (hi - lo) * (bottom - top); };
  const double step = (right - left) / static_cast<double>(xs.size());
  const double dodge = std::min(8.0, 0.4 * step / static_cast<double>(series.size()));
  const auto x_of = [&](std::size_t i, std::size_t s) {
    return left + step * (static_cast<double>(i) + 0.5) +
           dodge * (static_cast<double>(s) - 0.5 * static_cast<double>(series.size() - 1));
  };
  // Axes; ticks at round values with faint grid lines, the zero line darker.
  canvas.set_colour(kInk);
  cairo_set_line_width(cr, 1.0);
  cairo_move_to(cr, left, top);
  cairo_line_to(cr, left, bottom);
  cairo_line_to(cr, right, bottom);
  cairo_stroke(cr);
  const double tick = tick_step(hi - lo);
  for (double v = std::ceil(lo / tick) * tick; v <= hi; v += tick) {
    const bool zero = std::abs(v) < 1e-9 * tick;
    canvas.set_colour(kInk, zero ? 0.45 : 0.12);
    cairo_set_line_width(cr, zero ? 1.0 : 0.6);
    cairo_move_to(cr, left - 4, y_of(v));
    cairo_line_to(cr, right, y_of(v));
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g", zero ? 0.0 : v);
    canvas.text(Vec2(canvas.panel_left() + 6, y_of(v) + 4), label, 9.0, kInk);
  }
  for (std::size_t i = 0; i < xs.size(); ++i)
    canvas.text(Vec2(left + step * (i + 0.5) - 8, bottom + 16), xs[i], 10.0, kInk);
  std::vector<LegendEntry> legend;
  for (std::size_t s = 0; s < series.size(); ++s) {
    const Rgb colour = kSeries[s % std::size(kSeries)];
    std::vector<std::pair<std::size_t, const SweepPoint*>> line;  // x index, point
    for (const SweepPoint& p : sweep.points) {
      if (sweep.keys.size() == 2 && p.values[other] != series[s]) continue;
      line.emplace_back(std::find(xs.begin(), xs.end(), p.values[over]) - xs.begin(), &p);
    }
    std::sort(line.begin(), line.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    canvas.set_colour(colour);
    cairo_set_line_width(cr, 2.0);
    cairo_new_path(cr);
    for (const auto& [i, p] : line) cairo_line_to(cr, x_of(i, s), y_of(p->mean));
    cairo_stroke(cr);
    for (const auto& [i, p] : line) {
      const double x = x_of(i, s), y_low = y_of(p->mean - p->ci95),
                   y_high = y_of(p->mean + p->ci95);
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, x, y_low);
      cairo_line_to(cr, x, y_high);
      cairo_move_to(cr, x - 4, y_low);
      cairo_line_to(cr, x + 4, y_low);
      cairo_move_to(cr, x - 4, y_high);
      cairo_line_to(cr, x + 4, y_high);
      cairo_stroke(cr);
      cairo_new_path(cr);
      cairo_arc(cr, x, y_of(p->mean), 3.5, 0, 2 * std::numbers::pi);
      cairo_fill(cr);
    }
    legend.push_back(
        {sweep.keys.size() == 2 ? sweep.keys[other] + "=" + series[s] : "mean episode value",
         colour, Swatch::line});
  }
  canvas.text(Vec2(left, canvas.panel_bottom() + 4), sweep.keys[over] + " →", 11.0, kInk);
  canvas.text(Vec2(canvas.panel_left(), canvas.panel_top() + 6), "mean episode value (points)",
              10.0, kInk);
  const double below = canvas.legend(legend);
  canvas.text(Vec2(canvas.legend_left(), below + 16), "bars: 95 % CI of the mean", 9.0, kInk);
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
    if (!std::isfinite(s.mean_value) || !std::isfinite(s.ci95)) {
      throw std::invalid_argument("configuration '" + s.label +
                                  "': its mean or 95 % CI is not finite (values too large?)");
    }
    if (sweep.points.empty())
      sweep.keys = keys;
    else if (keys != sweep.keys)
      throw std::invalid_argument("configuration '" + s.label +
                                  "' sweeps other keys than the first");
    sweep.points.push_back({values, s.mean_value, s.ci95, s.episodes});
  }
  if (sweep.points.empty()) throw std::invalid_argument("the CSV has no episodes");
  if (sweep.keys.empty() || sweep.keys.size() > 2) {
    throw std::invalid_argument("a sweep picture shows one or two swept keys, not " +
                                std::to_string(sweep.keys.size()));
  }
  return sweep;
}

void sweep_picture(Canvas& canvas, const Sweep& sweep, const std::string& title,
                   const std::string& lines_over) {
  if (lines_over.empty() && sweep.keys.size() == 2) {
    heat_map(canvas, sweep);
  } else if (lines_over.empty()) {
    line_chart(canvas, sweep, 0);
  } else {
    const auto key = std::find(sweep.keys.begin(), sweep.keys.end(), lines_over);
    if (key == sweep.keys.end())
      throw std::invalid_argument("--lines-over " + lines_over + ": the sweep's keys are " +
                                  join(sweep.keys));
    line_chart(canvas, sweep, static_cast<std::size_t>(key - sweep.keys.begin()));
  }
  canvas.title(title);
  canvas.finish();
}

}  // namespace aloft::plot
