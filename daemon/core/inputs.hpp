// DaemonInputs: everything aloftd hears, filed for its threads. The lcm-io thread hands it each
// message's raw bytes with its channel and arrival time; it decodes, checks (daemon/bridge) and
// files the message — the mission and the vehicle state as the newest snapshot, sensor frames in
// a bounded inbox, classifications as progress — or drops it and counts why. Readers on any
// thread get snapshots or take what waits. No LCM and no clock of its own: bytes and times come in.
//
// The mission: ALOFT_MISSION repeats at 1 Hz; the same content again changes nothing, different
// content is a new mission (its generation increases, progress and frames start afresh). A
// mission given up front (aloftd --mission FILE) is fixed: ALOFT_MISSION is then ignored.
//
// A vehicle whose clock goes back by more than kVehicleRestart_s has restarted (a new aloft-sim,
// a rebooted autopilot): its run is a new episode of the same mission, which is installed again
// as a new generation. A state older than the newest by less than that was overtaken on the way
// and is dropped (counted). Until a mission is known, vehicle states, detections and
// classifications cannot be checked against its world and ids, and are dropped (counted apart
// from the invalid ones).
#pragma once

#include "aloft/config/config.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"
#include "bridge/sim_messages.hpp"
#include "core/handoff.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace aloft::daemon {

struct LoadedMission {
  Mission mission;
  std::uint64_t generation = 0;  // 1 for the first mission, +1 per new one
  double loaded_s = 0.0;         // arrival, on the daemon's clock
};

struct TimedVehicleState {
  bridge::VehicleState state;
  double received_s = 0.0;  // on the daemon's clock
};

// A vehicle state this much older than the last one is a restarted vehicle, not a late message.
inline constexpr double kVehicleRestart_s = 1.0;

struct InputCounters {
  std::int64_t invalid = 0;              // failed to decode, or to pass the checks
  std::int64_t before_mission = 0;       // arrived before any mission was known
  std::int64_t frame_drops = 0;          // sensor frames pushed out of a full inbox
  std::int64_t late_vehicle_states = 0;  // older than the newest (reordered): dropped
  std::int64_t vehicle_restarts = 0;     // the vehicle's clock went back: the mission began again
  std::string last_invalid;              // channel and reason of the latest invalid message
  std::string last_restart;              // the latest restart's times, for the log
};

class DaemonInputs {
 public:
  explicit DaemonInputs(ChannelNames channels, std::size_t frame_capacity = 64);

  // lcm-io thread. Messages on other channels are not aloftd's and are ignored.
  void file(const std::string& channel, const void* data, int size, double now_s);
  // Fixes the mission (aloftd --mission); throws std::invalid_argument listing what is wrong
  // with an invalid one.
  void fix_mission(Mission mission, double now_s);

  // Any thread.
  std::shared_ptr<const LoadedMission> mission() const { return mission_.get(); }
  std::shared_ptr<const TimedVehicleState> vehicle() const { return vehicle_.get(); }
  std::vector<SensorFrame> take_frames() { return frames_.take_all(); }
  // Classified flags parallel to the mission's agents; finished when the vehicle says so.
  MissionProgress progress() const;
  InputCounters counters() const;

 private:
  void file_mission(const void* data, int size, double now_s);
  void file_vehicle(const LoadedMission& mission, const void* data, int size, double now_s);
  void file_detections(const LoadedMission& mission, const void* data, int size);
  void file_classification(const LoadedMission& mission, const void* data, int size);
  void install(Mission mission, double now_s);
  void invalid(const std::string& channel, const std::string& reason);

  const ChannelNames channels_;
  Latest<LoadedMission> mission_;
  Latest<TimedVehicleState> vehicle_;
  Inbox<SensorFrame> frames_;
  bool mission_fixed_ = false;
  std::vector<std::uint8_t> mission_bytes_;  // the current mission's encoding, utime zeroed

  mutable std::mutex mutex_;  // guards what follows
  std::vector<bool> classified_;
  bool finished_ = false;
  InputCounters counters_;
};

}  // namespace aloft::daemon
