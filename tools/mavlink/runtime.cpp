#include "runtime.hpp"

#include "aloft/config/config.hpp"
#include "aloft/mavlink_status_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "bridge/command_intake.hpp"
#include "bridge/sim_messages.hpp"
#include "bus_start.hpp"
#include "frame.hpp"
#include "link.hpp"
#include "link_reading.hpp"
#include "local_frame.hpp"
#include "mission_intake.hpp"
#include "offboard_handshake.hpp"
#include "setpoint_follower.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"
#include "telemetry.hpp"

#include <poll.h>
#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <thread>
#include <type_traits>
#include <utility>
#include <variant>

namespace aloft::mavlink_bridge {
namespace {

std::atomic<int> g_stop_signals{0};
std::atomic<bool> g_offboard_asked{false};
extern "C" void on_stop_signal(int) { g_stop_signals.fetch_add(1); }
extern "C" void on_offboard_signal(int) { g_offboard_asked.store(true); }

using Steady = std::chrono::steady_clock;

constexpr double kStatusPeriod_s = 1.0;
constexpr double kHomeRequestPeriod_s = 1.0;
constexpr double kRefusalReportPeriod_s = 1.0;
// The longest the loop sleeps in poll (wall time), so that timers, signals and the watchdog are
// served even when nothing arrives.
constexpr int kMaxPollWait_ms = 20;
// A later HOME_POSITION this far from the first is reported (the mapping keeps the first).
constexpr double kHomeMovedReport_m = 1.0;
// How long SIGTERM waits for the hand-back's answer, wall seconds, at most.
constexpr double kExitWait_s = 10.0;

std::int64_t utime_now() { return bus::system_unix_us(); }

// steady_clock scaled by the time scale, from the bridge's start.
class BridgeClock {
 public:
  explicit BridgeClock(double scale) : start_(Steady::now()), scale_(scale) {}
  double now_s() const {
    return scale_ * std::chrono::duration<double>(Steady::now() - start_).count();
  }
  double wall_s_of(double bridge_s) const { return bridge_s / scale_; }
  double scale() const { return scale_; }

 private:
  Steady::time_point start_;
  double scale_;
};

// A count that is reported at most once a period, with how many came since the last report.
struct RefusalReport {
  std::int64_t reported = 0;
  bool due(std::int64_t count) const { return count > reported; }
};

class Runtime {
 public:
  Runtime(const BridgeOptions& options, std::shared_ptr<spdlog::logger> log, lcm::LCM& lcm,
          bus::SignedBus& bus, mavlink::Link& link)
      : config_(options.config),
        log_(std::move(log)),
        lcm_(lcm),
        bus_(bus),
        link_(link),
        clock_(options.time_scale),
        writer_(static_cast<std::uint8_t>(config_.mavlink.system_id),
                static_cast<std::uint8_t>(config_.mavlink.component_id),
                options.mavlink_key
                    ? std::optional<mavlink::SigningIdentity>(
                          mavlink::SigningIdentity{*options.mavlink_key, kMavlinkSigningLinkId})
                    : std::nullopt),
        parser_(options.mavlink_key),
        handshake_(handshake_settings(config_)) {
    bus_.subscribe(channels_.mission, [this](const std::string&, const std::uint8_t* data,
                                             std::size_t size) { on_mission(data, size); });
    bus_.subscribe(channels_.command, [this](const std::string&, const std::uint8_t* data,
                                             std::size_t size) { on_command(data, size); });
  }

