#include "live_command.hpp"

#include "live_world.hpp"

#include "bridge/sim_messages.hpp"

#include <cstdint>
#include <limits>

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
  LiveWorldOpening opening = LiveWorld::open(options, err);
  if (!opening.world) return opening.exit_status;
  LiveWorld& live = *opening.world;
  Simulator& sim = live.sim();
  CommandInbox& commands = live.commands();
  WorldPublisher& publisher = live.publisher();
  const ChannelNames channels;

  err << "aloft-sim: flying '" << live.mission().name << "' at " << options.rate
      << "x real time on LCM '" << options.lcm_url << "'"
      << (live.bus().signing() ? ", signed" : " (no --bus-key: an open bus, any command obeyed)")
      << "\n";
  live.start("flying the mission");

  double last_command_s = -std::numeric_limits<double>::infinity();
  bool commanded = false, hovering_on_loss = false;
  Command own_hover;
  own_hover.sequence = kOwnHoverSequence;
  own_hover.action = Action::hover;

  bool served = true;
  while (!sim.ended() && !stop_requested()) {
    commands.set_time(sim.time_s());
    served = live.wait_for_step();
    if (!served) break;
    if (commands.take_fresh()) {
      last_command_s = sim.time_s();
      commanded = true;
      if (hovering_on_loss) err << "aloft-sim: commands again at " << sim.time_s() << " s\n";
      hovering_on_loss = false;
    } else if (commanded && !hovering_on_loss &&
               sim.time_s() - last_command_s >= options.command_timeout_s) {
      hovering_on_loss = true;
      commands.lost();
      own_hover.camera_heading_rad = sim.active_command().camera_heading_rad;
      err << "aloft-sim: no command for " << options.command_timeout_s << " s at " << sim.time_s()
          << " s: hovering\n";
    }
    live.report_invalid_commands();
    const Command& command =
        hovering_on_loss || !commands.latest() ? own_hover : *commands.latest();
    const StepResult step = sim.step(kStep_s, command);

    bridge::VehicleState state;
    state.time_s = sim.time_s();
    state.position = sim.vehicle_position();
    state.velocity = sim.vehicle_velocity();
    state.camera_heading_rad = sim.camera().heading_rad();
    state.mode = mode_of(sim, commanded);
    state.episode_over = sim.ended();
    const vehicle_state_t vehicle = bridge::to_message(state, utime_now());
    live.bus().publish(channels.vehicle_state, vehicle);
    publisher.publish_step(step);
  }
  publisher.publish_score();

  err << "aloft-sim: ";
  publisher.describe_end(err);
  err << '\n';
  write_summary_json(publisher.summary(), out);
  return served ? 0 : 1;
}

}  // namespace aloft::sim_tool
