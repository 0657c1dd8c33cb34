#include "core/inputs.hpp"

#include "aloft/classification_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/message_budget.hpp"
#include "bridge/mission_message.hpp"
#include "lcm_codec.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <stdexcept>
#include <utility>

namespace aloft::daemon {
namespace {

// The bytes as exactly one Message (bus/lcm_codec.hpp); a negative size is no bytes at all.
// Memory running out while decoding is rethrown: file() counts it as an input failure, as it
// does wherever else filing runs out, not as a message found invalid.
template <typename Message>
bus::DecodeResult<Message> decode(const void* data, int size) {
  bus::DecodeResult<Message> result =
      size < 0 ? bus::decode<Message>(nullptr, 0)
               : bus::decode<Message>(data, static_cast<std::size_t>(size));
  if (result.problem.kind == bus::DecodeProblem::Kind::out_of_memory) throw std::bad_alloc();
  return result;
}

// An encoded mission_t with its utime (after the fingerprint) zeroed: the content, to compare.
constexpr std::size_t kMissionUtimeOffset = bridge::wire::kFingerprint;
std::vector<std::uint8_t> mission_content(const void* data, int size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::vector<std::uint8_t> content(bytes, bytes + size);
  if (content.size() >= kMissionUtimeOffset + bridge::wire::kInt64) {
    std::fill_n(content.begin() + kMissionUtimeOffset, bridge::wire::kInt64, std::uint8_t{0});
  }
  return content;
}

const char* mode_name(bridge::VehicleMode mode) {
  switch (mode) {
    case bridge::VehicleMode::idle: return "idle";
    case bridge::VehicleMode::flying: return "flying";
    case bridge::VehicleMode::hovering: return "hovering";
    case bridge::VehicleMode::classifying: return "classifying";
    case bridge::VehicleMode::finished: return "finished";
  }
  return "unknown";
}

std::string printed(const char* format, double a, double b, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, format, a, b, c);
  return text;
}

bool in_a_finish_area(const Mission& mission, const Vec2& position) {
  return std::any_of(mission.finish_areas.begin(), mission.finish_areas.end(),
                     [&](const FinishArea& area) { return area.area.contains(position); });
}

// Why `next` cannot follow `last` in one run (of the same clock), or empty.
std::string run_problem(const Mission& mission, const TimedVehicleState& last,
                        const bridge::VehicleState& next, double now_s) {
  const double advance_s = next.time_s - last.state.time_s;
  const double daemon_s = std::max(0.0, now_s - last.received_s);
  if (advance_s > kMaxClockRate * daemon_s + kClockSlack_s) {
    return printed("vehicle time jumped from %.2f s to %.2f s in %.2f s of daemon time",
                   last.state.time_s, next.time_s, daemon_s);
  }
  const double moved_m = (next.position - last.state.position).norm();
  const double reach_m =
      bridge::kMaxSpeedFactor * mission.vehicle.speed_mps * std::max(0.0, advance_s) +
      kPositionSlack_m;
  if (!(moved_m <= reach_m))
    return printed("the vehicle moved %.1f m in %.2f s", moved_m, advance_s);
  if (last.state.mode == bridge::VehicleMode::finished &&
      next.mode != bridge::VehicleMode::finished) {
    return std::string("mode went from finished to ") + mode_name(next.mode) + " without a restart";
  }
  return "";
}

}  // namespace

DaemonInputs::DaemonInputs(ChannelNames channels, std::size_t frame_capacity,
                           double mission_hold_off_s)
    : channels_(std::move(channels)),
      mission_hold_off_s_(mission_hold_off_s),
      frames_(frame_capacity) {}