  // Serves both sides until stopped; the exit status.
  int run() {
    std::uint64_t watchdog_us = 0;
    const bool watchdog = sd_watchdog_enabled(0, &watchdog_us) > 0;
    const double watchdog_period_s = static_cast<double>(watchdog_us) * 1e-6 / 4.0;
    double next_watchdog_wall_s = 0.0;
    sd_notify(0, "READY=1\nSTATUS=bridging");
    double exit_deadline_wall_s = std::numeric_limits<double>::infinity();
    bool stopping = false;
    while (true) {
      const double now = clock_.now_s();
      const double wall = clock_.wall_s_of(now);
      if (!stopping && g_stop_signals.load() > 0) {
        stopping = true;
        exit_deadline_wall_s = wall + kExitWait_s;
        begin_exit(now);
      }
      if (stopping && (!handshake_.request_pending() || g_stop_signals.load() > 1 ||
                       wall >= exit_deadline_wall_s)) {
        break;
      }
      if (g_offboard_asked.exchange(false)) write_log(handshake_.ask_for_offboard());
      tick(now);
      if (watchdog && wall >= next_watchdog_wall_s) {
        sd_notify(0, "WATCHDOG=1");
        next_watchdog_wall_s = wall + watchdog_period_s;
      }
      if (!serve_inputs(wait_ms(now))) return 1;
    }
    sd_notify(0, "STOPPING=1");
    publish_status(clock_.now_s());
    log_->info("aloft-mavlink stopped: {} setpoint(s) and {} frame(s) sent, {} frame(s) taken",
               setpoints_sent_, frames_sent_, parser_.counts().frames_taken);
    return 0;
  }

 private:
  // ---- the loop ----

  // Wall milliseconds until the next thing due, within [0, kMaxPollWait_ms].
  int wait_ms(double now) const {
    double next = std::min({next_setpoint_s_, next_heartbeat_s_, next_status_s_});
    if (handshake_.streaming() || handshake_.request_pending()) next = std::min(next, now + 0.05);
    const double wall_ms = 1000.0 * clock_.wall_s_of(std::max(0.0, next - now));
    return static_cast<int>(std::clamp(std::ceil(wall_ms), 0.0, double{kMaxPollWait_ms}));
  }

  // Polls LCM and the link for up to timeout_ms and handles what came. False when the link
  // failed for good.
  bool serve_inputs(int timeout_ms) {
    std::array<pollfd, 2> fds{};
    fds[0] = {lcm_.getFileno(), POLLIN, 0};
    fds[1] = {link_.poll_fd(), POLLIN, 0};
    const int ready = poll(fds.data(), fds.size(), timeout_ms);
    if (ready <= 0) return true;  // nothing, or a signal: the loop looks again
    if (fds[0].revents & POLLIN) lcm_.handleTimeout(0);
    if (fds[1].revents & POLLIN) return read_link();
    if (fds[1].revents & (POLLERR | POLLHUP)) {
      // A tty that hung up says so in receive(); a socket's error that receive() leaves pending
      // would wake poll at once for ever: the next look waits a little.
      if (!read_link()) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(kMaxPollWait_ms));
    }
    return true;
  }

  // Everything the link has now, datagram by datagram (or what a tty holds).
  bool read_link() {
    for (int reads = 0; reads < 64; ++reads) {
      const double now = clock_.now_s();
      bool from_the_autopilot = false;
      const mavlink::ReadOutcome outcome =
          mavlink::read_once(link_, parser_, buffer_, bus::timestamp_of_unix_us(utime_now()),
                             [this, now, &from_the_autopilot](const mavlink::ReceivedFrame& frame) {
                               on_frame(now, frame);
                               // Only the autopilot's ids make the sender the peer: another
                               // system's frames from elsewhere cannot turn the link.
                               const bool autopilot = from_target(frame.header);
                               from_the_autopilot = from_the_autopilot || autopilot;
                               return autopilot;
                             });
      if (outcome == mavlink::ReadOutcome::link_failed) {
        log_->critical("the MAVLink link failed: {}", link_.error());
        return false;
      }
      if (outcome == mavlink::ReadOutcome::nothing) {
        report_transient_errors();
        return true;
      }
      if (from_the_autopilot && !peer_logged_) {
        log_->info("MAVLink link: {}", link_.describe());
        peer_logged_ = true;
      }
    }
    return true;
  }

  // A socket error that did not end the link (an ICMP error queued on it, a datagram cut short):
  // said once per new count, with the link's words for the last.
  void report_transient_errors() {
    const long errors = link_.transient_errors();
    if (errors == transient_errors_reported_) return;
    log_->warn("MAVLink link: {} transient error(s) so far, last: {}", errors, link_.error());
    transient_errors_reported_ = errors;
  }

