// Failsafe: aloftd's supervisor of its own inputs (daemon/README.md, Threads: the executor) as a
// pure, table-driven state machine. Every executor tick it is told what the daemon knows — whether
// a mission is loaded or finished, when the latest vehicle state and the latest plan arrived — and
// answers with the state the daemon is in, what the executor must do about it, and why, in words
// for ALOFT_STATUS. The transition table in failsafe.cpp is the whole policy; each failsafe has
// its trigger and its own clear condition (its resume):
//
//   state          action       entered when                         left (resume) when
//   no_mission     idle         no mission is loaded                 a mission is loaded
//   finished       idle         the mission reports finished         a new, unfinished mission
//   vehicle_stale  hover        no vehicle state for vehicle_stale_s a vehicle state younger than
//   it plan_stale     hover        no plan for plan_stale_s             a plan arrives after
//   entering nominal        follow_plan  none of the above                    one of the above
//
// Rows are tried in order, so a higher row wins when several hold (no mission before everything;
// a stale vehicle before a stale plan: without the vehicle's position no plan can be followed).
// A resume lands in nominal and the table is tried again at once, so one update settles: a
// vehicle that comes back while the plan is stale goes straight to plan_stale. Before the first
// plan, the plan's age counts from when the mission was loaded.
//
// Holds its state, when it entered it and a count of entries per state; no clock (time comes
// with every call, on the daemon's steady clock, in seconds). Single-threaded: the executor's.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace aloft {

enum class FailsafeState { no_mission, finished, vehicle_stale, plan_stale, nominal };
inline constexpr int kFailsafeStates = 5;

enum class FailsafeAction {
  idle,         // command nothing: there is nothing to fly
  hover,        // command a hover where the vehicle is
  follow_plan,  // the executor follows its plan
};

struct FailsafeInputs {
  double now_s = 0.0;
  bool mission_loaded = false;
  double mission_loaded_s = 0.0;  // when the current mission was loaded
  bool mission_finished = false;
  std::optional<double> last_vehicle_state_s;  // arrival of the latest vehicle state; none yet
  std::optional<double> last_plan_s;           // arrival of the latest plan; none yet
};

struct FailsafeThresholds {
  double vehicle_stale_s = 0.5;  // daemon.vehicle_stale_s
  double plan_stale_s = 5.0;     // daemon.plan_stale_s
};

struct FailsafeReport {
  FailsafeState state = FailsafeState::no_mission;
  FailsafeAction action = FailsafeAction::idle;
  bool changed = false;  // this update entered `state`
  double since_s = 0.0;  // when `state` was entered
  std::string reason;    // e.g. "vehicle state 0.8 s old"; empty when nominal
};

class Failsafe {
 public:
  // Throws std::invalid_argument, naming the field, for a threshold that is not positive and
  // finite.
  explicit Failsafe(const FailsafeThresholds& thresholds = {});

  // Throws std::invalid_argument for a non-finite time or one before the previous update's.
  FailsafeReport update(const FailsafeInputs& inputs);

  FailsafeState state() const { return state_; }
  // How many times `state` has been entered (the initial no_mission counts once).
  long entries(FailsafeState state) const { return entries_[static_cast<int>(state)]; }

 private:
  FailsafeThresholds thresholds_;
  FailsafeState state_ = FailsafeState::no_mission;
  double since_s_ = 0.0;
  std::optional<double> last_now_s_;
  std::array<long, kFailsafeStates> entries_{1, 0, 0, 0, 0};
};

const char* to_string(FailsafeState state);
const char* to_string(FailsafeAction action);

}  // namespace aloft
