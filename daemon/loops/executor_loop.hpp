// aloftd's executor loop (daemon/README.md, Threads): one cycle runs the failsafe, then either a
// hover command (the failsafe holds the vehicle) or one tick of the executor along the latest plan
// (ALOFT_COMMAND every tick: the vehicle's heartbeat), asking the planner for a plan when the
// executor needs one (or, compute-aware, letting the T_r tick pass), then ALOFT_STATUS through its
// StatusPublisher. It holds the executor, the failsafe, the meta level's memory
// (DeliberationPolicy) and what it last applied and sent. The Runtime calls cycle() from the
// executor thread at daemon.executor_rate_hz; a unit test calls it directly.
#pragma once

#include "aloft/execution/deliberation_policy.hpp"
#include "aloft/execution/executor.hpp"
#include "aloft/execution/failsafe.hpp"
#include "bridge/command_intake.hpp"
#include "loops/loop_wiring.hpp"
#include "loops/status_publisher.hpp"

#include <cstdint>
#include <limits>
#include <optional>

namespace aloft::daemon {

class ExecutorLoop {
 public:
  explicit ExecutorLoop(LoopWiring wiring);

  void cycle(double now_s);

 private:
  // Follows the plan one tick; true when it let a T_r tick pass instead of asking for a plan.
  bool follow(const LoadedMission& mission, const TimedVehicleState& vehicle,
              const MissionProgress& progress, double now_s);

  LoopWiring wiring_;
  Failsafe failsafe_;
  std::optional<Executor> executor_;
  DeliberationPolicy policy_;
  StatusPublisher status_;
  std::uint64_t generation_ = 0;
  std::uint64_t applied_plan_ = 0;       // the plans handoff's version last looked at
  std::uint64_t hovered_for_cycle_ = 0;  // the planning cycle last hovered for
  // The daemon's own hover commands take ids far above the executor's, so each is new to the
  // vehicle and never collides with one of the executor's.
  std::uint64_t hover_sequence_ = bridge::kHoverSequenceBase;
  double last_tick_s_ = -std::numeric_limits<double>::infinity();  // episode time of the last tick
  double heading_rad_ = 0.0;  // the last command's camera heading, which a hover keeps
  double last_deferral_s_ = -std::numeric_limits<double>::infinity();
};

}  // namespace aloft::daemon
