// The parts aloft-sim's two live modes share: the vehicle on LCM (live_command.cpp) and the
// vehicle on MAVLink (mavlink_live.cpp) both fly the Simulator in scaled real time on a step
// schedule (step_schedule.hpp), take ALOFT_COMMAND through the command intake, and play the world
// on LCM: ALOFT_MISSION, ALOFT_DETECTIONS, ALOFT_CLASSIFICATION and ALOFT_SCORE, and the
// episode's summary at the end. A LiveWorld owns all of it (LCM, the signed bus, the Simulator,
// the inbox, the schedule, the publisher); one thread, the live loop's.
#pragma once

#include "live_command.hpp"
#include "step_schedule.hpp"

#include "aloft/sim/command.hpp"
#include "aloft/sim/scripted_pilot.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"
#include "bridge/command_intake.hpp"
#include "signed_bus.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace aloft::sim_tool {

inline constexpr double kStep_s = 0.05;          // the simulator's step, as in the bench
inline constexpr double kMissionPeriod_s = 1.0;  // ALOFT_MISSION and ALOFT_SCORE, in sim time
// Sim time is a sum of steps, on a whole second only up to rounding: a period's work is due this
// much before it, so that it falls on the second's step and not on the one after.
inline constexpr double kPeriodTolerance_s = 1e-6;

// SIGINT and SIGTERM end a live run early (its score is printed all the same).
void stop_on_signals();
bool stop_requested();

std::int64_t utime_now();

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

// The world as the live modes publish it on the bus.
class WorldPublisher {
 public:
  WorldPublisher(bus::SignedBus& bus, const Simulator& sim, const CommandInbox& commands,
                 const StepSchedule& schedule, std::ostream& err);

  void publish_mission();
  // After a step: its sensor frames and classifications; once a mission period the mission,
  // every classification so far, the score, and on `err` what the signed bus dropped and (once a
  // wall second at most) the stalls that restarted the schedule.
  void publish_step(const StepResult& step);
  void publish_score();

  // Refused: commands the bus delivered that did not decode or check, and those the Simulator
  // would not carry out.
  long refused_commands() const;
  EpisodeSummary summary() const;
  // The end's line on `err` (without its newline): "episode over at 300 s, finished; 2 invalid
  // command(s)", with a key what the bus dropped, and the stalls if any.
  void describe_end(std::ostream& err) const;

 private:
  bus::SignedBus& bus_;
  const Simulator& sim_;
  const CommandInbox& commands_;
  const StepSchedule& schedule_;
  std::ostream& err_;
  const ChannelNames channels_;
  double next_mission_s_ = kMissionPeriod_s;
  bus::BusCounts drops_reported_;
  long restarts_reported_ = 0;
  StepSchedule::Clock::duration not_flown_reported_ = StepSchedule::Clock::duration::zero();
  StepSchedule::Clock::time_point next_stall_report_;  // on the steady clock
  std::vector<ClassificationEvent> classified_;        // every classification so far, in order
};

// An input the live loop serves beside LCM: a file descriptor to poll, and what reads it when it
// is readable (without blocking), false when the input failed (the serving then stops).
struct PolledInput {
  int fd = -1;
  std::function<bool()> read;
};

class LiveWorld;

struct LiveWorldOpening {
  std::unique_ptr<LiveWorld> world;  // null when it could not be set up, then:
  int exit_status = 0;  // 2: the scenario does not load or simulate; 1: LCM does not start
};

class LiveWorld {
 public:
  // The scenario of `options` loaded into a Simulator, LCM started on its URL with the signed
  // bus (its key, its link id) over it, ALOFT_COMMAND subscribed into the inbox, SIGINT and
  // SIGTERM caught (stop_requested()); or nothing, what went wrong said on `err`.
  static LiveWorldOpening open(const LiveOptions& options, std::ostream& err);
  LiveWorld(const LiveWorld&) = delete;
  LiveWorld& operator=(const LiveWorld&) = delete;

  Simulator& sim() { return sim_; }
  const Mission& mission() const { return sim_.mission(); }
  bus::SignedBus& bus() { return bus_; }
  CommandInbox& commands() { return commands_; }
  WorldPublisher& publisher() { return publisher_; }

  // Publishes the mission, tells systemd it is ready (`status`: its STATUS= text; a no-op outside
  // systemd) and starts the schedule: the first step is due a period from now.
  void start(const std::string& status);
  // Serves LCM, and `other` when given, until the next step is due (or a stop is asked for), then
  // polls both once more without waiting and reads what has come, so that whatever queued, even
  // while a stall made the step late, is read before the step is flown; then the schedule moves
  // on. Each wake reads at most kMaxLcmMessagesPerWake LCM messages, so that a flood cannot hold
  // the step back. False when poll(2) fails (said on `err`), or `other` failed.
  bool wait_for_step(const PolledInput* other = nullptr);
  // One "refused N invalid command(s), last: ..." line on `err` for commands refused since the
  // last call, if any.
  void report_invalid_commands();

  static constexpr int kMaxLcmMessagesPerWake = 64;

 private:
  LiveWorld(const LiveOptions& options, Scenario scenario, std::ostream& err);
  void read_lcm();

  lcm::LCM lcm_;
  Simulator sim_;
  bus::SignedBus bus_;
  CommandInbox commands_;
  double rate_;            // sim seconds per wall second
  StepSchedule schedule_;  // started again by start()
  WorldPublisher publisher_;
  std::ostream& err_;
  long invalid_reported_ = 0;
};

}  // namespace aloft::sim_tool
