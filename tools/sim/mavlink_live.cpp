#include "mavlink_live.hpp"

#include "live_world.hpp"
#include "px4_emulation.hpp"

#include "frame.hpp"
#include "link.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"

#include <poll.h>
#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace aloft::sim_tool {
namespace {

namespace mav = aloft::mavlink;

constexpr std::uint8_t kSigningLinkId = 1;
// Datagrams read per wake at most, so that a flood of them cannot hold the step back.
constexpr int kMaxDatagramsPerWake = 64;
constexpr std::size_t kReceiveBuffer_bytes = 65536;  // a whole UDP datagram

std::uint64_t signature_now() { return bus::timestamp_of_unix_us(utime_now()); }

// What the parser refused between two counts, by reason, zeros left out: "40 garbage bytes,
// 1 bad checksum".
std::string describe_refusals(const mav::ParserCounts& before, const mav::ParserCounts& after) {
  std::ostringstream text;
  for (const mav::ParserCountField& field : mav::kParserCountFields) {
    const long added = after.*field.count - before.*field.count;
    if (field.count == &mav::ParserCounts::frames_taken || added == 0) continue;
    text << (text.tellp() > 0 ? ", " : "") << added << ' ' << field.label;
  }
  return text.str();
}

std::string describe_setpoint_refusals(const Px4EmulationCounts& before,
                                       const Px4EmulationCounts& after) {
  std::ostringstream text;
  for (std::size_t k = 0; k < kSetpointRefusalKinds; ++k) {
    const long n = after.setpoints_refused[k] - before.setpoints_refused[k];
    if (n == 0) continue;
    text << (text.tellp() > 0 ? ", " : "") << n << ' ' << describe(static_cast<SetpointRefusal>(k));
  }
  return text.str();
}

// The vehicle's end of the link: reads frames into the emulation and sends what it asks, counting
// both ways. Borrows the emulation.
class MavlinkVehicle {
 public:
  MavlinkVehicle(std::unique_ptr<mav::Link> link, std::optional<bus::BusKey> key, Px4Emulation& px4,
                 std::ostream& err)
      : link_(std::move(link)),
        parser_(key),
        writer_(
            1, mav::kComponentAutopilot,
            key ? std::optional<mav::SigningIdentity>(mav::SigningIdentity{*key, kSigningLinkId})
                : std::nullopt),
        px4_(px4),
        err_(err),
        buffer_(kReceiveBuffer_bytes) {}

  int poll_fd() const { return link_->poll_fd(); }
  std::string link_description() const { return link_->describe(); }
  bool failed() const { return failed_; }

  // Reads what has come, each frame stamped now_s, and sends the answers at once.
  void receive(double now_s) {
    for (int k = 0; k < kMaxDatagramsPerWake && !failed_; ++k) {
      const long size = link_->receive(buffer_, 0);
      if (size < 0) {
        err_ << "aloft-sim: the MAVLink link failed at " << now_s << " s: " << link_->error()
             << '\n';
        failed_ = true;
        break;
      }
      if (link_->transient_errors() != transient_errors_seen_) {
        err_ << "aloft-sim: MAVLink link at " << now_s << " s: " << link_->error() << '\n';
        transient_errors_seen_ = link_->transient_errors();
      }
      if (size == 0) break;
      bool took = false;
      parser_.feed(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(size)),
                   signature_now(), [&](const mav::ReceivedFrame& frame) {
                     took = true;
                     if (!heard_) {
                       err_ << "aloft-sim: heard MAVLink system " << int{frame.header.system_id}
                            << '/' << int{frame.header.component_id} << " at " << now_s << " s\n";
                       heard_ = true;
                     }
                     px4_.receive(frame.header, frame.message, now_s);
                   });
      if (link_->datagrams()) parser_.end_datagram();  // a frame cut short cannot eat the next
      // Only a datagram with a frame the parser took may become the peer (udp: links).
      if (took) link_->confirm_last_sender();
    }
    send_outgoing();
  }

  void send_outgoing() {
    for (const mav::Message& message : px4_.take_outgoing()) {
      const std::vector<std::uint8_t> frame = writer_.write(message, signature_now());
      if (link_->send(frame)) {
        ++frames_sent_;
        if (sending_failed_) err_ << "aloft-sim: sending on MAVLink again\n";
        sending_failed_ = false;
      } else {
        ++send_failures_;
        // Once per outage: a udp: link cannot send before its peer is heard.
        if (!sending_failed_)
          err_ << "aloft-sim: cannot send on MAVLink: " << link_->error() << '\n';
        sending_failed_ = true;
      }
    }
  }

