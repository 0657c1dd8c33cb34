// DaemonInputs: everything aloftd hears, filed for its threads. The lcm-io thread hands it each
// message's raw bytes with its channel and arrival time; it decodes, checks (daemon/bridge) and
// files the message — the mission and the vehicle state as the newest snapshot, sensor frames in
// a bounded inbox, classifications as progress — or drops it and counts why. Readers on any
// thread get snapshots or take what waits. No LCM and no clock of its own: bytes and times come in.
//
// Bounded work: a message larger than its type's budget (bridge/message_budget.hpp), or an
// ALOFT_MISSION whose counts exceed their limits, is refused before anything is decoded (counted
// oversized and invalid). Nothing escapes file(): std::bad_alloc or any other exception drops
// that message, counted (input_failures and invalid), and the next one is filed as usual.
//
// The mission: ALOFT_MISSION repeats at 1 Hz; the same content again changes nothing, different
// content is a new mission (its generation increases, progress and frames start afresh). A valid
// new mission within the hold-off (kMissionHoldOff_s of daemon time) of the last install is
// refused and counted; the first one after it wins (the ground station repeats its
// mission every second, so a real change is taken within the hold-off and a second). A mission
// given up front (aloftd --mission FILE) is fixed: ALOFT_MISSION is then ignored.
//
// The vehicle (daemon/README.md, "Refused input"): a state that makes no sense after the last one
// is refused and counted (implausible_vehicle_states), not obeyed — a clock that runs ahead of
// the daemon's by more than kMaxClockRate times plus kClockSlack_s, a move faster than
// kMaxSpeedFactor times the vehicle's speed, FINISHED outside every finish area or as the first
// state of a run, anything but FINISHED after it. A clock that goes back by more than
// kVehicleRestart_s is a candidate restart (a new aloft-sim, a rebooted autopilot): it must begin
// within kRestartStart_s of its run's start, not finished, and it is taken only once its own
// clock has run kRestartConfirm_s with no state of the current run in between; then its run is a
// new episode of the same mission, installed again as a new generation. A state of the current
// run cancels the candidate (counted implausible). A state older than the newest by less than
// kVehicleRestart_s was overtaken on the way and is dropped (counted). Until a mission is known,
// vehicle states, detections and classifications cannot be checked against its world and ids,
// and are dropped (counted apart from the invalid ones).
#pragma once

#include "aloft/config/config.hpp"
#include "aloft/planning/mission_progress.hpp"
#include "aloft/world/scenario.hpp"
#include "aloft/world/sensor_frame.hpp"
#include "bridge/sim_messages.hpp"
#include "core/handoff.hpp"

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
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
// A restarted vehicle's first state is at most this far into its run (aloft-sim's is one step).
inline constexpr double kRestartStart_s = 5.0;
// A restart is taken once its clock has run this far, and the daemon's clock a
// 1/kMaxClockRate share of it, with no state of the current run in between: so neither one forged
// state nor a burst of them can begin the mission again (aloft-sim publishes every 0.05 s of its
// time, so the current run speaks up within the confirmation).
inline constexpr double kRestartConfirm_s = 0.25;
// The vehicle's clock runs at the daemon's time scale (aloft-sim --rate R with aloftd
// --time-scale R); between two states it may advance by at most kMaxClockRate times the daemon
// time elapsed plus kClockSlack_s (delivery jitter, a stalled lcm-io thread catching up).
inline constexpr double kMaxClockRate = 2.0;
inline constexpr double kClockSlack_s = 1.0;
// A move between two states may exceed kMaxSpeedFactor x speed x time by this much (rounding).
inline constexpr double kPositionSlack_m = 1.0;
// New mission content within this much daemon time of the last install is refused.
inline constexpr double kMissionHoldOff_s = 5.0;

struct InputCounters {
  std::int64_t invalid = 0;              // failed to decode, or to pass the checks
  std::int64_t before_mission = 0;       // arrived before any mission was known
  std::int64_t frame_drops = 0;          // sensor frames pushed out of a full inbox
  std::int64_t late_vehicle_states = 0;  // older than the newest (reordered): dropped
  std::int64_t vehicle_restarts = 0;     // the vehicle's clock went back: the mission began again
  std::int64_t oversized = 0;            // over their budget, refused unread (also invalid)
  std::int64_t input_failures = 0;       // filing threw (out of memory): dropped (also invalid)
  std::int64_t implausible_vehicle_states = 0;  // refused: the mode or clock made no sense
  std::int64_t missions_held_off = 0;           // a valid new mission within the hold-off: refused
  std::int64_t missions_installed = 0;          // new mission contents taken (restarts not counted)
  std::string last_invalid;                     // channel and reason of the latest invalid message
  std::string last_restart;                     // the latest restart's times, for the log
  std::string last_implausible;  // why the latest implausible vehicle state was refused
  std::string last_install;      // "'name' as generation N", for the log
};

class DaemonInputs {
 public:
  explicit DaemonInputs(ChannelNames channels, std::size_t frame_capacity = 64,
                        double mission_hold_off_s = kMissionHoldOff_s);

  // lcm-io thread. Messages on other channels are not aloftd's and are ignored. Never throws.
  void file(const std::string& channel, const void* data, int size, double now_s) noexcept;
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
  void file_checked(const std::string& channel, const void* data, int size, double now_s);
  // The restart candidate `state` (the clock went back): held, taken or refused.
  void restart_candidate(const LoadedMission& mission, const bridge::VehicleState& state,
                         double now_s);
  void accept_vehicle(const bridge::VehicleState& state, double now_s);
  void install(Mission mission, double now_s);
  void invalid(const std::string& channel, const std::string& reason);
  void oversized(const std::string& channel, const std::string& reason);
  void implausible(const std::string& reason);

  // A run that went back in time and may be a restart, until confirmed (lcm-io thread only).
  struct Candidate {
    double first_s = 0.0;           // vehicle time of its first state
    double first_received_s = 0.0;  // its arrival, on the daemon's clock
    TimedVehicleState last;
    int states = 0;
  };

  const ChannelNames channels_;
  const double mission_hold_off_s_;
  Latest<LoadedMission> mission_;
  Latest<TimedVehicleState> vehicle_;
  Inbox<SensorFrame> frames_;
  bool mission_fixed_ = false;
  std::vector<std::uint8_t> mission_bytes_;  // the current mission's encoding, utime zeroed
  double mission_installed_s_ = 0.0;         // when mission_bytes_ was installed
  std::optional<Candidate> candidate_;

  mutable std::mutex mutex_;  // guards what follows
  std::vector<bool> classified_;
  bool finished_ = false;
  InputCounters counters_;
};

}  // namespace aloft::daemon
