// aloftd's ALOFT_STATUS (daemon/README.md, Threads and Monitoring): every kStatusPeriod_s, and at
// once when the failsafe changes, one status_t of the loops' health, the last plan's figures, the
// input and bus counters and the failsafe; and, at most once a status period, the log lines for
// what was refused or dropped since the last. It holds what it last reported. Owned and called by
// the executor loop (its thread).
#pragma once

#include "aloft/execution/failsafe.hpp"
#include "loops/loop_wiring.hpp"

#include <cstdint>

namespace aloft::daemon {

inline constexpr double kStatusPeriod_s = 1.0;

class StatusPublisher {
 public:
  explicit StatusPublisher(LoopWiring wiring);

  // Publishes when due at now_s or when the failsafe changed.
  void cycle(double now_s, const FailsafeReport& failsafe);

 private:
  void publish(const FailsafeReport& failsafe, double now_s);
  // Refusals on top of decoding (core/inputs.hpp), once a status period at most.
  void log_input_refusals(const InputCounters& counters, double elapsed_s);

  LoopWiring wiring_;
  double next_status_s_ = 0.0;
  double last_status_s_ = 0.0;
  std::int64_t invalid_reported_ = 0;
  std::int64_t restarts_reported_ = 0;
  bus::BusCounts bus_reported_;    // the counts last logged
  InputCounters inputs_reported_;  // the input counters last logged
};

}  // namespace aloft::daemon