  // What was refused since the last report, if anything: one line.
  void report_refusals(double now_s) {
    const mav::ParserCounts& parsed = parser_.counts();
    const Px4EmulationCounts& emulated = px4_.counts();
    const std::string frames = describe_refusals(parsed_reported_, parsed);
    const std::string setpoints = describe_setpoint_refusals(emulated_reported_, emulated);
    const long elsewhere = emulated.commands_elsewhere - emulated_reported_.commands_elsewhere;
    if (frames.empty() && setpoints.empty() && elsewhere == 0) return;
    err_ << "aloft-sim: MAVLink refused by " << now_s << " s:";
    if (!frames.empty()) err_ << ' ' << frames << " (last: " << parser_.last_refusal() << ')';
    if (!setpoints.empty()) err_ << (frames.empty() ? " " : "; ") << "setpoints " << setpoints;
    if (elsewhere > 0)
      err_ << (frames.empty() && setpoints.empty() ? " " : "; ") << elsewhere
           << " command(s) for another system or component";
    err_ << '\n';
    parsed_reported_ = parsed;
    emulated_reported_ = emulated;
  }

  // The end's line: everything counted, zeros included.
  void describe_summary(std::ostream& out) const {
    const mav::ParserCounts& c = parser_.counts();
    const Px4EmulationCounts& e = px4_.counts();
    out << "MAVLink summary: " << c.frames_taken << " frames taken, " << frames_sent_ << " sent, "
        << send_failures_ << " not sent; refused: " << describe_all(c) << "; setpoints "
        << e.setpoints_taken << " taken, " << e.setpoints_refused_total() << " refused";
    for (std::size_t k = 0; k < kSetpointRefusalKinds; ++k)
      out << (k == 0 ? " (" : ", ") << e.setpoints_refused[k] << ' '
          << describe(static_cast<SetpointRefusal>(k));
    static constexpr const char* kResults[] = {"accepted", "temporarily rejected", "denied",
                                               "unsupported", "failed"};
    out << "); commands acked:";
    for (std::size_t r = 0; r < e.commands_acked.size(); ++r)
      out << (r == 0 ? " " : ", ") << e.commands_acked[r] << ' ' << kResults[r];
    out << "; " << e.commands_elsewhere
        << " for another system or component, not answered; offboard lost " << e.offboard_losses
        << " time(s)";
  }

 private:
  static std::string describe_all(const mav::ParserCounts& c) {
    std::ostringstream text;
    for (const mav::ParserCountField& field : mav::kParserCountFields) {
      if (field.count == &mav::ParserCounts::frames_taken) continue;
      text << (text.tellp() > 0 ? ", " : "") << c.*field.count << ' ' << field.label;
    }
    return text.str();
  }

  std::unique_ptr<mav::Link> link_;
  mav::FrameParser parser_;
  mav::FrameWriter writer_;
  Px4Emulation& px4_;
  std::ostream& err_;
  std::vector<std::uint8_t> buffer_;
  bool failed_ = false, heard_ = false, sending_failed_ = false;
  long frames_sent_ = 0, send_failures_ = 0;
  long transient_errors_seen_ = 0;
  mav::ParserCounts parsed_reported_;
  Px4EmulationCounts emulated_reported_;
};

// Serves LCM and the link until the step is due (or a stop is asked for); false when poll(2)
// itself fails, which ends the run.
bool serve_until_due(const StepSchedule& schedule, lcm::LCM& lcm, MavlinkVehicle& vehicle,
                     double now_s, std::ostream& err) {
  while (!schedule.due() && !stop_requested() && !vehicle.failed()) {
    pollfd fds[2] = {{lcm.getFileno(), POLLIN, 0}, {vehicle.poll_fd(), POLLIN, 0}};
    const int ready = poll(fds, 2, schedule.wait_ms());
    if (ready < 0) {
      if (errno == EINTR) continue;
      err << "aloft-sim: poll: " << std::strerror(errno) << '\n';
      return false;
    }
    if (fds[0].revents != 0) lcm.handleTimeout(0);
    if (fds[1].revents != 0) vehicle.receive(now_s);
  }
  return true;
}

void log_events(Px4Emulation& px4, std::ostream& err) {
  for (const Px4Event& event : px4.take_events())
    err << "aloft-sim: " << event.text << " at " << event.time_s << " s\n";
}

}  // namespace

