#include "mavlink_live.hpp"

#include "live_world.hpp"
#include "px4_emulation.hpp"

#include "frame.hpp"
#include "link.hpp"
#include "link_reading.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"

#include <cstdint>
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
  for (std::size_t kind = 0; kind < kSetpointRefusalKinds; ++kind) {
    const long refused = after.setpoints_refused[kind] - before.setpoints_refused[kind];
    if (refused == 0) continue;
    text << (text.tellp() > 0 ? ", " : "") << refused << ' '
         << describe(static_cast<SetpointRefusal>(kind));
  }
  return text.str();
}

// The vehicle's end of the link: reads frames into the emulation and sends what it asks, as the
// emulation's system and component, counting both ways. Borrows the emulation.
class MavlinkVehicle {
 public:
  MavlinkVehicle(std::unique_ptr<mav::Link> link, std::optional<bus::BusKey> key, Px4Emulation& px4,
                 std::ostream& err)
      : link_(std::move(link)),
        parser_(key),
        writer_(
            px4.options().system_id, px4.options().component_id,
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
      const mav::ReadOutcome outcome = mav::read_once(
          *link_, parser_, buffer_, bus::system_signature_timestamp(),
          [&](const mav::ReceivedFrame& frame) {
            if (!heard_) {
              err_ << "aloft-sim: heard MAVLink system " << int{frame.header.system_id} << '/'
                   << int{frame.header.component_id} << " at " << now_s << " s\n";
              heard_ = true;
            }
            px4_.receive(frame.header, frame.message, now_s);
            return true;  // any frame taken may be the offboard computer's
          });
      if (outcome == mav::ReadOutcome::link_failed) {
        err_ << "aloft-sim: the MAVLink link failed at " << now_s << " s: " << link_->error()
             << '\n';
        failed_ = true;
        break;
      }
      if (link_->transient_errors() != transient_errors_seen_) {
        err_ << "aloft-sim: MAVLink link at " << now_s << " s: " << link_->error() << '\n';
        transient_errors_seen_ = link_->transient_errors();
      }
      if (outcome == mav::ReadOutcome::nothing) break;
    }
    send_outgoing();
  }

  void send_outgoing() {
    for (const mav::Message& message : px4_.take_outgoing()) {
      const std::vector<std::uint8_t> frame =
          writer_.write(message, bus::system_signature_timestamp());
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
    const mav::ParserCounts& parsed = parser_.counts();
    const Px4EmulationCounts& emulated = px4_.counts();
    out << "MAVLink summary: " << parsed.frames_taken << " frames taken, " << frames_sent_
        << " sent, " << send_failures_ << " not sent; refused: " << describe_all(parsed)
        << "; setpoints " << emulated.setpoints_taken << " taken, "
        << emulated.setpoints_refused_total() << " refused";
    for (std::size_t kind = 0; kind < kSetpointRefusalKinds; ++kind)
      out << (kind == 0 ? " (" : ", ") << emulated.setpoints_refused[kind] << ' '
          << describe(static_cast<SetpointRefusal>(kind));
    static constexpr const char* kResults[] = {"accepted", "temporarily rejected", "denied",
                                               "unsupported", "failed"};
    out << "); commands acked:";
    for (std::size_t result = 0; result < emulated.commands_acked.size(); ++result)
      out << (result == 0 ? " " : ", ") << emulated.commands_acked[result] << ' '
          << kResults[result];
    out << "; " << emulated.commands_elsewhere
        << " for another system or component, not answered; offboard lost "
        << emulated.offboard_losses << " time(s)";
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

void log_events(Px4Emulation& px4, std::ostream& err) {
  for (const Px4Event& event : px4.take_events())
    err << "aloft-sim: " << event.text << " at " << event.time_s << " s\n";
}

}  // namespace

int run_mavlink_live(const LiveOptions& live, const MavlinkOptions& options, std::ostream& out,
                     std::ostream& err) {
  LiveWorldOpening world_opening = LiveWorld::open(live, err);
  if (!world_opening.world) return world_opening.exit_status;
  mav::LinkOpening link_opening = mav::open_link(options.link);
  if (!link_opening.link) {
    err << "aloft-sim: --mavlink: cannot open " << link_opening.error << '\n';
    return 1;
  }
  LiveWorld& world = *world_opening.world;
  Simulator& sim = world.sim();
  CommandInbox& commands = world.commands();
  WorldPublisher& publisher = world.publisher();
  Px4EmulationOptions px4_options;
  px4_options.offboard_loss_timeout_s = options.offboard_loss_timeout_s;
  px4_options.payload_timeout_s = live.command_timeout_s;
  px4_options.system_id = options.system_id;
  Px4Emulation px4(world.mission(), px4_options);
  MavlinkVehicle vehicle(std::move(link_opening.link), options.key, px4, err);

  err << "aloft-sim: flying '" << world.mission().name << "' at " << live.rate
      << "x real time, the vehicle as PX4 (system " << int{options.system_id} << ") on MAVLink "
      << vehicle.link_description()
      << (options.key ? " (signed)" : " (no --mavlink-key: unsigned, any frame taken)")
      << ", the world on LCM '" << live.lcm_url << "'"
      << (world.bus().signing() ? ", signed" : " (no --bus-key: an open bus)") << "\n";
  px4.report(sim);  // it boots: telemetry from time 0
  vehicle.send_outgoing();
  world.start("flying the mission, the vehicle on MAVLink");

  double now_s = sim.time_s();  // the time of the step about to be flown, for the frames read
  const PolledInput link_input{vehicle.poll_fd(), [&vehicle, &now_s] {
                                 vehicle.receive(now_s);
                                 return !vehicle.failed();
                               }};
  bool payload_was_fresh = false;
  double next_report_s = kMissionPeriod_s;
  int refused_by_sim = 0;
  bool served = true;

  while (!sim.ended() && !stop_requested()) {
    now_s = sim.time_s();
    commands.set_time(now_s);
    served = world.wait_for_step(&link_input);
    if (!served) break;
    if (commands.take_fresh() && commands.latest())
      px4.take_payload_command(*commands.latest(), now_s);
    const bool payload_fresh = px4.payload_fresh(now_s);
    // A stale intent: aloftd may have restarted, and its streams may begin again.
    if (payload_was_fresh && !payload_fresh) commands.lost();
    payload_was_fresh = payload_fresh;
    world.report_invalid_commands();

    const StepResult step = sim.step(kStep_s, px4.command_for_step(sim));
    if (sim.refused_commands() > refused_by_sim) {
      err << "aloft-sim: the simulator refused the command of a setpoint at " << now_s
          << " s: " << sim.last_refusal() << '\n';
      refused_by_sim = sim.refused_commands();
    }
    px4.report(sim);
    vehicle.send_outgoing();
    log_events(px4, err);
    publisher.publish_step(step);
    if (sim.time_s() >= next_report_s - kPeriodTolerance_s) {
      vehicle.report_refusals(sim.time_s());
      next_report_s += kMissionPeriod_s;
    }
  }
  publisher.publish_score();
  vehicle.report_refusals(sim.time_s());
  log_events(px4, err);

  err << "aloft-sim: ";
  publisher.describe_end(err);
  err << "\naloft-sim: ";
  vehicle.describe_summary(err);
  err << '\n';
  write_summary_json(publisher.summary(), out);
  return vehicle.failed() || !served ? 1 : 0;
}

}  // namespace aloft::sim_tool