void DaemonInputs::file(const std::string& channel, const void* data, int size,
                        double now_s) noexcept {
  try {
    file_checked(channel, data, size, now_s);
  } catch (const std::exception& error) {
    // Counted before any text is built: under memory pressure the text may fail too.
    {
      const std::lock_guard lock(mutex_);
      ++counters_.invalid;
      ++counters_.input_failures;
    }
    try {
      const std::string why = dynamic_cast<const std::bad_alloc*>(&error) != nullptr
                                  ? "out of memory while filing it"
                                  : std::string("filing it failed: ") + error.what();
      const std::lock_guard lock(mutex_);
      counters_.last_invalid = channel + ": " + why;
    } catch (...) {
    }
  } catch (...) {
    const std::lock_guard lock(mutex_);
    ++counters_.invalid;
    ++counters_.input_failures;
  }
}

void DaemonInputs::file_checked(const std::string& channel, const void* data, int size,
                                double now_s) {
  if (channel == channels_.mission) {
    if (!mission_fixed_) file_mission(data, size, now_s);
    return;
  }
  std::size_t budget_bytes = 0;
  if (channel == channels_.vehicle_state)
    budget_bytes = bridge::kVehicleStateBudget_bytes;
  else if (channel == channels_.detections)
    budget_bytes = bridge::kDetectionsBudget_bytes;
  else if (channel == channels_.classification)
    budget_bytes = bridge::kClassificationBudget_bytes;
  else
    return;  // not ours
  if (size > 0) {
    if (std::string why = bridge::over_budget(static_cast<std::size_t>(size), budget_bytes);
        !why.empty()) {
      return oversized(channel, why);
    }
  }
  const std::shared_ptr<const LoadedMission> mission = mission_.get();
  if (!mission) {
    const std::lock_guard lock(mutex_);
    ++counters_.before_mission;
    return;
  }
  if (channel == channels_.vehicle_state)
    file_vehicle(*mission, data, size, now_s);
  else if (channel == channels_.detections)
    file_detections(*mission, data, size);
  else
    file_classification(*mission, data, size);
}

void DaemonInputs::fix_mission(Mission mission, double now_s) {
  const std::vector<ScenarioError> errors = validate_mission(mission);
  if (!errors.empty()) {
    std::string text = "invalid mission:";
    for (const ScenarioError& error : errors) text += "\n  " + error.key_path + ": " + error.reason;
    throw std::invalid_argument(text);
  }
  mission_fixed_ = true;
  install(std::move(mission), now_s);
}

void DaemonInputs::file_mission(const void* data, int size, double now_s) {
  if (data == nullptr || size < 0) return invalid(channels_.mission, "does not decode");
  if (std::string why =
          bridge::over_budget(static_cast<std::size_t>(size), bridge::kMissionBudget_bytes);
      !why.empty()) {
    return oversized(channels_.mission, why);
  }
  const bridge::CountCheck counts =
      bridge::check_mission_counts(data, static_cast<std::size_t>(size));
  if (counts.over_limit) {
    return oversized(channels_.mission, counts.problem + " (" + std::to_string(size) + " bytes)");
  }
  if (!counts.problem.empty()) return invalid(channels_.mission, "malformed: " + counts.problem);
  std::vector<std::uint8_t> content = mission_content(data, size);
  if (content == mission_bytes_) return;  // the same mission again
  // Read and checked even within the hold-off (its budget bounds the work), so that what is
  // refused as invalid is counted as such and only a valid mission counts as held off.
  const bus::DecodeResult<mission_t> wire = decode<mission_t>(data, size);
  if (!wire) return invalid(channels_.mission, wire.reason());
  const mission_t& message = *wire.message;
  bridge::MissionDecodeResult decoded = bridge::from_message(message);
  if (!decoded.mission) {
    std::string reason = decoded.errors.empty() ? "invalid" : decoded.errors.front();
    if (decoded.errors.size() > 1)
      reason += " (and " + std::to_string(decoded.errors.size() - 1) + " more)";
    return invalid(channels_.mission, reason);
  }
  const std::shared_ptr<const LoadedMission> previous = mission_.get();
  if (previous && now_s - mission_installed_s_ < mission_hold_off_s_) {
    const std::lock_guard lock(mutex_);
    ++counters_.missions_held_off;
    return;
  }
  std::string installed = "'" + decoded.mission->name + "' as generation " +
                          std::to_string(previous ? previous->generation + 1 : 1);
  install(std::move(*decoded.mission), now_s);
  // What follows cannot throw: an allocation that fails above leaves the mission as it was.
  mission_bytes_ = std::move(content);
  mission_installed_s_ = now_s;
  const std::lock_guard lock(mutex_);
  ++counters_.missions_installed;
  counters_.last_install = std::move(installed);
}

