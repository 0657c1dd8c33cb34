#include "core/loop_timing.hpp"

#include <algorithm>
#include <cmath>

namespace aloft::daemon {
namespace {

// Nearest rank: the smallest sample with at least p of them at or below it.
double percentile(std::vector<double>& sorted_samples, double p) {
  const auto n = static_cast<double>(sorted_samples.size());
  const auto rank = static_cast<std::size_t>(std::max(1.0, std::ceil(p * n)));
  return sorted_samples[std::min(rank, sorted_samples.size()) - 1];
}

}  // namespace

NextWake next_wake(double previous_s, double period_s, double now_s) {
  NextWake next;
  next.at_s = previous_s + period_s;
  if (now_s < next.at_s) return next;
  // k: the scheduled wakes at or before now_s (k ≥ 1 here); the division's rounding is corrected
  // against the times themselves.
  double k = std::max(1.0, std::floor((now_s - previous_s) / period_s));
  while (previous_s + (k + 1.0) * period_s <= now_s) k += 1.0;
  while (k > 1.0 && previous_s + k * period_s > now_s) k -= 1.0;
  next.skipped = static_cast<std::int64_t>(k);
  next.at_s = previous_s + (k + 1.0) * period_s;
  return next;
}

LoopTiming::LoopTiming(double window_start_s) : window_start_s_(window_start_s) {}

void LoopTiming::record_wake(double scheduled_s, double woke_s) {
  const double jitter = std::abs(woke_s - scheduled_s);
  if (jitter_s_.size() < kJitterSamples) {
    jitter_s_.push_back(jitter);
  } else {
    jitter_s_[next_] = jitter;
    next_ = (next_ + 1) % kJitterSamples;
  }
  ++window_cycles_;
}

void LoopTiming::record_overruns(std::int64_t skipped_periods) {
  if (skipped_periods > 0) overruns_ += skipped_periods;
}

LoopHealth LoopTiming::take_window(double now_s) {
  LoopHealth health;
  health.cycles = window_cycles_;
  health.overruns = overruns_;
  const double length_s = now_s - window_start_s_;
  if (length_s > 0.0) health.rate_hz = static_cast<double>(health.cycles) / length_s;
  if (!jitter_s_.empty()) {
    std::vector<double> sorted = jitter_s_;
    std::sort(sorted.begin(), sorted.end());
    health.jitter_p50_ms = 1e3 * percentile(sorted, 0.50);
    health.jitter_p99_ms = 1e3 * percentile(sorted, 0.99);
    health.jitter_max_ms = 1e3 * sorted.back();
  }
  window_cycles_ = 0;
  window_start_s_ = now_s;
  return health;
}

}  // namespace aloft::daemon
