#include "offboard_handshake.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace aloft::mavlink_bridge {
namespace {

constexpr std::uint8_t kResultInProgress = 5;

std::string seconds(double value_s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", value_s);
  return text;
}

void info(HandshakeOutput& out, std::string text) {
  out.log.push_back({LogLine::Level::info, std::move(text)});
}
void warn(HandshakeOutput& out, std::string text) {
  out.log.push_back({LogLine::Level::warn, std::move(text)});
}

const char* autopilot_of_heartbeat(std::uint8_t autopilot) {
  switch (autopilot) {
    case mavlink::kAutopilotPx4: return "PX4";
    case mavlink::kAutopilotArdupilot: return "ArduPilot";
    default: return nullptr;
  }
}

}  // namespace

OffboardHandshake::OffboardHandshake(HandshakeSettings settings) : settings_(settings) {}

bool OffboardHandshake::offboard() const {
  return custom_mode_ && is_offboard_mode(settings_.autopilot, *custom_mode_);
}

std::string OffboardHandshake::vehicle_mode() const {
  return custom_mode_ ? mode_name(settings_.autopilot, *custom_mode_) : std::string();
}

const char* OffboardHandshake::request_name(RequestKind kind) {
  switch (kind) {
    case RequestKind::arm: return "arming";
    case RequestKind::offboard: return "OFFBOARD";
    case RequestKind::hold: return "HOLD";
    case RequestKind::land: return "LAND";
  }
  return "?";
}

void OffboardHandshake::start_request(RequestKind kind, double now_s, HandshakeOutput& out) {
  Request request;
  request.kind = kind;
  const std::uint8_t system = settings_.target_system, component = settings_.target_component;
  switch (kind) {
    case RequestKind::arm: request.command = arm_request(system, component); break;
    case RequestKind::offboard:
      request.command = offboard_mode_request(settings_.autopilot, system, component);
      break;
    case RequestKind::hold:
      request.command = hold_mode_request(settings_.autopilot, system, component);
      break;
    case RequestKind::land: request.command = land_request(system, component); break;
  }
  request.attempts = 1;
  request.last_sent_s = now_s;
  out.commands.push_back(request.command);
  info(out, std::string("asking for ") + request_name(kind) + " (" +
                command_name(request.command.command) + ")");
  request_ = request;
}

void OffboardHandshake::retry_request(double now_s, HandshakeOutput& out) {
  if (!request_ || now_s - request_->last_sent_s < kRetryPeriod_s) return;
  // The land is the finish: it is asked for until it is taken.
  if (request_->kind != RequestKind::land && request_->attempts >= kMaxAttempts) {
    warn(out, std::string("gave up asking for ") + request_name(request_->kind) + " after " +
                  std::to_string(request_->attempts) + " attempts");
    const RequestKind kind = request_->kind;
    request_.reset();
    if (kind == RequestKind::arm || kind == RequestKind::offboard) end_wish_for_offboard();
    return;
  }
  ++request_->attempts;
  request_->last_sent_s = now_s;
  out.commands.push_back(request_->command);
  info(out,
       std::string("asking for ") + request_name(request_->kind) + " again (attempt " +
           std::to_string(request_->attempts) +
           (request_->kind == RequestKind::land ? ")"
                                                : " of " + std::to_string(kMaxAttempts) + ")"));
}

void OffboardHandshake::end_wish_for_offboard() {
  offboard_wanted_ = false;
  if (request_ && (request_->kind == RequestKind::arm || request_->kind == RequestKind::offboard))
    request_.reset();
}

HandshakeOutput OffboardHandshake::on_heartbeat(const mavlink::Heartbeat& heartbeat) {
  HandshakeOutput out;
  const bool was_offboard = offboard();
  const bool was_armed = armed_;
  const std::optional<std::uint32_t> previous = custom_mode_;
  custom_mode_ = heartbeat.custom_mode;
  armed_ = is_armed(heartbeat.base_mode);
  const std::string mode = vehicle_mode();
  if (!previous) {
    info(out, "vehicle heard: mode " + mode + ", " + (armed_ ? "armed" : "disarmed"));
    const char* heard = autopilot_of_heartbeat(heartbeat.autopilot);
    const bool expected_px4 = settings_.autopilot == Autopilot::px4;
    if (heard != nullptr && !autopilot_warned_ &&
        (heartbeat.autopilot == mavlink::kAutopilotPx4) != expected_px4) {
      warn(out, std::string("the vehicle says it is ") + heard + ", but vehicle.autopilot is " +
                    autopilot_name(settings_.autopilot) + ": its mode numbers will be misread");
      autopilot_warned_ = true;
    }
  } else if (*previous != heartbeat.custom_mode) {
    info(out, "vehicle mode " + mode_name(settings_.autopilot, *previous) + " -> " + mode);
  }
  if (previous && was_armed != armed_) info(out, armed_ ? "vehicle armed" : "vehicle disarmed");

  if (offboard()) {
    leave_expected_ = false;
    if (request_ && request_->kind == RequestKind::offboard) request_.reset();
    offboard_wanted_ = false;
  } else if (was_offboard) {
    if (leave_expected_) {
      leave_expected_ = false;
    } else if (!finished_ && !landing_) {
      warn(out, "the vehicle left OFFBOARD by itself (now " + mode +
                    "): not asking for it again until told (SIGUSR1)");
      end_wish_for_offboard();
    }
  }
  if (armed_ && request_ && request_->kind == RequestKind::arm) request_.reset();
  return out;
}

