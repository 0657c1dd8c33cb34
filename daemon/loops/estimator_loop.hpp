// aloftd's estimator loop (daemon/README.md, Threads): one cycle ticks the mission's estimator with
// every sensor frame that came, hands the belief snapshot to the planner and the executor
// (LoopHandoffs::belief), and publishes ALOFT_BELIEF every kBeliefPeriod_s. It holds the estimator
// and its engine; a new mission (generation) begins them afresh. The Runtime calls cycle() from
// the estimator thread at daemon.estimator_rate_hz; a unit test calls it directly.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/core/random.hpp"
#include "loops/loop_wiring.hpp"

#include <cstdint>
#include <optional>

namespace aloft::daemon {

inline constexpr double kBeliefPeriod_s = 0.5;

class EstimatorLoop {
 public:
  explicit EstimatorLoop(LoopWiring wiring);

  // One cycle at daemon time now_s; throws what the estimator throws (the caller logs it).
  void cycle(double now_s);

 private:
  LoopWiring wiring_;
  Rng rng_;
  std::optional<Estimator> estimator_;
  std::uint64_t generation_ = 0;
  double last_frame_s_ = 0.0;   // the vehicle time of the last frame ticked
  double next_belief_s_ = 0.0;  // when ALOFT_BELIEF is next due
};

}  // namespace aloft::daemon