void DaemonInputs::install(Mission mission, double now_s) {
  // Everything that allocates first, so that a failure leaves the old mission in force.
  const std::shared_ptr<const LoadedMission> previous = mission_.get();
  auto loaded = std::make_shared<LoadedMission>();
  loaded->generation = previous ? previous->generation + 1 : 1;
  loaded->loaded_s = now_s;
  loaded->mission = std::move(mission);
  std::vector<bool> classified(loaded->mission.agents.size(), false);
  frames_.take_all();  // the old mission's frames mean nothing for the new one
  candidate_.reset();
  vehicle_.publish(nullptr);
  {
    const std::lock_guard lock(mutex_);
    classified_.swap(classified);
    finished_ = false;
  }
  mission_.publish(std::move(loaded));
}

void DaemonInputs::file_vehicle(const LoadedMission& mission, const void* data, int size,
                                double now_s) {
  const bus::DecodeResult<vehicle_state_t> wire = decode<vehicle_state_t>(data, size);
  if (!wire) return invalid(channels_.vehicle_state, wire.reason());
  const vehicle_state_t& message = *wire.message;
  bridge::Decoded<bridge::VehicleState> decoded = bridge::from_message(message, mission.mission);
  if (!decoded.value) return invalid(channels_.vehicle_state, decoded.error);
  const bridge::VehicleState& state = *decoded.value;
  const std::shared_ptr<const TimedVehicleState> last = vehicle_.get();
  const bool finished = state.mode == bridge::VehicleMode::finished;
  if (!last) {
    // The first state of this generation: nothing to finish yet.
    if (finished) return implausible("finished as the first state of a run");
    return accept_vehicle(state, now_s);
  }
  if (state.time_s < last->state.time_s - kVehicleRestart_s)
    return restart_candidate(mission, state, now_s);
  if (state.time_s < last->state.time_s) {
    const std::lock_guard lock(mutex_);
    ++counters_.late_vehicle_states;  // overtaken on the way: the newer state stands
    return;
  }
  if (std::string why = run_problem(mission.mission, *last, state, now_s); !why.empty())
    return implausible(why);
  if (finished && !in_a_finish_area(mission.mission, state.position))
    return implausible(printed("finished at (%.1f, %.1f), outside every finish area",
                               state.position.x(), state.position.y()));
  if (candidate_) {
    implausible(printed("a run from %.2f s (%.0f states) was no restart: the current run went on",
                        candidate_->first_s, candidate_->states));
    candidate_.reset();
  }
  accept_vehicle(state, now_s);
}

