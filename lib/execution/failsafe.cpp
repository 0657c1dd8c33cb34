#include "aloft/execution/failsafe.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

enum class Trigger {
  no_mission,        // no mission is loaded
  mission_loaded,    // a mission is loaded
  finished,          // the mission reports finished
  unfinished,        // the mission does not (a new one)
  vehicle_stale,     // no vehicle state yet, or the latest is vehicle_stale_s old or more
  vehicle_fresh,     // the latest vehicle state is younger than vehicle_stale_s
  plan_stale,        // the latest plan (or the mission's loading) is plan_stale_s old or more
  plan_since_entry,  // a plan arrived at or after the current state was entered
};

constexpr unsigned bit(FailsafeState state) { return 1u << static_cast<unsigned>(state); }
constexpr unsigned kAny = (1u << kFailsafeStates) - 1u;

struct Transition {
  unsigned from;  // the states this row applies in (bits of FailsafeState)
  Trigger when;
  FailsafeState to;
};

// The policy (see the header's table). First matching row wins.
constexpr Transition kTransitions[] = {
    {kAny, Trigger::no_mission, FailsafeState::no_mission},
    {bit(FailsafeState::no_mission), Trigger::mission_loaded, FailsafeState::nominal},
    {kAny, Trigger::finished, FailsafeState::finished},
    {bit(FailsafeState::finished), Trigger::unfinished, FailsafeState::nominal},
    {bit(FailsafeState::nominal) | bit(FailsafeState::plan_stale), Trigger::vehicle_stale,
     FailsafeState::vehicle_stale},
    {bit(FailsafeState::vehicle_stale), Trigger::vehicle_fresh, FailsafeState::nominal},
    {bit(FailsafeState::nominal), Trigger::plan_stale, FailsafeState::plan_stale},
    {bit(FailsafeState::plan_stale), Trigger::plan_since_entry, FailsafeState::nominal},
};
constexpr int kRows = static_cast<int>(sizeof(kTransitions) / sizeof(kTransitions[0]));

constexpr FailsafeAction kActions[kFailsafeStates] = {
    FailsafeAction::idle,         // no_mission
    FailsafeAction::idle,         // finished
    FailsafeAction::hover,        // vehicle_stale
    FailsafeAction::hover,        // plan_stale
    FailsafeAction::follow_plan,  // nominal
};

double vehicle_age_s(const FailsafeInputs& in) {
  return in.last_vehicle_state_s ? in.now_s - *in.last_vehicle_state_s : HUGE_VAL;
}

// Before the mission's first plan, or with only a plan from before it, the age counts from the
// mission's loading.
double plan_age_s(const FailsafeInputs& in) {
  double since = in.mission_loaded_s;
  if (in.last_plan_s && *in.last_plan_s > since) since = *in.last_plan_s;
  return in.now_s - since;
}

bool holds(Trigger trigger, const FailsafeInputs& in, const FailsafeThresholds& limits,
           double entered_s) {
  switch (trigger) {
    case Trigger::no_mission: return !in.mission_loaded;
    case Trigger::mission_loaded: return in.mission_loaded;
    case Trigger::finished: return in.mission_finished;
    case Trigger::unfinished: return !in.mission_finished;
    case Trigger::vehicle_stale: return !(vehicle_age_s(in) < limits.vehicle_stale_s);
    case Trigger::vehicle_fresh: return vehicle_age_s(in) < limits.vehicle_stale_s;
    case Trigger::plan_stale: return plan_age_s(in) >= limits.plan_stale_s;
    case Trigger::plan_since_entry: return in.last_plan_s && *in.last_plan_s >= entered_s;
  }
  return false;
}

std::string seconds(double value_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", value_s);
  return text;
}

std::string reason(FailsafeState state, const FailsafeInputs& in) {
  switch (state) {
    case FailsafeState::no_mission: return "no mission loaded";
    case FailsafeState::finished: return "mission finished";
    case FailsafeState::vehicle_stale:
      return in.last_vehicle_state_s ? "vehicle state " + seconds(vehicle_age_s(in)) + " old"
                                     : "no vehicle state yet";
    case FailsafeState::plan_stale: return "no plan for " + seconds(plan_age_s(in));
    case FailsafeState::nominal: return "";
  }
  return "";
}

void check_threshold(double value, const char* name) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("Failsafe: ") + name + " = " + std::to_string(value) +
                                " must be positive and finite");
  }
}

}  // namespace

Failsafe::Failsafe(const FailsafeThresholds& thresholds) : thresholds_(thresholds) {
  check_threshold(thresholds.vehicle_stale_s, "vehicle_stale_s");
  check_threshold(thresholds.plan_stale_s, "plan_stale_s");
}

FailsafeReport Failsafe::update(const FailsafeInputs& inputs) {
  if (!std::isfinite(inputs.now_s)) throw std::invalid_argument("Failsafe: now_s is not finite");
  if (last_now_s_ && inputs.now_s < *last_now_s_) {
    throw std::invalid_argument("Failsafe: now_s = " + std::to_string(inputs.now_s) +
                                " is before the previous update's " + std::to_string(*last_now_s_));
  }
  if (!last_now_s_) since_s_ = inputs.now_s;
  last_now_s_ = inputs.now_s;

  FailsafeReport report;
  // Every row leads to a state whose own leaving rows contradict the one that led there, so the
  // table settles within as many passes as it has rows.
  for (int pass = 0; pass < kRows; ++pass) {
    const Transition* taken = nullptr;
    for (const Transition& row : kTransitions) {
      if ((row.from & bit(state_)) == 0 || row.to == state_) continue;
      if (holds(row.when, inputs, thresholds_, since_s_)) {
        taken = &row;
        break;
      }
    }
    if (taken == nullptr) break;
    state_ = taken->to;
    since_s_ = inputs.now_s;
    ++entries_[static_cast<int>(state_)];
    report.changed = true;
  }
  report.state = state_;
  report.action = kActions[static_cast<int>(state_)];
  report.since_s = since_s_;
  report.reason = reason(state_, inputs);
  return report;
}

const char* to_string(FailsafeState state) {
  switch (state) {
    case FailsafeState::no_mission: return "no_mission";
    case FailsafeState::finished: return "finished";
    case FailsafeState::vehicle_stale: return "vehicle_stale";
    case FailsafeState::plan_stale: return "plan_stale";
    case FailsafeState::nominal: return "nominal";
  }
  return "?";
}

const char* to_string(FailsafeAction action) {
  switch (action) {
    case FailsafeAction::idle: return "idle";
    case FailsafeAction::hover: return "hover";
    case FailsafeAction::follow_plan: return "follow_plan";
  }
  return "?";
}

}  // namespace aloft
