// The calling thread's CPU time as an aloft::Clock, for the programs in tools/ (libaloft itself
// reads no clock): what aloft-bench's `measured` mode charges, and the clock on which
// aloft-microbench measures a deadline's overshoot without the time the thread was not running.
// Each thread reads its own; an instance holds no state.
#pragma once

#include "aloft/planning/deadline.hpp"

#include <ctime>

namespace aloft::tools {

class ThreadCpuClock final : public Clock {
 public:
  double now_s() const override {
    timespec now{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
  }
};

}  // namespace aloft::tools
