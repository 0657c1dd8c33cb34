#include "live_command.hpp"

#include "aloft/config/config.hpp"
#include "aloft/sim/scripted_pilot.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/command_intake.hpp"
#include "bridge/command_message.hpp"
#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"
#include "signed_bus.hpp"

#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <exception>
#include <limits>
#include <optional>
#include <vector>

namespace aloft::sim_tool {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

// The sim's own hover (on command loss) takes an id aloftd never sends, so that aloftd's next
// command, even one the sim saw before the loss, is new to the Simulator and taken up again.
constexpr std::uint64_t kOwnHoverSequence = std::numeric_limits<std::uint64_t>::max();
constexpr double kStep_s = 0.05;          // the simulator's step, as in the bench
constexpr double kMissionPeriod_s = 1.0;  // ALOFT_MISSION and ALOFT_SCORE, in sim time

std::int64_t utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::optional<Scenario> load(const std::string& source, std::ostream& err) {
  ScenarioLoadResult loaded = load_scenario_source(source);
  for (const ScenarioError& error : loaded.errors) err << error.to_string() << '\n';
  return std::move(loaded.scenario);
}

bridge::VehicleMode mode_of(const Simulator& sim, bool commanded) {
  if (sim.episode_end() == EpisodeEnd::finished) return bridge::VehicleMode::finished;
  if (!commanded) return bridge::VehicleMode::idle;
  if (sim.active_command().action == Action::classify) return bridge::VehicleMode::classifying;
  return sim.remaining_waypoints().empty() ? bridge::VehicleMode::hovering
                                           : bridge::VehicleMode::flying;
}

// Receives ALOFT_COMMAND on the LCM thread (this one) and keeps the latest command the intake
// (daemon/bridge/command_intake.hpp: budget, checks, flood and order rules) lets through.
class CommandInbox {
 public:
  explicit CommandInbox(const Mission& mission) : intake_(mission) {}

  // A payload SignedBus let through (its signature trailer cut off).
  void on_message(const std::string&, const std::uint8_t* data, std::size_t size) {
    if (std::optional<Command> command = intake_.file(data, static_cast<int>(size), now_s_)) {
      latest_ = std::move(*command);
      fresh_ = true;
    }
  }

  // The vehicle's clock, for the intake's rate rule.
  void set_time(double now_s) { now_s_ = now_s; }
  // The vehicle hovers on its own for want of commands: either of aloftd's streams may restart.
  void lost() { intake_.lost(); }

  // The latest command if one arrived since the last call.
  bool take_fresh() {
    const bool was = fresh_;
    fresh_ = false;
    return was;
  }
  const std::optional<Command>& latest() const { return latest_; }
  long invalid() const { return static_cast<long>(intake_.counters().refused()); }
  const std::string& last_error() const { return intake_.counters().last_refusal; }

 private:
  bridge::CommandIntake intake_;
  double now_s_ = 0.0;
  std::optional<Command> latest_;
  bool fresh_ = false;
};

}  // namespace