HandshakeOutput OffboardHandshake::on_ack(const mavlink::CommandAck& ack) {
  HandshakeOutput out;
  const std::string answer = command_name(ack.command) + " " + result_name(ack.result);
  if (!request_ || request_->command.command != ack.command) {
    info(out, "COMMAND_ACK " + answer + " (nothing asked of it now)");
    return out;
  }
  const RequestKind kind = request_->kind;
  const char* name = request_name(kind);
  if (ack.result == mavlink::kResultAccepted || ack.result == kResultInProgress) {
    info(out, std::string(name) + ": " + answer);
    request_.reset();
    switch (kind) {
      case RequestKind::arm: armed_ = true; break;  // until a heartbeat says otherwise
      case RequestKind::offboard: offboard_wanted_ = false; break;
      case RequestKind::hold: break;
      case RequestKind::land:
        finished_ = true;
        landing_ = false;
        streaming_ = false;
        info(out, "finished: the vehicle lands where it is; the setpoint stream stops");
        break;
    }
    return out;
  }
  if (ack.result == mavlink::kResultTemporarilyRejected || kind == RequestKind::land) {
    // Asked again by retry_request once a second.
    info(out, std::string(name) + ": " + answer + ", asking again in 1 s");
    return out;
  }
  warn(out, std::string(name) + ": " + answer + "; not asking again");
  request_.reset();
  if (kind == RequestKind::arm || kind == RequestKind::offboard) end_wish_for_offboard();
  return out;
}

bool OffboardHandshake::commands_fresh(const BridgeView& view) const {
  return view.command_age_s && *view.command_age_s < settings_.command_timeout_s;
}

void OffboardHandshake::start_or_resume_stream(double now_s, const BridgeView& view,
                                               HandshakeOutput& out) {
  if (streaming_ || !view.position_known) return;
  if (handed_back_) {
    if (*handed_back_ == Cause::commands && !commands_fresh(view)) return;
    info(out, std::string("streaming setpoints again: ") +
                  (*handed_back_ == Cause::commands ? "commands are back" : "telemetry is back"));
    handed_back_.reset();
    handback_reason_.clear();
  } else {
    info(out, "streaming setpoints");
  }
  streaming_ = true;
  stream_started_s_ = now_s;
}

void OffboardHandshake::hand_back(Cause cause, std::string reason, double now_s,
                                  HandshakeOutput& out) {
  const bool asked_for_offboard = request_ && request_->kind == RequestKind::offboard;
  streaming_ = false;
  handed_back_ = cause;
  handback_reason_ = std::move(reason);
  end_wish_for_offboard();
  if (offboard() || asked_for_offboard) {
    warn(out, "handing the vehicle back (" + handback_reason_ + "): the stream stops");
    leave_expected_ = true;
    start_request(RequestKind::hold, now_s, out);
  } else {
    warn(out, handback_reason_ + ": the stream stops (the vehicle is in " +
                  (custom_mode_ ? vehicle_mode() : std::string("an unknown mode")) +
                  ", not OFFBOARD: nothing to hand back)");
  }
}

void OffboardHandshake::check_failsafes(double now_s, const BridgeView& view,
                                        HandshakeOutput& out) {
  if (!streaming_) return;
  if (view.telemetry_age_s && *view.telemetry_age_s >= settings_.telemetry_timeout_s) {
    hand_back(Cause::telemetry, "telemetry stale", now_s, out);
    return;
  }
  // Since the last command, or since the stream began if none came since.
  const double since_s = view.command_age_s
                             ? std::max(now_s - *view.command_age_s, stream_started_s_)
                             : stream_started_s_;
  if (now_s - since_s >= settings_.handback_after_s) {
    hand_back(Cause::commands, "no command for " + seconds(settings_.handback_after_s), now_s, out);
  }
}

