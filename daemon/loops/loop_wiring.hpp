// What aloftd's loops (estimator_loop, planner_loop, executor_loop, status_publisher) share: the
// handoffs between them (LoopHandoffs: immutable snapshots, atomics, the replan request), and what
// each is built from (LoopWiring: the configuration, the inputs, the bus, the log, the clocks).
// The Runtime (daemon.cpp) owns one LoopHandoffs and everything a LoopWiring borrows, which must
// outlive the loops; a unit test owns them itself. Every member of LoopHandoffs may be used from
// any thread.
#pragma once

#include "aloft/belief/estimator.hpp"
#include "aloft/config/config.hpp"
#include "aloft/planning/deadline.hpp"
#include "aloft/planning/plan.hpp"
#include "core/handoff.hpp"
#include "core/inputs.hpp"
#include "core/loop_timing.hpp"
#include "message_bus.hpp"

#include <spdlog/logger.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace aloft::daemon {

struct BeliefHandoff {
  std::shared_ptr<const BeliefSnapshot> snapshot;
  std::uint64_t generation = 0;
};

struct PlanHandoff {
  std::shared_ptr<const Plan> plan;
  double made_s = 0.0;
  std::uint64_t generation = 0;
};

struct PlannerFigures {
  double deadline_ms = 0.0;
  double time_used_ms = 0.0;
  PlanFigures plan;  // what the replan chose and bought
};

// What the executor tells the planner of the flight when it asks for a plan: the compute-aware
// planner values continuing it (DeliberationTerms).
struct FlightHandoff {
  std::optional<Vec2> continuation;  // the end of the fly action being followed
  bool acting = false;               // an action is being followed (else the vehicle hovers)
  std::uint64_t generation = 0;
};

struct LoopHandoffs {
  Latest<BeliefHandoff> belief;               // estimator → planner, executor
  Latest<PlanHandoff> plans;                  // planner → executor
  Latest<PlannerFigures> planner_figures;     // planner → status
  Latest<FlightHandoff> flight;               // executor → planner, with each request
  Latest<LoopHealth> estimator_health;        // fixed_rate → status
  Latest<LoopHealth> executor_health;         // fixed_rate → status
  std::atomic<bool> replan_requested{false};  // executor → planner; replan_cv wakes it
  std::atomic<bool> planning{false};          // the planner is between snapshot and plan
  std::atomic<std::uint64_t> planning_cycles{0};
  std::atomic<std::int64_t> replans_skipped{0};  // T_r ticks let pass, since start
  std::atomic<std::int64_t> messages{0};         // accepted by the bus, since the last status
  std::atomic<std::int64_t> plans_made{0};       // since the last status
  std::mutex replan_mutex;                       // only for replan_cv's waits
  std::condition_variable replan_cv;
};

struct LoopWiring {
  const AloftConfig& config;
  std::uint64_t seed = 0;  // the estimator's and the planner's engines derive from it
  DaemonInputs& inputs;
  LoopHandoffs& handoffs;
  bus::MessageBus& bus;  // every publish: its implementation serialises the publishers
  std::shared_ptr<spdlog::logger> log;
  // The daemon's clock (daemon seconds): deadlines and the planner's time use it; a cycle's now
  // comes from its caller.
  const Clock& clock;
  std::function<std::int64_t()> unix_us;  // the messages' utime fields
};

// Files what `bus` accepts on the mission, vehicle state, detections and classification channels
// into `inputs` at `clock`'s time, counting each in handoffs.messages. Handlers run where the
// bus delivers (aloftd's lcm-io thread).
void subscribe_inputs(bus::MessageBus& bus, const ChannelNames& channels, DaemonInputs& inputs,
                      const Clock& clock, LoopHandoffs& handoffs);

}  // namespace aloft::daemon