  void tick(double now) {
    if (follower_) note(follower_->check_commands(now), now);
    const BridgeView view = view_at(now);
    handle(handshake_.tick(now, view));
    if (handshake_.streaming() && now >= next_setpoint_s_) {
      send_setpoint(now);
      const double period_s = 1.0 / config_.vehicle.setpoint_rate_hz;
      next_setpoint_s_ += period_s;
      if (next_setpoint_s_ <= now) next_setpoint_s_ = now + period_s;  // fell behind: start anew
    } else if (!handshake_.streaming()) {
      next_setpoint_s_ = now;
    }
    if (now >= next_heartbeat_s_) {
      send_heartbeat();
      next_heartbeat_s_ = now + 1.0 / config_.mavlink.heartbeat_rate_hz;
    }
    if (config_.frame.origin == FrameOrigin::home && !telemetry_.home() &&
        handshake_.vehicle_heard() && now >= next_home_request_s_) {
      send(home_position_request(target_system(), target_component()));
      next_home_request_s_ = now + kHomeRequestPeriod_s;
    }
    if (now >= next_status_s_) {
      publish_status(now);
      next_status_s_ = now + kStatusPeriod_s;
    }
    if (now >= next_refusal_report_s_) {
      report_refusals();
      next_refusal_report_s_ = now + kRefusalReportPeriod_s;
    }
  }

  void begin_exit(double now) {
    if (config_.vehicle.handback_on_exit) {
      handle(handshake_.hand_back_for_exit(now));
    } else {
      log_->info("stopping: the setpoint stream ends (vehicle.handback_on_exit is false)");
    }
  }

  // ---- what the bridge knows ----

  std::uint8_t target_system() const {
    return static_cast<std::uint8_t>(config_.mavlink.target_system);
  }
  std::uint8_t target_component() const {
    return static_cast<std::uint8_t>(config_.mavlink.target_component);
  }

  bool from_target(const mavlink::FrameHeader& header) const {
    return header.system_id == target_system() &&
           (target_component() == 0 || header.component_id == target_component());
  }

  BridgeView view_at(double now) const {
    BridgeView view;
    view.vehicle_heard = handshake_.vehicle_heard();
    view.telemetry_age_s = telemetry_.position_age_s(now);
    view.command_age_s = follower_ ? follower_->command_age_s(now) : std::nullopt;
    const bool fresh =
        view.telemetry_age_s && *view.telemetry_age_s < config_.vehicle.telemetry_timeout_s;
    if (!missions_.mission()) {
      view.waiting_for = "a mission";
    } else if (!frame_) {
      view.waiting_for = "the home position";
    } else if (!fresh) {
      view.waiting_for = "telemetry";
    }
    view.position_known = fresh && frame_ && follower_ && follower_->setpoint().has_value();
    return view;
  }

  // ---- LCM side ----

  void on_mission(const std::uint8_t* data, std::size_t size) {
    if (missions_.file(data, static_cast<int>(size)) != MissionIntake::Filed::installed) return;
    const std::shared_ptr<const Mission>& mission = missions_.mission();
    if (intake_) commands_refused_before_ += intake_->counters().refused();
    intake_.emplace(*mission);
    std::vector<Box> areas;
    for (const FinishArea& area : mission->finish_areas) areas.push_back(area.area);
    follower_.emplace(follower_settings(config_), std::move(areas));
    mission_held_ = mission;
    log_->info("mission '{}' installed: start ({}, {}), {} finish area(s), {} s", mission->name,
               mission->vehicle.start.x(), mission->vehicle.start.y(), mission->finish_areas.size(),
               mission->duration_s);
    update_frame();
  }

