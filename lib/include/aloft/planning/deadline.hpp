// Deadline: when an anytime computation must stop. libaloft has no clock of its own (it stays
// deterministic and testable), so the caller passes one in: the daemon a steady clock, the bench
// none (run to the fixed depth) or a counting one, tests a fake. Checked from inside the search.
// A Clock is read by the one thread that runs the computation.
#pragma once

#include <limits>

namespace aloft {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;  // monotonic seconds from any origin
};

struct Deadline {
  const Clock* clock = nullptr;  // nullptr: never expires
  double at_s = std::numeric_limits<double>::infinity();

  static Deadline never() { return {}; }
  static Deadline after(const Clock& clock, double budget_s) {
    return {&clock, clock.now_s() + budget_s};
  }
  bool expired() const { return clock != nullptr && clock->now_s() >= at_s; }
  double now_s() const { return clock != nullptr ? clock->now_s() : 0.0; }
};

}  // namespace aloft