void DaemonInputs::restart_candidate(const LoadedMission& mission,
                                     const bridge::VehicleState& state, double now_s) {
  const double from_s = vehicle_.get()->state.time_s;
  if (candidate_ && state.time_s >= candidate_->last.state.time_s) {
    std::string why = run_problem(mission.mission, candidate_->last, state, now_s);
    if (why.empty() && (state.mode == bridge::VehicleMode::finished || state.episode_over))
      why = "over within its first states";
    if (!why.empty()) {
      candidate_.reset();
      return implausible("restart: " + why);
    }
    candidate_->last = {state, now_s};
    ++candidate_->states;
  } else if (candidate_ && state.time_s >= candidate_->last.state.time_s - kVehicleRestart_s) {
    const std::lock_guard lock(mutex_);
    ++counters_.late_vehicle_states;
    return;
  } else {
    if (state.time_s > kRestartStart_s) {
      return implausible(
          printed("vehicle time went back from %.2f s to %.2f s: no restart "
                  "(a new run begins within %.0f s)",
                  from_s, state.time_s, kRestartStart_s));
    }
    if (state.mode == bridge::VehicleMode::finished || state.episode_over) {
      return implausible(
          printed("vehicle time went back from %.2f s to %.2f s, the episode "
                  "over: no restart (a new run begins flying)",
                  from_s, state.time_s));
    }
    candidate_ = Candidate{state.time_s, now_s, {state, now_s}, 1};
  }
  // On both clocks: a burst of forged states may run the vehicle's clock on at once, not the
  // daemon's (kMaxClockRate bounds how much faster than it the vehicle's runs).
  if (candidate_->last.state.time_s - candidate_->first_s < kRestartConfirm_s ||
      now_s - candidate_->first_received_s < kRestartConfirm_s / kMaxClockRate)
    return;
  std::string restart =
      printed("vehicle time went back from %.2f s to %.2f s", from_s, candidate_->first_s);
  const TimedVehicleState newest = candidate_->last;
  install(mission.mission, now_s);  // a copy: `mission` is the generation being replaced
  accept_vehicle(newest.state, newest.received_s);
  const std::lock_guard lock(mutex_);
  ++counters_.vehicle_restarts;
  counters_.last_restart = std::move(restart);
}

void DaemonInputs::accept_vehicle(const bridge::VehicleState& state, double now_s) {
  auto timed = std::make_shared<const TimedVehicleState>(TimedVehicleState{state, now_s});
  if (state.mode == bridge::VehicleMode::finished) {
    const std::lock_guard lock(mutex_);
    finished_ = true;
  }
  vehicle_.publish(std::move(timed));
}

void DaemonInputs::file_detections(const LoadedMission& mission, const void* data, int size) {
  const bus::DecodeResult<detections_t> wire = decode<detections_t>(data, size);
  if (!wire) return invalid(channels_.detections, wire.reason());
  const detections_t& message = *wire.message;
  bridge::Decoded<SensorFrame> decoded = bridge::from_message(message, mission.mission);
  if (!decoded.value) return invalid(channels_.detections, decoded.error);
  frames_.push(std::move(*decoded.value));
}

void DaemonInputs::file_classification(const LoadedMission& mission, const void* data, int size) {
  const bus::DecodeResult<classification_t> wire = decode<classification_t>(data, size);
  if (!wire) return invalid(channels_.classification, wire.reason());
  const classification_t& message = *wire.message;
  bridge::Decoded<ClassificationEvent> decoded = bridge::from_message(message, mission.mission);
  if (!decoded.value) return invalid(channels_.classification, decoded.error);
  const std::lock_guard lock(mutex_);
  if (decoded.value->target < static_cast<int>(classified_.size()))
    classified_[decoded.value->target] = true;
}

void DaemonInputs::invalid(const std::string& channel, const std::string& reason) {
  const std::lock_guard lock(mutex_);
  ++counters_.invalid;
  counters_.last_invalid = channel + ": " + reason;
}

void DaemonInputs::oversized(const std::string& channel, const std::string& reason) {
  invalid(channel, reason);
  const std::lock_guard lock(mutex_);
  ++counters_.oversized;
}

void DaemonInputs::implausible(const std::string& reason) {
  const std::lock_guard lock(mutex_);
  ++counters_.implausible_vehicle_states;
  counters_.last_implausible = reason;
}

MissionProgress DaemonInputs::progress() const {
  const std::lock_guard lock(mutex_);
  MissionProgress progress;
  progress.classified = classified_;
  progress.finished = finished_;
  return progress;
}

InputCounters DaemonInputs::counters() const {
  InputCounters counters;
  {
    const std::lock_guard lock(mutex_);
    counters = counters_;
  }
  counters.frame_drops = frames_.drops();
  return counters;
}

}  // namespace aloft::daemon