int run_live(const LiveOptions& options, std::ostream& out, std::ostream& err) {
  std::optional<Scenario> scenario = load(options.scenario, err);
  if (!scenario) return 2;
  const ChannelNames channels;
  lcm::LCM lcm(options.lcm_url);
  if (!lcm.good()) {
    err << "aloft-sim: cannot start LCM on '" << options.lcm_url << "'\n";
    return 1;
  }
  std::optional<Simulator> sim;
  try {
    sim.emplace(*scenario);
  } catch (const std::exception& error) {
    err << options.scenario << ": cannot simulate: " << error.what() << '\n';
    return 2;
  }
  const Mission& mission = sim->mission();
  bus::SignedBus bus(lcm, options.bus_key, options.bus_link_id);
  CommandInbox commands(mission);
  bus.subscribe(channels.command,
                [&commands](const std::string& channel, const std::uint8_t* data,
                            std::size_t size) { commands.on_message(channel, data, size); });
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);

  const auto publish_mission = [&] {
    const mission_t message = bridge::to_message(mission, utime_now());
    bus.publish(channels.mission, message);
  };
  const auto publish_score = [&] {
    // Refused: commands the bus delivered but that did not decode or check, and those the
    // simulator would not carry out.
    bridge::ScoreReport report{sim->time_s(), sim->score(), sim->classified_count(),
                               sim->episode_end() == EpisodeEnd::finished,
                               sim->refused_commands() + commands.invalid()};
    const score_t message = bridge::to_message(report, utime_now());
    bus.publish(channels.score, message);
  };
  err << "aloft-sim: flying '" << mission.name << "' at " << options.rate << "x real time on LCM '"
      << options.lcm_url << "'"
      << (bus.signing() ? ", signed" : " (no --bus-key: an open bus, any command obeyed)") << "\n";
  publish_mission();
  sd_notify(0, "READY=1\nSTATUS=flying the mission");  // a no-op outside systemd

  using Clock = std::chrono::steady_clock;
  const auto wall_step = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(kStep_s / options.rate));
  auto next_step = Clock::now() + wall_step;
  double last_command_s = -std::numeric_limits<double>::infinity();
  double next_mission_s = kMissionPeriod_s;
  bool commanded = false, hovering_on_loss = false;
  Command own_hover;
  own_hover.sequence = kOwnHoverSequence;
  own_hover.action = Action::hover;
  long last_invalid_reported = 0;
  bus::BusCounts drops_reported;
  std::vector<ClassificationEvent> classified;  // every classification so far, in order

  while (!sim->ended() && !g_stop.load()) {
    // Serve the bus until this step is due.
    commands.set_time(sim->time_s());
    for (auto now = Clock::now(); now < next_step && !g_stop.load(); now = Clock::now()) {
      const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(next_step - now);
      lcm.handleTimeout(static_cast<int>(std::max<long long>(1, wait_ms.count())));
    }
    next_step += wall_step;
    if (commands.take_fresh()) {
      last_command_s = sim->time_s();
      commanded = true;
      if (hovering_on_loss) err << "aloft-sim: commands again at " << sim->time_s() << " s\n";
      hovering_on_loss = false;
    } else if (commanded && !hovering_on_loss &&
               sim->time_s() - last_command_s >= options.command_timeout_s) {
      hovering_on_loss = true;
      commands.lost();
      own_hover.camera_heading_rad = sim->active_command().camera_heading_rad;
      err << "aloft-sim: no command for " << options.command_timeout_s << " s at " << sim->time_s()
          << " s: hovering\n";
    }
    if (commands.invalid() > last_invalid_reported) {
      err << "aloft-sim: refused " << commands.invalid() - last_invalid_reported
          << " invalid command(s), last: " << commands.last_error() << '\n';
      last_invalid_reported = commands.invalid();
    }
    const Command& command =
        hovering_on_loss || !commands.latest() ? own_hover : *commands.latest();
    const StepResult step = sim->step(kStep_s, command);

    const std::int64_t utime = utime_now();
    bridge::VehicleState state;
    state.time_s = sim->time_s();
    state.position = sim->vehicle_position();
    state.velocity = sim->vehicle_velocity();
    state.camera_heading_rad = sim->camera().heading_rad();
    state.mode = mode_of(*sim, commanded);
    state.episode_over = sim->ended();
    const vehicle_state_t vehicle = bridge::to_message(state, utime);
    bus.publish(channels.vehicle_state, vehicle);
    for (const SensorFrame& frame : step.frames) {
      const detections_t detections = bridge::to_message(frame, mission, utime);
      bus.publish(channels.detections, detections);
    }
    for (const ClassificationEvent& event : step.classifications) {
      const classification_t classification = bridge::to_message(event, mission, utime);
      bus.publish(channels.classification, classification);
      classified.push_back(event);
    }
    if (sim->time_s() >= next_mission_s) {
      // The mission, then every classification so far again: a daemon that starts (or restarts)
      // mid-flight learns the mission's progress within a period, not only what happens next.
      publish_mission();
      for (const ClassificationEvent& event : classified) {
        const classification_t again = bridge::to_message(event, mission, utime);
        bus.publish(channels.classification, again);
      }
      publish_score();
      next_mission_s += kMissionPeriod_s;
      // What the signed bus dropped, once a period at most, by channel.
      const bus::BusCounts counts = bus.counts();
      if (counts.total.dropped() > drops_reported.total.dropped()) {
        err << "aloft-sim: dropped from the bus by " << sim->time_s()
            << " s: " << bus::describe_drops(drops_reported, counts) << '\n';
        drops_reported = counts;
      }
    }
  }
  publish_score();

  EpisodeSummary summary;
  summary.score = sim->score();
  summary.sim_time_s = sim->time_s();
  summary.refused_commands = sim->refused_commands() + commands.invalid();
  summary.classified = sim->classified_count();
  summary.finished = sim->episode_end() == EpisodeEnd::finished;
  err << "aloft-sim: " << (sim->ended() ? "episode over" : "stopped") << " at " << sim->time_s()
      << " s" << (summary.finished ? ", finished" : "") << "; " << commands.invalid()
      << " invalid command(s)";
  if (bus.signing()) {
    const bus::ChannelCounts dropped = bus.counts().total;
    err << "; dropped from the bus: " << dropped.unsigned_messages << " unsigned, "
        << dropped.bad_signature << " wrongly signed, " << dropped.replayed << " replayed";
  }
  err << '\n';
  write_summary_json(summary, out);
  return 0;
}

}  // namespace aloft::sim_tool
