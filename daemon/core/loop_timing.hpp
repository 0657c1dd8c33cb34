// Timing of aloftd's fixed-rate loops (daemon/README.md, "Threads": an absolute steady_clock
// schedule; an overrun skips the missed periods, never bursts, and is counted) and their health
// figures for ALOFT_STATUS. Pure: times are seconds on the caller's steady clock, passed in. A
// LoopTiming is owned and fed by its loop's thread; `take_window` returns a plain value the loop
// hands to the status publisher.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace aloft::daemon {

// The next wake-up on the schedule previous_s + k · period_s: the first one after now_s when the
// cycle that just ran ended past its successor's time (skipped = the periods passed over, each an
// overrun), else previous_s + period_s (skipped = 0).
struct NextWake {
  double at_s = 0.0;
  std::int64_t skipped = 0;
};
NextWake next_wake(double previous_s, double period_s, double now_s);

struct LoopHealth {
  double rate_hz = 0.0;  // cycles in the window / its length
  // |woke − scheduled|, nearest-rank percentiles over the last kJitterSamples wakes (a 1 s window
  // of a 10 Hz loop holds 10: its "p99" would only be its maximum).
  double jitter_p50_ms = 0.0;
  double jitter_p99_ms = 0.0;
  double jitter_max_ms = 0.0;
  std::int64_t cycles = 0;    // in the window
  std::int64_t overruns = 0;  // since start
};

// Wakes the jitter percentiles look back over: 100 s of a 10 Hz loop, 50 s of a 20 Hz one.
inline constexpr std::size_t kJitterSamples = 1000;

class LoopTiming {
 public:
  // window_start_s: when the first window begins (the loop's start).
  explicit LoopTiming(double window_start_s);

  void record_wake(double scheduled_s, double woke_s);
  void record_overruns(std::int64_t skipped_periods);

  // The figures of the window since the last call (or the start) — rate and cycles; the jitter
  // over the last kJitterSamples wakes — then a new window from now_s. A window of zero length
  // reports rate 0.
  LoopHealth take_window(double now_s);

 private:
  double window_start_s_;
  std::int64_t window_cycles_ = 0;
  std::vector<double> jitter_s_;  // a ring of the last kJitterSamples
  std::size_t next_ = 0;          // where the next sample goes once the ring is full
  std::int64_t overruns_ = 0;
};

}  // namespace aloft::daemon
