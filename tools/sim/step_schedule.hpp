// StepSchedule: when aloft-sim's live loops fly their next simulator step, on the steady clock,
// and what they do after a stall. Pure: the time is passed in. Owned by the live loop; one thread.
//
// The schedule is absolute (step k is due at start + k periods), so that the usual lateness of a
// wake-up delays no later step: a step a little late is followed by the next one at once, until
// the schedule is met again. But only up to kMaxCatchUpSteps behind. Further behind, after a stall
// (the process descheduled, a virtual machine's vCPU held, SIGSTOP), the schedule starts again
// from now and the steps missed are never flown: the simulated world stood still while the
// process did. Catching up would fly the stall in a burst (at --rate 20 a 50 ms stall is 1 s of
// sim time) on the inputs that queued during it, all read before the burst's first step and none
// after, so the time-outs that watch those inputs (PX4's offboard loss, the payload's classify
// intent, the command timeout) would fire though no peer stopped sending; a real autopilot does
// not fly a second of its life in a millisecond either. The cost: sim time falls behind wall time
// x rate by the stalls. Peers on sim time (MAVLink time_boot_ms, ALOFT_VEHICLE_STATE.sim_time_s)
// see nothing; peers that time out on their own clock see the stall as what it was, a vehicle
// that went quiet. The restarts are counted for the log.
#pragma once

#include <algorithm>
#include <chrono>

namespace aloft::sim_tool {

class StepSchedule {
 public:
  using Clock = std::chrono::steady_clock;
  // Late by this many periods or fewer, the steps due run back to back (two: 0.1 s of sim time,
  // a fifth of the shortest default time-out above, 0.5 s, so that a catch-up cannot fire one).
  static constexpr int kMaxCatchUpSteps = 2;

  // The first step is due one period after `start`.
  StepSchedule(double period_s, Clock::time_point start)
      : period_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period_s))),
        next_(start + period_) {}

  bool due(Clock::time_point now) const { return now >= next_; }
  // How long until the step is due: zero when it is, at most a second (a wait is cut short to
  // look at stop requests anyway).
  Clock::duration wait(Clock::time_point now) const {
    return std::clamp<Clock::duration>(next_ - now, Clock::duration::zero(),
                                       std::chrono::seconds(1));
  }

  // The step due is being flown (at `now`): the next one is due a period after it, or, when the
  // step is more than kMaxCatchUpSteps periods late, a period after now (the schedule starts
  // again from this step).
  void advance(Clock::time_point now) {
    const Clock::duration late = now - next_;
    if (late <= kMaxCatchUpSteps * period_) {
      next_ += period_;
      return;
    }
    ++restarts_;
    not_flown_ += late;
    next_ = now + period_;
  }

  // The stalls after which the schedule started again, and the wall time they cost: sim time is
  // behind wall time x rate by that much.
  long restarts() const { return restarts_; }
  Clock::duration not_flown() const { return not_flown_; }

 private:
  Clock::duration period_;
  Clock::time_point next_;
  long restarts_ = 0;
  Clock::duration not_flown_ = Clock::duration::zero();
};

}  // namespace aloft::sim_tool