  void on_command(const std::uint8_t* data, std::size_t size) {
    const double now = clock_.now_s();
    if (!intake_) {
      ++commands_before_mission_;
      return;
    }
    std::optional<Command> command = intake_->file(data, static_cast<int>(size), now);
    if (!command || !follower_) return;
    const bool is_new =
        !follower_->command() || follower_->command()->sequence != command->sequence;
    note(follower_->take(now, *command), now);
    // A new command is flown at once, not at the next tick of the stream.
    if (is_new && handshake_.streaming()) send_setpoint(now);
  }

  // ---- MAVLink side ----

  void on_frame(double now, const mavlink::ReceivedFrame& frame) {
    if (!from_target(frame.header)) return;
    std::visit(
        [&](const auto& message) {
          using Message = std::decay_t<decltype(message)>;
          if constexpr (std::is_same_v<Message, mavlink::Heartbeat>) {
            on_heartbeat(message);
          } else if constexpr (std::is_same_v<Message, mavlink::LocalPositionNed>) {
            on_local_position(now, message);
          } else if constexpr (std::is_same_v<Message, mavlink::Attitude>) {
            telemetry_.on_attitude(now, message);
          } else if constexpr (std::is_same_v<Message, mavlink::HomePosition>) {
            on_home(now, message);
          } else if constexpr (std::is_same_v<Message, mavlink::CommandAck>) {
            on_ack(message);
          } else if constexpr (std::is_same_v<Message, mavlink::StatusText>) {
            on_status_text(message);
          }
        },
        frame.message);
  }

  void on_heartbeat(const mavlink::Heartbeat& heartbeat) {
    // Only the autopilot's own heartbeat: a camera or gimbal of the same ids is not the vehicle.
    if (heartbeat.type == mavlink::kTypeGcs || heartbeat.autopilot == mavlink::kAutopilotInvalid) {
      return;
    }
    handle(handshake_.on_heartbeat(heartbeat));
  }

  void on_local_position(double now, const mavlink::LocalPositionNed& position) {
    if (!telemetry_.on_local_position(now, position)) return;
    if (!frame_ || !follower_ || !mission_held_) return;
    const Vec2 where = frame_->to_aloft(NorthEast{position.x, position.y});
    const double heading = frame_->heading_of_yaw(telemetry_.yaw_rad().value_or(0.0));
    note(follower_->observe(now, where, heading), now);
    if (follower_->land_due() && !handshake_.landing() && !handshake_.finished()) {
      log_->info("FINISH: the vehicle is inside a finish area at ({:.1f}, {:.1f})", where.x(),
                 where.y());
      handle(handshake_.land(now));
      follower_->start_landing();
    }
    if (handshake_.finished() && follower_->mode() != FollowerMode::finished) follower_->finish();
    const bridge::VehicleState state = vehicle_state_of(
        position, telemetry_.yaw_rad(), *frame_, follower_->mode(), mission_held_->duration_s);
    bus_.publish(channels_.vehicle_state, bridge::to_message(state, utime_now()));
  }

  void on_home(double now, const mavlink::HomePosition& home) {
    const std::optional<HomeNed> first = telemetry_.home();
    if (first) {
      const double moved_m = std::hypot(home.x - first->north_m, home.y - first->east_m);
      if (moved_m > kHomeMovedReport_m && !home_moved_reported_) {
        log_->warn("the home position moved by {:.1f} m; the mapping keeps the first home",
                   moved_m);
        home_moved_reported_ = true;
      }
      return;
    }
    if (!telemetry_.on_home(now, home)) return;
    log_->info("home position known: NED ({:.2f}, {:.2f}, {:.2f})", home.x, home.y, home.z);
    update_frame();
  }

  void on_ack(const mavlink::CommandAck& ack) {
    if (ack.command == mavlink::kCommandRequestMessage) return;  // the home's request, repeated
    handle(handshake_.on_ack(ack));
  }

  void on_status_text(const mavlink::StatusText& text) {
    const std::string shown = yaml_text_safe(text.text);
    if (text.severity <= mavlink::kSeverityWarning)
      log_->warn("vehicle says: {}", shown);
    else
      log_->info("vehicle says: {}", shown);
  }

