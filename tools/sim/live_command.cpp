#include "live_command.hpp"

#include "live_world.hpp"

#include "bridge/sim_messages.hpp"
#include "signed_bus.hpp"

#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <exception>
#include <limits>
#include <optional>

namespace aloft::sim_tool {
namespace {

// The sim's own hover (on command loss) takes an id aloftd never sends, so that aloftd's next
// command, even one the sim saw before the loss, is new to the Simulator and taken up again.
constexpr std::uint64_t kOwnHoverSequence = std::numeric_limits<std::uint64_t>::max();

bridge::VehicleMode mode_of(const Simulator& sim, bool commanded) {
  if (sim.episode_end() == EpisodeEnd::finished) return bridge::VehicleMode::finished;
  if (!commanded) return bridge::VehicleMode::idle;
  if (sim.active_command().action == Action::classify) return bridge::VehicleMode::classifying;
  return sim.remaining_waypoints().empty() ? bridge::VehicleMode::hovering
                                           : bridge::VehicleMode::flying;
}

}  // namespace

int run_live(const LiveOptions& options, std::ostream& out, std::ostream& err) {
  std::optional<Scenario> scenario = load_live_scenario(options.scenario, err);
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
  stop_on_signals();
  WorldPublisher world(bus, *sim, commands, err);

  err << "aloft-sim: flying '" << mission.name << "' at " << options.rate << "x real time on LCM '"
      << options.lcm_url << "'"
      << (bus.signing() ? ", signed" : " (no --bus-key: an open bus, any command obeyed)") << "\n";
  world.publish_mission();
  sd_notify(0, "READY=1\nSTATUS=flying the mission");  // a no-op outside systemd

  StepSchedule schedule(options.rate);
  double last_command_s = -std::numeric_limits<double>::infinity();
  bool commanded = false, hovering_on_loss = false;
  Command own_hover;
  own_hover.sequence = kOwnHoverSequence;
  own_hover.action = Action::hover;
  long last_invalid_reported = 0;

  while (!sim->ended() && !stop_requested()) {
    // Serve the bus until this step is due.
    commands.set_time(sim->time_s());
    while (!schedule.due() && !stop_requested()) lcm.handleTimeout(schedule.wait_ms());
    schedule.advance();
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

    bridge::VehicleState state;
    state.time_s = sim->time_s();
    state.position = sim->vehicle_position();
    state.velocity = sim->vehicle_velocity();
    state.camera_heading_rad = sim->camera().heading_rad();
    state.mode = mode_of(*sim, commanded);
    state.episode_over = sim->ended();
    const vehicle_state_t vehicle = bridge::to_message(state, utime_now());
    bus.publish(channels.vehicle_state, vehicle);
    world.publish_step(step);
  }
  world.publish_score();

  err << "aloft-sim: ";
  world.describe_end(err);
  err << '\n';
  write_summary_json(world.summary(), out);
  return 0;
}

}  // namespace aloft::sim_tool
