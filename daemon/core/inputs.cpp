#include "core/inputs.hpp"

#include "aloft/classification_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace aloft::daemon {
namespace {

template <typename Message>
bool decode(Message& message, const void* data, int size) {
  return data != nullptr && size >= 0 && message.decode(data, 0, size) == size;
}

std::vector<std::uint8_t> encoded(const mission_t& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace

DaemonInputs::DaemonInputs(ChannelNames channels, std::size_t frame_capacity)
    : channels_(std::move(channels)), frames_(frame_capacity) {}

void DaemonInputs::file(const std::string& channel, const void* data, int size, double now_s) {
  if (channel == channels_.mission) {
    if (!mission_fixed_) file_mission(data, size, now_s);
    return;
  }
  const bool ours = channel == channels_.vehicle_state || channel == channels_.detections ||
                    channel == channels_.classification;
  if (!ours) return;
  const std::shared_ptr<const LoadedMission> mission = mission_.get();
  if (!mission) {
    const std::lock_guard lock(mutex_);
    ++counters_.before_mission;
    return;
  }
  if (channel == channels_.vehicle_state) file_vehicle(*mission, data, size, now_s);
  else if (channel == channels_.detections) file_detections(*mission, data, size);
  else file_classification(*mission, data, size);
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
  mission_t message;
  if (!decode(message, data, size)) return invalid(channels_.mission, "does not decode");
  message.utime = 0;
  std::vector<std::uint8_t> bytes = encoded(message);
  if (bytes == mission_bytes_) return;  // the same mission again
  bridge::MissionDecodeResult decoded = bridge::from_message(message);
  if (!decoded.mission) {
    std::string reason = decoded.errors.empty() ? "invalid" : decoded.errors.front();
    if (decoded.errors.size() > 1)
      reason += " (and " + std::to_string(decoded.errors.size() - 1) + " more)";
    return invalid(channels_.mission, reason);
  }
  mission_bytes_ = std::move(bytes);
  install(std::move(*decoded.mission), now_s);
}

void DaemonInputs::install(Mission mission, double now_s) {
  const std::shared_ptr<const LoadedMission> previous = mission_.get();
  auto loaded = std::make_shared<LoadedMission>();
  loaded->generation = previous ? previous->generation + 1 : 1;
  loaded->loaded_s = now_s;
  {
    const std::lock_guard lock(mutex_);
    classified_.assign(mission.agents.size(), false);
    finished_ = false;
  }
  loaded->mission = std::move(mission);
  frames_.take_all();  // the old mission's frames mean nothing for the new one
  vehicle_.publish(nullptr);
  mission_.publish(std::move(loaded));
}

void DaemonInputs::file_vehicle(const LoadedMission& mission, const void* data, int size,
                                double now_s) {
  vehicle_state_t message;
  if (!decode(message, data, size)) return invalid(channels_.vehicle_state, "does not decode");
  bridge::Decoded<bridge::VehicleState> decoded = bridge::from_message(message, mission.mission);
  if (!decoded.value) return invalid(channels_.vehicle_state, decoded.error);
  const std::shared_ptr<const TimedVehicleState> last = vehicle_.get();
  if (last && decoded.value->time_s < last->state.time_s - kVehicleRestart_s) {
    {
      const std::lock_guard lock(mutex_);
      ++counters_.vehicle_restarts;
      char text[96];
      std::snprintf(text, sizeof text, "vehicle time went back from %.2f s to %.2f s",
                    last->state.time_s, decoded.value->time_s);
      counters_.last_restart = text;
    }
    install(mission.mission, now_s);  // a copy: `mission` is the generation being replaced
  } else if (last && decoded.value->time_s < last->state.time_s) {
    const std::lock_guard lock(mutex_);
    ++counters_.late_vehicle_states;  // overtaken on the way: the newer state stands
    return;
  }
  if (decoded.value->mode == bridge::VehicleMode::finished) {
    const std::lock_guard lock(mutex_);
    finished_ = true;
  }
  vehicle_.publish(
      std::make_shared<const TimedVehicleState>(TimedVehicleState{*decoded.value, now_s}));
}

void DaemonInputs::file_detections(const LoadedMission& mission, const void* data, int size) {
  detections_t message;
  if (!decode(message, data, size)) return invalid(channels_.detections, "does not decode");
  bridge::Decoded<SensorFrame> decoded = bridge::from_message(message, mission.mission);
  if (!decoded.value) return invalid(channels_.detections, decoded.error);
  frames_.push(std::move(*decoded.value));
}

void DaemonInputs::file_classification(const LoadedMission& mission, const void* data, int size) {
  classification_t message;
  if (!decode(message, data, size)) return invalid(channels_.classification, "does not decode");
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
