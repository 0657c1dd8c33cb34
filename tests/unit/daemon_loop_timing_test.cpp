// aloftd's loop timing (daemon/core/loop_timing.*): the absolute schedule skips missed periods and
// counts them, and a window's figures (rate, jitter percentiles, overruns) are the hand-computed
// ones.
#include "core/loop_timing.hpp"

#include <gtest/gtest.h>

namespace aloft::daemon {
namespace {

TEST(LoopTiming, OnTimeCyclesWakeOnePeriodLater) {
  const NextWake next = next_wake(10.0, 0.1, 10.03);
  EXPECT_DOUBLE_EQ(next.at_s, 10.1);
  EXPECT_EQ(next.skipped, 0);
}

TEST(LoopTiming, AnOverrunSkipsTheMissedPeriodsInsteadOfBursting) {
  // A cycle due at 10.0 ended at 10.25: the wakes at 10.1 and 10.2 are gone, the next is 10.3.
  NextWake next = next_wake(10.0, 0.1, 10.25);
  EXPECT_NEAR(next.at_s, 10.3, 1e-12);
  EXPECT_EQ(next.skipped, 2);
  // Ending exactly on a scheduled time misses that one too (it is due now, not later).
  next = next_wake(10.0, 0.1, 10.1);
  EXPECT_NEAR(next.at_s, 10.2, 1e-12);
  EXPECT_EQ(next.skipped, 1);
}

TEST(LoopTiming, AWindowReportsRateJitterPercentilesAndOverruns) {
  LoopTiming timing(0.0);
  // 20 wakes in one second with jitters 1, 2, ..., 20 ms.
  for (int k = 0; k < 20; ++k) timing.record_wake(0.05 * k, 0.05 * k + 0.001 * (k + 1));
  timing.record_overruns(3);
  LoopHealth health = timing.take_window(1.0);
  EXPECT_EQ(health.cycles, 20);
  EXPECT_DOUBLE_EQ(health.rate_hz, 20.0);
  // Nearest rank of 20: p50 is the 10th (10 ms), p99 the 20th (20 ms).
  EXPECT_NEAR(health.jitter_p50_ms, 10.0, 1e-9);
  EXPECT_NEAR(health.jitter_p99_ms, 20.0, 1e-9);
  EXPECT_NEAR(health.jitter_max_ms, 20.0, 1e-9);
  EXPECT_EQ(health.overruns, 3);
  // The next window counts its own cycles; the jitter looks back over the last kJitterSamples
  // wakes (here all 21), and overruns are counted since start.
  timing.record_wake(1.0, 0.9995);  // early by 0.5 ms counts as 0.5 ms
  timing.record_overruns(0);
  health = timing.take_window(1.5);
  EXPECT_EQ(health.cycles, 1);
  EXPECT_DOUBLE_EQ(health.rate_hz, 2.0);
  EXPECT_NEAR(health.jitter_max_ms, 20.0, 1e-9);
  EXPECT_NEAR(health.jitter_p50_ms, 10.0, 1e-9);  // the 11th of 0.5, 1, ..., 20
  EXPECT_EQ(health.overruns, 3);
  // An empty window of zero length.
  health = timing.take_window(1.5);
  EXPECT_EQ(health.cycles, 0);
  EXPECT_EQ(health.rate_hz, 0.0);
}

TEST(LoopTiming, TheJitterPercentilesAreOverTheLastThousandWakes) {
  LoopTiming timing(0.0);
  // 1000 wakes of 0.1 ms and then one of 50 ms: p99 stays 0.1 ms, the maximum shows the outlier.
  for (int k = 0; k < 1000; ++k) timing.record_wake(0.1 * k, 0.1 * k + 1e-4);
  timing.record_wake(100.0, 100.05);
  LoopHealth health = timing.take_window(101.0);
  EXPECT_NEAR(health.jitter_p99_ms, 0.1, 1e-9);
  EXPECT_NEAR(health.jitter_max_ms, 50.0, 1e-9);
  // 1000 more wakes of 0.2 ms push the old ones, and the outlier, out of the ring.
  for (int k = 0; k < 1000; ++k) timing.record_wake(101.0 + 0.1 * k, 101.0 + 0.1 * k + 2e-4);
  health = timing.take_window(201.0);
  EXPECT_NEAR(health.jitter_max_ms, 0.2, 1e-9);
  EXPECT_EQ(health.cycles, 1000);
}

}  // namespace
}  // namespace aloft::daemon
