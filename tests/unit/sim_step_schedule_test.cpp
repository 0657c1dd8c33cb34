// aloft-sim's step schedule (tools/sim/step_schedule.hpp) on made-up times: on time, a little late
// (caught up, back to back), and after a stall (started again, nothing flown in a burst).
#include "step_schedule.hpp"

#include <gtest/gtest.h>

#include <chrono>

namespace aloft::sim_tool {
namespace {

using Clock = StepSchedule::Clock;
using std::chrono::milliseconds;

const Clock::time_point kStart{std::chrono::seconds(1000)};
constexpr double kPeriod_s = 0.01;  // a 0.05 s step at --rate 5
constexpr milliseconds kPeriod{10};

// Steps flown as a live loop flies them: whenever one is due at `now`.
int steps_flown_at(StepSchedule& schedule, Clock::time_point now) {
  int flown = 0;
  while (schedule.due(now) && flown < 1000) {
    schedule.advance(now);
    ++flown;
  }
  return flown;
}

TEST(StepSchedule, OnTimeEachStepIsDueAPeriodAfterTheLast) {
  StepSchedule schedule(kPeriod_s, kStart);
  EXPECT_FALSE(schedule.due(kStart));
  EXPECT_EQ(schedule.wait(kStart), kPeriod);
  EXPECT_EQ(schedule.wait(kStart + milliseconds(4)), milliseconds(6));
  for (int step = 1; step <= 100; ++step) {
    const Clock::time_point due_at = kStart + step * kPeriod;
    ASSERT_FALSE(schedule.due(due_at - milliseconds(1))) << step;
    ASSERT_EQ(steps_flown_at(schedule, due_at), 1) << step;
  }
  EXPECT_EQ(schedule.restarts(), 0);
  EXPECT_EQ(schedule.not_flown(), Clock::duration::zero());
}

TEST(StepSchedule, ALittleLateTheStepsDueRunBackToBackAndTheScheduleHolds) {
  StepSchedule schedule(kPeriod_s, kStart);
  // The first step woken 20 ms late, kMaxCatchUpSteps periods: it and the two due since run at
  // once, and the fourth is due at 40 ms, on the original schedule.
  EXPECT_EQ(steps_flown_at(schedule, kStart + milliseconds(30)), 3);
  EXPECT_EQ(schedule.wait(kStart + milliseconds(30)), kPeriod);
  EXPECT_EQ(steps_flown_at(schedule, kStart + milliseconds(40)), 1);
  // The step due at 50 ms woken 15 ms late: it and the one at 60 ms.
  EXPECT_EQ(steps_flown_at(schedule, kStart + milliseconds(65)), 2);
  EXPECT_EQ(schedule.wait(kStart + milliseconds(65)), milliseconds(5));
  EXPECT_EQ(schedule.restarts(), 0);
  EXPECT_EQ(schedule.not_flown(), Clock::duration::zero());
}

TEST(StepSchedule, AfterAStallTheScheduleStartsAgainAndTheStallIsNotFlown) {
  StepSchedule schedule(kPeriod_s, kStart);
  EXPECT_EQ(steps_flown_at(schedule, kStart + milliseconds(10)), 1);
  // A stall of half a second: 50 steps of sim time would be due. One is flown, the next a
  // period later.
  const Clock::time_point resumed = kStart + milliseconds(520);
  EXPECT_EQ(steps_flown_at(schedule, resumed), 1);
  EXPECT_EQ(schedule.restarts(), 1);
  EXPECT_EQ(schedule.not_flown(), milliseconds(500));  // the second step was due at 20 ms
  EXPECT_FALSE(schedule.due(resumed + milliseconds(9)));
  EXPECT_EQ(steps_flown_at(schedule, resumed + kPeriod), 1);
  // The step due at resumed + 20 ms woken 21 ms late, just over kMaxCatchUpSteps periods: the
  // schedule starts again too.
  EXPECT_EQ(steps_flown_at(schedule, resumed + milliseconds(41)), 1);
  EXPECT_EQ(schedule.restarts(), 2);
  EXPECT_EQ(schedule.not_flown(), milliseconds(500 + 21));
}

TEST(StepSchedule, TheWaitIsNeverNegativeNorLongerThanASecond) {
  StepSchedule slow(5.0, kStart);  // a period of 5 s: --rate 0.01
  EXPECT_EQ(slow.wait(kStart), std::chrono::seconds(1));
  StepSchedule late(kPeriod_s, kStart);
  EXPECT_EQ(late.wait(kStart + std::chrono::seconds(3)), Clock::duration::zero());
}

}  // namespace
}  // namespace aloft::sim_tool