int run_mavlink_live(const LiveOptions& live, const MavlinkOptions& options, std::ostream& out,
                     std::ostream& err) {
  std::optional<Scenario> scenario = load_live_scenario(live.scenario, err);
  if (!scenario) return 2;
  const ChannelNames channels;
  lcm::LCM lcm(live.lcm_url);
  if (!lcm.good()) {
    err << "aloft-sim: cannot start LCM on '" << live.lcm_url << "'\n";
    return 1;
  }
  std::optional<Simulator> sim;
  try {
    sim.emplace(*scenario);
  } catch (const std::exception& error) {
    err << live.scenario << ": cannot simulate: " << error.what() << '\n';
    return 2;
  }
  mav::LinkOpening opening = mav::open_link(options.link);
  if (!opening.link) {
    err << "aloft-sim: --mavlink: cannot open " << opening.error << '\n';
    return 1;
  }
  const Mission& mission = sim->mission();
  bus::SignedBus bus(lcm, live.bus_key, live.bus_link_id);
  CommandInbox commands(mission);
  bus.subscribe(channels.command,
                [&commands](const std::string& channel, const std::uint8_t* data,
                            std::size_t size) { commands.on_message(channel, data, size); });
  stop_on_signals();
  WorldPublisher world(bus, *sim, commands, err);
  Px4EmulationOptions px4_options;
  px4_options.offboard_loss_timeout_s = options.offboard_loss_timeout_s;
  px4_options.payload_timeout_s = live.command_timeout_s;
  Px4Emulation px4(mission, px4_options);
  MavlinkVehicle vehicle(std::move(opening.link), options.key, px4, err);

  err << "aloft-sim: flying '" << mission.name << "' at " << live.rate
      << "x real time, the vehicle as PX4 on MAVLink " << vehicle.link_description()
      << (options.key ? " (signed)" : " (no --mavlink-key: unsigned, any frame taken)")
      << ", the world on LCM '" << live.lcm_url << "'"
      << (bus.signing() ? ", signed" : " (no --bus-key: an open bus)") << "\n";
  world.publish_mission();
  px4.report(*sim);  // it boots: telemetry from time 0
  vehicle.send_outgoing();
  sd_notify(0, "READY=1\nSTATUS=flying the mission, the vehicle on MAVLink");

  StepSchedule schedule(live.rate);
  long last_invalid_reported = 0;
  bool payload_was_fresh = false;
  double next_report_s = kMissionPeriod_s;
  int refused_by_sim = 0;
  bool served = true;

  while (!sim->ended() && !stop_requested()) {
    const double now_s = sim->time_s();
    commands.set_time(now_s);
    served = serve_until_due(schedule, lcm, vehicle, now_s, err);
    if (!served || vehicle.failed()) break;
    schedule.advance();
    if (commands.take_fresh() && commands.latest())
      px4.take_payload_command(*commands.latest(), now_s);
    const bool payload_fresh = px4.payload_fresh(now_s);
    // A stale intent: aloftd may have restarted, and its streams may begin again.
    if (payload_was_fresh && !payload_fresh) commands.lost();
    payload_was_fresh = payload_fresh;
    if (commands.invalid() > last_invalid_reported) {
      err << "aloft-sim: refused " << commands.invalid() - last_invalid_reported
          << " invalid command(s), last: " << commands.last_error() << '\n';
      last_invalid_reported = commands.invalid();
    }

    const StepResult step = sim->step(kStep_s, px4.command_for_step(*sim));
    if (sim->refused_commands() > refused_by_sim) {
      err << "aloft-sim: the simulator refused the command of a setpoint at " << now_s
          << " s: " << sim->last_refusal() << '\n';
      refused_by_sim = sim->refused_commands();
    }
    px4.report(*sim);
    vehicle.send_outgoing();
    log_events(px4, err);
    world.publish_step(step);
    if (sim->time_s() >= next_report_s) {
      vehicle.report_refusals(sim->time_s());
      next_report_s += kMissionPeriod_s;
    }
  }
  world.publish_score();
  vehicle.report_refusals(sim->time_s());
  log_events(px4, err);

  err << "aloft-sim: ";
  world.describe_end(err);
  err << "\naloft-sim: ";
  vehicle.describe_summary(err);
  err << '\n';
  write_summary_json(world.summary(), out);
  return vehicle.failed() || !served ? 1 : 0;
}

}  // namespace aloft::sim_tool