  static std::string without_figures(const std::string& text) {
    std::string out;
    for (const char c : text)
      if ((c < '0' || c > '9') && c != '.') out += c;
    return out;
  }

  // Text from the vehicle made safe for a terminal.
  static std::string yaml_text_safe(const std::string& text) {
    std::string out;
    for (const char c : text) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte == 0) break;
      out += byte >= 0x20 && byte < 0x7f ? c : '?';
    }
    return out;
  }

  void update_frame() {
    const std::shared_ptr<const Mission>& mission = missions_.mission();
    if (!mission) return;
    std::optional<LocalFrame> frame =
        frame_of(config_.frame, mission->vehicle.start, telemetry_.home());
    if (!frame) return;
    frame_ = frame;
    const Vec2 reference = config_.frame.origin == FrameOrigin::home ? mission->vehicle.start
                                                                     : config_.frame.local_origin;
    const NorthEast at = frame_->to_ned(reference);
    log_->info(
        "mapping: aloft ({}, {}) is NED ({:.2f}, {:.2f}) ({}), aloft +x at bearing {} deg; "
        "setpoints at NED z {:.2f} ({} m up)",
        reference.x(), reference.y(), at.north, at.east,
        config_.frame.origin == FrameOrigin::home ? "the home" : "the local origin",
        config_.frame.x_axis_bearing_deg, frame_->down_at_altitude(config_.vehicle.altitude_m),
        config_.vehicle.altitude_m);
  }

  // ---- sending ----

  bool send(const mavlink::Message& message) {
    const std::vector<std::uint8_t> bytes =
        writer_.write(message, bus::timestamp_of_unix_us(utime_now()));
    if (!link_.send(bytes)) {
      // Before the vehicle is heard a udp: link has nowhere to send: expected, not reported.
      if (peer_logged_) ++send_failures_;
      return false;
    }
    ++frames_sent_;
    return true;
  }

  void send_heartbeat() {
    mavlink::Heartbeat heartbeat;
    heartbeat.type = mavlink::kTypeOnboardController;
    heartbeat.autopilot = mavlink::kAutopilotInvalid;
    heartbeat.system_status = mavlink::kStateActive;
    send(heartbeat);
  }

  void send_setpoint(double now) {
    if (!frame_ || !follower_) return;
    const std::optional<Setpoint> setpoint = follower_->setpoint();
    if (!setpoint) return;
    const NorthEast ned = frame_->to_ned(setpoint->position);
    mavlink::SetPositionTargetLocalNed message;
    message.time_boot_ms = static_cast<std::uint32_t>(std::fmod(now * 1000.0, 4294967296.0));
    message.target_system = target_system();
    message.target_component = target_component();
    message.coordinate_frame = mavlink::kFrameLocalNed;
    message.type_mask = mavlink::kPositionAndYaw;
    message.x = static_cast<float>(ned.north);
    message.y = static_cast<float>(ned.east);
    message.z = static_cast<float>(frame_->down_at_altitude(config_.vehicle.altitude_m));
    message.yaw = static_cast<float>(frame_->yaw_of_heading(setpoint->heading_rad));
    if (send(message)) {
      ++setpoints_sent_;
      if (!first_setpoint_logged_) {
        log_->info("first setpoint sent: NED ({:.2f}, {:.2f}, {:.2f}), yaw {:.3f} rad", message.x,
                   message.y, message.z, message.yaw);
        first_setpoint_logged_ = true;
      }
    }
  }

  void handle(const HandshakeOutput& out) {
    for (const mavlink::CommandLong& command : out.commands) send(command);
    write_log(out);
  }

  void write_log(const HandshakeOutput& out) {
    for (const LogLine& line : out.log) {
      if (line.level == LogLine::Level::warn)
        log_->warn("{}", line.text);
      else
        log_->info("{}", line.text);
    }
  }

  // A follower event, logged; on a command loss the intake lets either of aloftd's streams begin
  // anew (aloftd may have restarted).
  void note(FollowerEvent event, double now) {
    switch (event) {
      case FollowerEvent::none: break;
      case FollowerEvent::commands_lost:
        if (intake_) intake_->lost();
        log_->warn("no command for {} s: holding where the vehicle is",
                   config_.vehicle.command_timeout_s);
        lost_at_s_ = now;
        break;
      case FollowerEvent::commands_back:
        log_->info("commands again after {:.1f} s: following", now - lost_at_s_);
        break;
    }
  }

  // ---- reporting ----

  std::int64_t commands_refused() const {
    return commands_refused_before_ + (intake_ ? intake_->counters().refused() : 0);
  }

  void publish_status(double now) {
    StatusFigures figures;
    figures.link = link_.describe();
    figures.vehicle_heard = handshake_.vehicle_heard();
    figures.autopilot = config_.vehicle.autopilot;
    figures.armed = handshake_.armed();
    figures.offboard = handshake_.offboard();
    figures.vehicle_mode = handshake_.vehicle_mode();
    figures.bridge_state = handshake_.state_text(view_at(now));
    const double window_s = now - last_status_s_;
    figures.setpoint_rate_hz =
        window_s > 0.0 ? static_cast<double>(setpoints_sent_ - setpoints_at_last_status_) / window_s
                       : 0.0;
    figures.telemetry_age_s = telemetry_.position_age_s(now);
    figures.command_age_s = follower_ ? follower_->command_age_s(now) : std::nullopt;
    figures.frames_received = parser_.counts().frames_taken;
    figures.frames_sent = frames_sent_;
    figures.parser = parser_.counts();
    figures.commands_refused = commands_refused();
    figures.setpoints_sent = setpoints_sent_;
    figures.telemetry_refused = telemetry_.refused();
    bus_.publish(channels_.mavlink_status, status_message(figures, utime_now()));
    last_status_s_ = now;
    setpoints_at_last_status_ = setpoints_sent_;
    // Logged when it changes, not when only its figures do ("no command for 1.1 s", "2.1 s").
    const std::string kind = without_figures(figures.bridge_state);
    if (kind != last_state_logged_) {
      log_->info("bridge: {}", figures.bridge_state);
      last_state_logged_ = kind;
    }
  }

  // What was refused since the last report, by source, one line each at most once a period.
  void report_refusals() {
    const mavlink::ParserCounts& counts = parser_.counts();
    const std::int64_t frames = counts.refused() + counts.garbage_bytes;
    if (frame_report_.due(frames)) {
      log_->warn(
          "MAVLink: refused {} frame(s) or garbage byte(s) since the last report ({} "
          "frames refused, {} garbage bytes in all); last: {}",
          frames - frame_report_.reported, counts.refused(), counts.garbage_bytes,
          parser_.last_refusal().empty() ? "garbage" : parser_.last_refusal());
      frame_report_.reported = frames;
    }
    const std::int64_t commands = commands_refused();
    if (command_report_.due(commands)) {
      log_->warn("ALOFT_COMMAND: refused {} command(s) since the last report; last: {}",
                 commands - command_report_.reported,
                 intake_ ? intake_->counters().last_refusal : std::string());
      command_report_.reported = commands;
    }
    // Nothing checks a command without its mission (aloftd sends none then; a bridge started
    // beside a flying aloftd hears a few before the next ALOFT_MISSION).
    if (commands_before_mission_ > commands_before_mission_reported_) {
      log_->info("waiting for a mission: {} ALOFT_COMMAND message(s) ignored",
                 commands_before_mission_ - commands_before_mission_reported_);
      commands_before_mission_reported_ = commands_before_mission_;
    }
    if (mission_report_.due(missions_.refused())) {
      log_->warn("ALOFT_MISSION: refused {} mission(s) since the last report; last: {}",
                 missions_.refused() - mission_report_.reported, missions_.last_refusal());
      mission_report_.reported = missions_.refused();
    }
    if (telemetry_report_.due(telemetry_.refused())) {
      log_->warn("telemetry: refused {} message(s) since the last report; last: {}",
                 telemetry_.refused() - telemetry_report_.reported, telemetry_.last_refusal());
      telemetry_report_.reported = telemetry_.refused();
    }
    if (send_failures_ > send_failures_reported_ && peer_logged_) {
      log_->warn("MAVLink: {} frame(s) could not be sent since the last report: {}",
                 send_failures_ - send_failures_reported_, link_.error());
    }
    send_failures_reported_ = send_failures_;
    const bus::BusCounts bus_counts = bus_.counts();
    if (bus_counts.total.dropped() > bus_reported_.total.dropped()) {
      log_->warn("dropped from the bus: {}", bus::describe_drops(bus_reported_, bus_counts));
      bus_reported_ = bus_counts;
    }
  }

  const BridgeConfig& config_;
  std::shared_ptr<spdlog::logger> log_;
  lcm::LCM& lcm_;
  bus::SignedBus& bus_;
  mavlink::Link& link_;
  const ChannelNames channels_;
  BridgeClock clock_;
  mavlink::FrameWriter writer_;
  mavlink::FrameParser parser_;
  std::array<std::uint8_t, 65536> buffer_{};

  MissionIntake missions_;
  std::shared_ptr<const Mission> mission_held_;  // what intake_ and follower_ were made for
  std::optional<bridge::CommandIntake> intake_;  // borrows *mission_held_
  std::optional<SetpointFollower> follower_;
  std::optional<LocalFrame> frame_;
  VehicleTelemetry telemetry_;
  OffboardHandshake handshake_;

  double next_setpoint_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  double next_status_s_ = kStatusPeriod_s;
  double next_home_request_s_ = 0.0;
  double next_refusal_report_s_ = kRefusalReportPeriod_s;
  double last_status_s_ = 0.0;
  double lost_at_s_ = 0.0;
  std::int64_t setpoints_sent_ = 0;
  std::int64_t setpoints_at_last_status_ = 0;
  std::int64_t frames_sent_ = 0;
  std::int64_t send_failures_ = 0;
  std::int64_t send_failures_reported_ = 0;
  std::int64_t commands_refused_before_ = 0;  // by the intakes of earlier missions
  std::int64_t commands_before_mission_ = 0;
  std::int64_t commands_before_mission_reported_ = 0;
  RefusalReport frame_report_, command_report_, mission_report_, telemetry_report_;
  bus::BusCounts bus_reported_;
  std::string last_state_logged_;
  bool peer_logged_ = false;
  long transient_errors_reported_ = 0;
  bool first_setpoint_logged_ = false;
  bool home_moved_reported_ = false;
};

}  // namespace

