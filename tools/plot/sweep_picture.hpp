// The sweep picture (the paper's Fig. 3 and Table 2): aloft-bench results over one swept
// parameter as a line with 95 % confidence bars, or over two as a heat map with each cell's mean
// and CI written in it, or as lines over one of the two. The swept keys and their values come from
// the configurations' labels ("n_pfs=1 n_pps=2"); the figures from the bench's own summaries of
// the CSV. Any thread, one canvas each.
#pragma once

#include "canvas.hpp"
#include "summary.hpp"

#include <string>
#include <vector>

namespace aloft::plot {

struct SweepPoint {
  std::vector<std::string> values;  // parallel to Sweep::keys
  double mean = 0.0;
  double ci95 = 0.0;
  int episodes = 0;
};

struct Sweep {
  std::vector<std::string> keys;   // one or two
  std::vector<SweepPoint> points;  // in the bench's configuration order
};

// Throws std::invalid_argument, saying why, for summaries with no swept key ("base"), labels that
// disagree in their keys, or more than two keys.
Sweep sweep_of(const std::vector<bench::ConfigSummary>& summaries);

// A two-key sweep is a heat map unless `lines_over` names one of its keys: then lines over that
// key, one per value of the other (Table 2 as lines over n_obs, one per depth). Throws
// std::invalid_argument when `lines_over` is not one of the sweep's keys.
void sweep_picture(Canvas& canvas, const Sweep& sweep, const std::string& title,
                   const std::string& lines_over = "");

}  // namespace aloft::plot
