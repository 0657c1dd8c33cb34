// The parts aloft-sim's two live modes share: the vehicle on LCM (live_command.cpp) and the
// vehicle on MAVLink (mavlink_live.cpp) both fly the Simulator in scaled real time, take
// ALOFT_COMMAND through the command intake, and play the world on LCM: ALOFT_MISSION,
// ALOFT_DETECTIONS, ALOFT_CLASSIFICATION and ALOFT_SCORE, and the episode's summary at the end.
// The SignedBus and the Simulator are the live loop's, borrowed; one thread (the loop's).
#pragma once

#include "aloft/sim/command.hpp"
#include "aloft/sim/scripted_pilot.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"
#include "bridge/command_intake.hpp"
#include "signed_bus.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aloft::sim_tool {

inline constexpr double kStep_s = 0.05;          // the simulator's step, as in the bench
inline constexpr double kMissionPeriod_s = 1.0;  // ALOFT_MISSION and ALOFT_SCORE, in sim time

// SIGINT and SIGTERM end a live run early (its score is printed all the same).
void stop_on_signals();
bool stop_requested();

std::int64_t utime_now();

// The scenario FILE or random:SEED names; its errors go to `err`.
std::optional<Scenario> load_live_scenario(const std::string& source, std::ostream& err);

// Receives ALOFT_COMMAND on the LCM thread (the loop's) and keeps the latest command the intake
// (daemon/bridge/command_intake.hpp: budget, checks, flood and order rules) lets through.
class CommandInbox {
 public:
  explicit CommandInbox(const Mission& mission) : intake_(mission) {}

  // A payload SignedBus let through (its signature trailer cut off).
  void on_message(const std::string&, const std::uint8_t* data, std::size_t size);

  // The vehicle's clock, for the intake's rate rule.
  void set_time(double now_s) { now_s_ = now_s; }
  // The vehicle gave up on the commands (it hovers, or the payload's intent went stale): either
  // of aloftd's streams may restart.
  void lost() { intake_.lost(); }

  // Whether a command arrived since the last call.
  bool take_fresh();
  const std::optional<Command>& latest() const { return latest_; }
  long invalid() const { return static_cast<long>(intake_.counters().refused()); }
  const std::string& last_error() const { return intake_.counters().last_refusal; }

 private:
  bridge::CommandIntake intake_;
  double now_s_ = 0.0;
  std::optional<Command> latest_;
  bool fresh_ = false;
};

// When each step is due on the steady clock, at `rate` sim seconds per wall second: an absolute
// schedule, so a late step does not delay the ones after it.
class StepSchedule {
 public:
  using Clock = std::chrono::steady_clock;
  explicit StepSchedule(double rate);

  bool due() const { return Clock::now() >= next_; }
  // Milliseconds until the step is due, at least 1 (for poll(2) and LCM's handleTimeout).
  int wait_ms() const;
  void advance() { next_ += period_; }

 private:
  Clock::duration period_;
  Clock::time_point next_;
};

// The world as the live modes publish it on the bus.
class WorldPublisher {
 public:
  WorldPublisher(bus::SignedBus& bus, const Simulator& sim, const CommandInbox& commands,
                 std::ostream& err);

  void publish_mission();
  // After a step: its sensor frames and classifications; once a mission period the mission,
  // every classification so far, the score, and on `err` what the signed bus dropped.
  void publish_step(const StepResult& step);
  void publish_score();

  // Refused: commands the bus delivered that did not decode or check, and those the Simulator
  // would not carry out.
  long refused_commands() const;
  EpisodeSummary summary() const;
  // The end's line on `err` (without its newline): "episode over at 300 s, finished; 2 invalid
  // command(s)", and with a key what the bus dropped.
  void describe_end(std::ostream& err) const;

 private:
  bus::SignedBus& bus_;
  const Simulator& sim_;
  const CommandInbox& commands_;
  std::ostream& err_;
  const ChannelNames channels_;
  double next_mission_s_ = kMissionPeriod_s;
  bus::BusCounts drops_reported_;
  std::vector<ClassificationEvent> classified_;  // every classification so far, in order
};

}  // namespace aloft::sim_tool