int run_bridge(const BridgeOptions& options, const std::shared_ptr<spdlog::logger>& log) {
  const std::unique_ptr<lcm::LCM> lcm = bus::start_lcm(options.lcm_url, *log);
  if (!lcm) return 1;
  mavlink::LinkOpening opened = mavlink::open_link(options.config.mavlink.link);
  if (!opened.link) {
    log->critical("cannot open the MAVLink link {}", opened.error);
    return 1;
  }
  const std::unique_ptr<bus::SignedBus> bus =
      bus::open_signed_bus(*lcm, options.bus_key, options.bus_link_id, *log, "command the vehicle");
  if (options.mavlink_key) {
    log->info(
        "MAVLink signed: every frame is signed, and only frames signed with the key are "
        "taken");
  } else {
    log->warn("NO --mavlink-key: MAVLink frames are unsigned and any well-formed frame is taken");
  }
  g_stop_signals.store(0);
  g_offboard_asked.store(false);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGUSR1, on_offboard_signal);
  Runtime runtime(options, log, *lcm, *bus, *opened.link);
  log->info(
      "aloft-mavlink up: LCM '{}', MAVLink {} (system {}, component {}; autopilot {}/{}, "
      "{}), time scale {}",
      options.lcm_url, opened.link->describe(), options.config.mavlink.system_id,
      options.config.mavlink.component_id, options.config.mavlink.target_system,
      options.config.mavlink.target_component, autopilot_name(options.config.vehicle.autopilot),
      options.time_scale);
  return runtime.run();
}

}  // namespace aloft::mavlink_bridge