void OffboardHandshake::pursue_offboard(double now_s, const BridgeView& view,
                                        HandshakeOutput& out) {
  if (!streaming_ || request_) return;
  const bool streamed_enough = now_s - stream_started_s_ >= settings_.stream_before_offboard_s;
  if (settings_.request_offboard && !configured_request_made_ && streamed_enough &&
      commands_fresh(view)) {
    configured_request_made_ = true;
    if (!offboard()) {
      info(out, "vehicle.request_offboard: asking for OFFBOARD once");
      offboard_wanted_ = true;
    }
  }
  if (!offboard_wanted_ || !streamed_enough) return;
  if (offboard()) {
    offboard_wanted_ = false;
  } else if (settings_.arm && !armed_) {
    start_request(RequestKind::arm, now_s, out);
  } else {
    start_request(RequestKind::offboard, now_s, out);
  }
}

HandshakeOutput OffboardHandshake::tick(double now_s, const BridgeView& view) {
  HandshakeOutput out;
  retry_request(now_s, out);
  if (finished_ || exiting_ || landing_) return out;
  start_or_resume_stream(now_s, view, out);
  check_failsafes(now_s, view, out);
  pursue_offboard(now_s, view, out);
  return out;
}

HandshakeOutput OffboardHandshake::ask_for_offboard() {
  HandshakeOutput out;
  if (finished_ || landing_ || exiting_) {
    warn(out,
         "asked for OFFBOARD (SIGUSR1), but the bridge is " + std::string(finished_  ? "finished"
                                                                          : landing_ ? "landing"
                                                                                     : "stopping"));
    return out;
  }
  if (offboard()) {
    info(out, "asked for OFFBOARD (SIGUSR1): the vehicle is in OFFBOARD already");
    return out;
  }
  info(out, "asked for OFFBOARD (SIGUSR1)");
  offboard_wanted_ = true;
  if (handed_back_) {
    // The operator takes the bridge's hand-back back: stream again, then ask.
    handed_back_.reset();
    handback_reason_.clear();
  }
  if (!streaming_) info(out, "OFFBOARD is asked for once setpoints have streamed");
  return out;
}

HandshakeOutput OffboardHandshake::land(double now_s) {
  HandshakeOutput out;
  if (landing_ || finished_) return out;
  landing_ = true;
  end_wish_for_offboard();
  request_.reset();
  leave_expected_ = true;
  info(out, "inside a finish area: landing");
  start_request(RequestKind::land, now_s, out);
  return out;
}

HandshakeOutput OffboardHandshake::hand_back_for_exit(double now_s) {
  HandshakeOutput out;
  if (exiting_) return out;
  exiting_ = true;
  const bool asked_for_offboard = request_ && request_->kind == RequestKind::offboard;
  streaming_ = false;
  end_wish_for_offboard();
  if (landing_ || finished_) {
    // A HOLD now would stop the landing.
    if (request_ && request_->kind == RequestKind::land) request_.reset();
    info(out, std::string("stopping: the vehicle ") + (finished_ ? "landed" : "was told to land") +
                  " at the finish: nothing to hand back");
  } else if (offboard() || asked_for_offboard) {
    info(out, "stopping: handing the vehicle back");
    leave_expected_ = true;
    start_request(RequestKind::hold, now_s, out);
  } else {
    info(out, "stopping: the vehicle is in " +
                  (custom_mode_ ? vehicle_mode() : std::string("an unknown mode")) +
                  ", not OFFBOARD: nothing to hand back");
  }
  return out;
}

std::string OffboardHandshake::state_text(const BridgeView& view) const {
  if (finished_) return "finished";
  if (exiting_) return request_ ? "stopping: handing back" : "stopping";
  if (landing_) return "landing";
  if (!view.vehicle_heard) return "waiting for the vehicle";
  if (handed_back_) return "handed back: " + handback_reason_;
  if (!streaming_)
    return "waiting for " +
           (view.waiting_for.empty() ? std::string("telemetry") : view.waiting_for);
  if (request_ && request_->kind == RequestKind::arm) return "arming";
  if (request_ && request_->kind == RequestKind::offboard) return "requesting offboard";
  if (request_ && request_->kind == RequestKind::hold) return "handing back";
  if (!view.command_age_s) return offboard() ? "holding: no command yet" : "streaming";
  if (*view.command_age_s >= settings_.command_timeout_s)
    return "holding: no command for " + seconds(*view.command_age_s);
  return offboard() ? "following" : "streaming";
}

}  // namespace aloft::mavlink_bridge
