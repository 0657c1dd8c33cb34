// OffboardHandshake: when aloft-mavlink streams setpoints, when it asks the autopilot to arm and to
// follow them (PX4 OFFBOARD, ArduPilot GUIDED), and when it hands the vehicle back (PX4 HOLD,
// ArduPilot LOITER). The rules (DESIGN, "aloft-mavlink behaviour"):
//  - It streams once the vehicle's position is known in aloft's frame. PX4 takes OFFBOARD only
//    while setpoints stream, so the stream comes first.
//  - It asks for OFFBOARD only when told: vehicle.request_offboard (once, after
//    stream_before_offboard_s of streaming, while aloftd's commands are coming) or ask_for_offboard
//    (SIGUSR1). It arms first only with vehicle.arm. Each request is sent again once a second
//    while unanswered or TEMPORARILY_REJECTED, at most kMaxAttempts times; another refusal ends
//    it. Every COMMAND_ACK is logged.
//  - If the vehicle leaves OFFBOARD by itself (the pilot, or its own failsafe), it says so and does
//    not ask again until told again.
//  - Its own failsafes hand control back: no command for handback_after_s (since the last one, or
//    since the stream began), or no telemetry for telemetry_timeout_s: it stops streaming and, if
//    the vehicle is in OFFBOARD, asks for HOLD. Streaming begins again once the cause is gone;
//    OFFBOARD is not asked for again unless told.
//  - land() (the finish) sends NAV_LAND, again each second until it is taken; then it is finished
//    and the stream stops. hand_back_for_exit() (SIGTERM with vehicle.handback_on_exit) asks for
//    HOLD if the vehicle is in OFFBOARD, unless it is landing at the finish.
// Every call returns the COMMAND_LONGs to send and the log lines to write, so nothing here does
// I/O. Pure: time is passed in (bridge seconds). One owner, one thread.
#pragma once

#include "autopilot_modes.hpp"
#include "messages.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::mavlink_bridge {

inline constexpr int kMaxAttempts = 5;
inline constexpr double kRetryPeriod_s = 1.0;

struct HandshakeSettings {
  Autopilot autopilot = Autopilot::px4;
  std::uint8_t target_system = 1;
  std::uint8_t target_component = 1;
  bool request_offboard = false;
  bool arm = false;
  double stream_before_offboard_s = 1.0;
  double command_timeout_s = 0.5;
  double handback_after_s = 10.0;
  double telemetry_timeout_s = 1.0;
};

// What the bridge knows at a tick, beyond the autopilot's heartbeats and acks.
struct BridgeView {
  bool vehicle_heard = false;
  // The vehicle's position is fresh and mapped to aloft's frame: setpoints can be made.
  bool position_known = false;
  // When it is not: what is missing ("a mission", "the home position", "telemetry").
  std::string waiting_for;
  std::optional<double> telemetry_age_s;  // since the last LOCAL_POSITION_NED
  std::optional<double> command_age_s;    // since the last ALOFT_COMMAND taken
};

struct LogLine {
  enum class Level { info, warn };
  Level level = Level::info;
  std::string text;
};

struct HandshakeOutput {
  std::vector<mavlink::CommandLong> commands;  // to send now, in order
  std::vector<LogLine> log;
};

class OffboardHandshake {
 public:
  explicit OffboardHandshake(HandshakeSettings settings);

  // A HEARTBEAT of the target system and component.
  HandshakeOutput on_heartbeat(const mavlink::Heartbeat& heartbeat);
  // A COMMAND_ACK from the target (REQUEST_MESSAGE's are the caller's own).
  HandshakeOutput on_ack(const mavlink::CommandAck& ack);
  // Streaming, failsafes, requests and their retries; call often (each loop of the bridge).
  HandshakeOutput tick(double now_s, const BridgeView& view);
  // SIGUSR1: ask for OFFBOARD now (once setpoints have streamed for stream_before_offboard_s).
  HandshakeOutput ask_for_offboard();
  // The finish: land where the vehicle is.
  HandshakeOutput land(double now_s);
  // SIGTERM or SIGINT with handback_on_exit: stop streaming, ask for HOLD if in OFFBOARD. The
  // caller exits once request_pending() is false (or its own deadline passes).
  HandshakeOutput hand_back_for_exit(double now_s);

  bool streaming() const { return streaming_; }
  bool landing() const { return landing_; }
  bool finished() const { return finished_; }
  bool request_pending() const { return request_.has_value(); }
  bool vehicle_heard() const { return custom_mode_.has_value(); }
  bool armed() const { return armed_; }
  bool offboard() const;
  // The last heartbeat's mode by name ("OFFBOARD", "HOLD", ...); empty before one.
  std::string vehicle_mode() const;
  // In words, for ALOFT_MAVLINK_STATUS: "waiting for the vehicle", "streaming", "following",
  // "holding: no command for 0.6 s", "handed back: telemetry stale", "finished", ...
  std::string state_text(const BridgeView& view) const;

 private:
  enum class RequestKind { arm, offboard, hold, land };
  struct Request {
    RequestKind kind = RequestKind::offboard;
    mavlink::CommandLong command;
    int attempts = 0;
    double last_sent_s = 0.0;
  };
  enum class Cause { commands, telemetry };

  static const char* request_name(RequestKind kind);
  void start_request(RequestKind kind, double now_s, HandshakeOutput& out);
  void retry_request(double now_s, HandshakeOutput& out);
  void end_wish_for_offboard();
  void hand_back(Cause cause, std::string reason, double now_s, HandshakeOutput& out);
  bool commands_fresh(const BridgeView& view) const;
  void start_or_resume_stream(double now_s, const BridgeView& view, HandshakeOutput& out);
  void check_failsafes(double now_s, const BridgeView& view, HandshakeOutput& out);
  void pursue_offboard(double now_s, const BridgeView& view, HandshakeOutput& out);

  HandshakeSettings settings_;
  std::optional<std::uint32_t> custom_mode_;  // the last heartbeat's
  bool armed_ = false;
  bool autopilot_warned_ = false;
  bool streaming_ = false;
  double stream_started_s_ = 0.0;
  std::optional<Cause> handed_back_;
  std::string handback_reason_;
  bool offboard_wanted_ = false;
  bool configured_request_made_ = false;
  // The bridge asked to leave OFFBOARD (HOLD, LAND): the next leave is its own.
  bool leave_expected_ = false;
  std::optional<Request> request_;
  bool landing_ = false;
  bool finished_ = false;
  bool exiting_ = false;
};

}  // namespace aloft::mavlink_bridge
