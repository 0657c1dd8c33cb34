#include "px4_emulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <variant>

namespace aloft::sim_tool {
namespace {

namespace mav = aloft::mavlink;

// Times are sums of 0.05 s steps: compare them with room for rounding, so that a rule "after 1 s"
// holds at the step that is 1 s later and not one step after.
constexpr double kTimeTolerance_s = 1e-6;
// PX4 takes OFFBOARD only after a stream of at least 2 Hz for a second: no gap longer than
// kMaxStreamGap_s, for kStreamBeforeOffboard_s.
constexpr double kMaxStreamGap_s = 0.5;
constexpr double kStreamBeforeOffboard_s = 1.0;
constexpr double kTelemetryPeriod_s = 1.0;  // HEARTBEAT, EXTENDED_SYS_STATE, HOME_POSITION
constexpr std::uint32_t kHomePositionMessageId = 242;
// The ignore bits of position x, y, z and yaw in POSITION_TARGET_TYPEMASK.
constexpr std::uint16_t kIgnorePosition = 1 | 2 | 4;
constexpr std::uint16_t kIgnoreYaw = 1024;
// Bits 12-15, outside MAVLink's definition of the mask: PX4 reads them as a setpoint type
// (0x1000 takeoff, 0x2000 land, 0x3000 loiter, 0x4000 idle) and acts on it, which the emulation
// does not, so it refuses them rather than fly them as positions.
constexpr std::uint16_t kPx4SetpointType = 0xF000;
static_assert((mav::kPositionAndYaw & (kIgnorePosition | kIgnoreYaw | kPx4SetpointType)) == 0);

double wrapped(double angle_rad) {
  const double wrapped_rad = std::remainder(angle_rad, 2.0 * std::numbers::pi);  // [-pi, pi]
  return wrapped_rad == -std::numbers::pi ? std::numbers::pi : wrapped_rad;
}

std::uint32_t time_boot_ms(double time_s) {
  const long long rounded_ms = std::llround(time_s * 1000.0);
  return static_cast<std::uint32_t>(std::clamp<long long>(rounded_ms, 0, 0xFFFFFFFFLL));
}

// A COMMAND_LONG parameter that must be a whole number in [0, 255] (a mode number).
std::optional<std::uint8_t> small_whole(float value) {
  if (!std::isfinite(value) || value < 0.0f || value > 255.0f || std::nearbyint(value) != value)
    return std::nullopt;
  return static_cast<std::uint8_t>(value);
}

bool same_request(const Command& wanted, const Command& flown) {
  return wanted.action == flown.action && wanted.waypoints == flown.waypoints &&
         wanted.camera_heading_rad == flown.camera_heading_rad && wanted.target == flown.target;
}

bool same_state(const mav::Heartbeat& now, const mav::Heartbeat& told) {
  return now.base_mode == told.base_mode && now.custom_mode == told.custom_mode &&
         now.system_status == told.system_status;
}

}  // namespace

std::uint32_t custom_mode_of(Px4Mode mode) {
  switch (mode) {
    case Px4Mode::offboard: return mav::px4_custom_mode(mav::kPx4MainOffboard);
    case Px4Mode::land: return mav::px4_custom_mode(mav::kPx4MainAuto, mav::kPx4SubAutoLand);
    case Px4Mode::hold: break;
  }
  return mav::px4_custom_mode(mav::kPx4MainAuto, mav::kPx4SubAutoLoiter);
}

const char* name_of(Px4Mode mode) {
  switch (mode) {
    case Px4Mode::offboard: return "OFFBOARD";
    case Px4Mode::land: return "LAND";
    case Px4Mode::hold: break;
  }
  return "HOLD";
}

const char* describe(SetpointRefusal refusal) {
  switch (refusal) {
    case SetpointRefusal::addressed_elsewhere: return "addressed to another system or component";
    case SetpointRefusal::not_local_ned: return "not in MAV_FRAME_LOCAL_NED";
    case SetpointRefusal::not_position_and_yaw: return "type_mask without position and yaw";
    case SetpointRefusal::px4_setpoint_type: return "PX4 takeoff, land, loiter or idle setpoint";
    case SetpointRefusal::not_finite: return "not finite";
  }
  return "?";
}

long Px4EmulationCounts::setpoints_refused_total() const {
  long total = 0;
  for (const long refused : setpoints_refused) total += refused;
  return total;
}

Vec2 aloft_of_ned(double north_m, double east_m) { return {east_m, north_m}; }
double heading_of_yaw(double yaw_rad) { return wrapped(std::numbers::pi / 2.0 - yaw_rad); }
double yaw_of_heading(double heading_rad) { return wrapped(std::numbers::pi / 2.0 - heading_rad); }

Px4Emulation::Px4Emulation(const Mission& mission, Px4EmulationOptions options)
    : home_(mission.vehicle.start), options_(options) {
  for (const AgentSpec& agent : mission.agents) agent_ids_.push_back(agent.id);
}

void Px4Emulation::receive(const mav::FrameHeader& header, const mav::Message& message,
                           double now_s) {
  if (const auto* setpoint = std::get_if<mav::SetPositionTargetLocalNed>(&message)) {
    on_setpoint(*setpoint, now_s);
  } else if (const auto* command = std::get_if<mav::CommandLong>(&message)) {
    on_command(header, *command, now_s);
  }
  // Anything else (the offboard computer's HEARTBEAT, a ground station's acks) asks for nothing.
}

bool Px4Emulation::addressed_to_us(std::uint8_t target_system,
                                   std::uint8_t target_component) const {
  return (target_system == 0 || target_system == options_.system_id) &&
         (target_component == 0 || target_component == options_.component_id);
}

std::optional<SetpointRefusal> Px4Emulation::refusal_of(
    const mav::SetPositionTargetLocalNed& setpoint) const {
  if (!addressed_to_us(setpoint.target_system, setpoint.target_component))
    return SetpointRefusal::addressed_elsewhere;
  if (setpoint.coordinate_frame != mav::kFrameLocalNed) return SetpointRefusal::not_local_ned;
  if ((setpoint.type_mask & (kIgnorePosition | kIgnoreYaw)) != 0)
    return SetpointRefusal::not_position_and_yaw;
  if ((setpoint.type_mask & kPx4SetpointType) != 0) return SetpointRefusal::px4_setpoint_type;
  if (!std::isfinite(setpoint.x) || !std::isfinite(setpoint.y) || !std::isfinite(setpoint.z) ||
      !std::isfinite(setpoint.yaw))
    return SetpointRefusal::not_finite;
  return std::nullopt;
}

void Px4Emulation::on_setpoint(const mav::SetPositionTargetLocalNed& setpoint, double now_s) {
  if (const std::optional<SetpointRefusal> refusal = refusal_of(setpoint)) {
    ++counts_.setpoints_refused[static_cast<std::size_t>(*refusal)];
    return;
  }
  ++counts_.setpoints_taken;
  if (!stream_.latest_s || now_s - *stream_.latest_s > kMaxStreamGap_s + kTimeTolerance_s)
    stream_.run_start_s = now_s;
  stream_.latest_s = now_s;
  // Velocity, acceleration and yaw rate, given or not, are not kept: the model's vehicle flies
  // to the position at the mission's speed.
  setpoint_ = Setpoint{setpoint.x, setpoint.y, setpoint.z, setpoint.yaw};
}

void Px4Emulation::on_command(const mav::FrameHeader& header, const mav::CommandLong& command,
                              double now_s) {
  if (!addressed_to_us(command.target_system, command.target_component)) {
    ++counts_.commands_elsewhere;  // another vehicle's: PX4 neither obeys nor answers it
    return;
  }
  switch (command.command) {
    case mav::kCommandComponentArmDisarm:
      acknowledge(header, command.command, arm_disarm(command, now_s));
      return;
    case mav::kCommandDoSetMode:
      acknowledge(header, command.command, set_mode(command, now_s));
      return;
    case mav::kCommandNavLand: acknowledge(header, command.command, land(now_s)); return;
    case mav::kCommandRequestMessage:
      if (command.param1 == static_cast<float>(kHomePositionMessageId)) {
        acknowledge(header, command.command, mav::kResultAccepted);
        queue_home(now_s);
      } else {
        acknowledge(header, command.command, mav::kResultDenied);  // none other on request
      }
      return;
    case mav::kCommandSetMessageInterval:
      // Accepted as PX4 does, but the rates stay the design's.
      acknowledge(header, command.command, mav::kResultAccepted);
      return;
    default: acknowledge(header, command.command, mav::kResultUnsupported); return;
  }
}

std::uint8_t Px4Emulation::arm_disarm(const mav::CommandLong& command, double now_s) {
  if (command.param1 == 1.0f) {
    if (episode_over_) {
      status_text(mav::kSeverityError, "Arming denied: the episode is over");
      return mav::kResultDenied;
    }
    if (!armed_) {
      armed_ = true;
      event(now_s, "armed");
    }
    return mav::kResultAccepted;
  }
  if (command.param1 == 0.0f) {
    if (in_air_) {
      status_text(mav::kSeverityError, "Disarming denied: not landed");
      return mav::kResultTemporarilyRejected;
    }
    if (armed_) {
      armed_ = false;
      event(now_s, "disarmed");
    }
    return mav::kResultAccepted;
  }
  return mav::kResultDenied;  // param1 neither 0 nor 1
}

std::uint8_t Px4Emulation::set_mode(const mav::CommandLong& command, double now_s) {
  const std::optional<std::uint8_t> base_mode = small_whole(command.param1);
  const std::optional<std::uint8_t> main_mode = small_whole(command.param2);
  const std::optional<std::uint8_t> sub_mode = small_whole(command.param3);
  if (!base_mode || !main_mode || !sub_mode) return mav::kResultDenied;
  // Without the custom-mode flag PX4 reads the base mode's legacy flags, which aloft never sends.
  if ((*base_mode & mav::kModeFlagCustomModeEnabled) == 0) return mav::kResultUnsupported;
  if (*main_mode == mav::kPx4MainOffboard) {
    if (!streaming(now_s)) {
      status_text(mav::kSeverityWarning, "Offboard not available: no setpoint stream");
      return mav::kResultTemporarilyRejected;
    }
    enter(Px4Mode::offboard, now_s);
    return mav::kResultAccepted;
  }
  if (*main_mode == mav::kPx4MainAuto && *sub_mode == mav::kPx4SubAutoLoiter) {
    enter(Px4Mode::hold, now_s);
    return mav::kResultAccepted;
  }
  if (*main_mode == mav::kPx4MainAuto && *sub_mode == mav::kPx4SubAutoLand) return land(now_s);
  return mav::kResultUnsupported;
}

std::uint8_t Px4Emulation::land(double now_s) {
  enter(Px4Mode::land, now_s);
  if (in_air_) {
    // Altitude is not modelled: the vehicle is down at once, where it is, and the step about to
    // be flown tries the Simulator's finish there.
    in_air_ = false;
    landing_ = true;
    event(now_s, "landed");
  }
  if (armed_) {
    armed_ = false;
    event(now_s, "disarmed");
  }
  return mav::kResultAccepted;
}

bool Px4Emulation::streaming(double now_s) const {
  return stream_.latest_s && stream_.run_start_s &&
         now_s - *stream_.latest_s <= kMaxStreamGap_s + kTimeTolerance_s &&
         now_s - *stream_.run_start_s >= kStreamBeforeOffboard_s - kTimeTolerance_s;
}

bool Px4Emulation::payload_fresh(double now_s) const {
  return payload_target_ && payload_command_s_ &&
         now_s - *payload_command_s_ < options_.payload_timeout_s - kTimeTolerance_s;
}

void Px4Emulation::take_payload_command(const Command& command, double now_s) {
  payload_command_s_ = now_s;
  if (command.action == Action::classify)
    payload_target_ = command.target;
  else
    payload_target_.reset();
}

Command Px4Emulation::command_for_step(const Simulator& sim) {
  const double now_s = sim.time_s();
  if (mode_ == Px4Mode::offboard &&
      (!stream_.latest_s ||
       now_s - *stream_.latest_s >= options_.offboard_loss_timeout_s - kTimeTolerance_s)) {
    ++counts_.offboard_losses;
    enter(Px4Mode::hold, now_s, "offboard lost: HOLD");
    status_text(mav::kSeverityWarning, "Offboard control lost: HOLD");
  }
  if (armed_ && mode_ == Px4Mode::offboard && !in_air_ && !episode_over_) {
    in_air_ = true;
    event(now_s, "took off");
  }

  Command wanted;
  wanted.camera_heading_rad = sim.camera().heading_rad();  // unless a setpoint says otherwise
  if (landing_) {
    wanted.action = Action::finish;  // at the current position: no waypoints
    landing_ = false;
  } else if (!in_air_) {
    wanted.action = Action::hover;
  } else {
    if (mode_ == Px4Mode::offboard && setpoint_) {
      wanted.waypoints = {aloft_of_ned(setpoint_->north_m, setpoint_->east_m)};
      wanted.camera_heading_rad = heading_of_yaw(setpoint_->yaw_rad);
    }
    if (payload_fresh(now_s)) {
      wanted.action = Action::classify;
      wanted.target = *payload_target_;
    } else {
      wanted.action = wanted.waypoints.empty() ? Action::hover : Action::fly;
    }
  }
  if (!commanded_ || !same_request(wanted, last_command_)) {
    log_payload_change(wanted, now_s);
    wanted.sequence = last_command_.sequence + 1;
    last_command_ = std::move(wanted);
    commanded_ = true;
  }
  return last_command_;
}

void Px4Emulation::log_payload_change(const Command& wanted, double now_s) {
  const bool was_classifying = commanded_ && last_command_.action == Action::classify;
  if (wanted.action == Action::classify &&
      (!was_classifying || wanted.target != last_command_.target)) {
    const bool known =
        wanted.target >= 0 && static_cast<std::size_t>(wanted.target) < agent_ids_.size();
    event(now_s,
          "the payload classifies " + (known ? agent_ids_[static_cast<std::size_t>(wanted.target)]
                                             : "agent " + std::to_string(wanted.target)));
  } else if (wanted.action != Action::classify && was_classifying) {
    event(now_s, "the payload stops classifying");
  }
}

void Px4Emulation::report(const Simulator& sim) {
  const double now_s = sim.time_s();
  const bool ended_now = sim.ended() && !episode_over_;
  if (ended_now) {
    episode_over_ = true;
    event(now_s, sim.episode_end() == EpisodeEnd::finished ? "episode over: finished"
                                                           : "episode over: duration reached");
  }
  const auto due = [now_s](double& next_s, bool also_now) {
    if (!also_now && now_s < next_s - kTimeTolerance_s) return false;
    next_s = now_s + kTelemetryPeriod_s;
    return true;
  };
  const mav::Heartbeat beat = heartbeat();
  // A change of mode or arming is told at once (an offboard computer waits on it), the episode's
  // end too; otherwise at 1 Hz.
  if (due(next_heartbeat_s_,
          ended_now || !last_heartbeat_ || !same_state(beat, *last_heartbeat_))) {
    outgoing_.push_back(beat);
    last_heartbeat_ = beat;
  }
  const std::uint8_t landed_state = in_air_ ? mav::kLandedInAir : mav::kLandedOnGround;
  if (due(next_extended_state_s_, last_landed_state_ != landed_state)) {
    outgoing_.push_back(mav::ExtendedSysState{0, landed_state});
    last_landed_state_ = landed_state;
  }
  if (due(next_home_s_, false)) queue_home(now_s);

  const std::uint32_t boot_ms = time_boot_ms(now_s);
  const Vec2& position = sim.vehicle_position();
  const Vec2 velocity = sim.vehicle_velocity();
  const float down_m = in_air_ && setpoint_ ? setpoint_->down_m : 0.0f;
  // ATTITUDE before LOCAL_POSITION_NED: a bridge that reports the vehicle on each position (as
  // aloft-mavlink does) then gives this step's heading, not the step before's. PX4 streams
  // ATTITUDE faster than the position, so there too the newest attitude is never the older one.
  mav::Attitude attitude;
  attitude.time_boot_ms = boot_ms;
  attitude.yaw = static_cast<float>(yaw_of_heading(sim.camera().heading_rad()));
  outgoing_.push_back(attitude);
  mav::LocalPositionNed local;
  local.time_boot_ms = boot_ms;
  local.x = static_cast<float>(position.y());
  local.y = static_cast<float>(position.x());
  local.z = down_m;
  local.vx = static_cast<float>(velocity.y());
  local.vy = static_cast<float>(velocity.x());
  outgoing_.push_back(local);
  if (mode_ == Px4Mode::offboard && setpoint_) {
    mav::PositionTargetLocalNed target;
    target.time_boot_ms = boot_ms;
    target.x = setpoint_->north_m;
    target.y = setpoint_->east_m;
    target.z = setpoint_->down_m;
    target.yaw = setpoint_->yaw_rad;
    target.type_mask = mav::kPositionAndYaw;
    target.coordinate_frame = mav::kFrameLocalNed;
    outgoing_.push_back(target);
  }
}

std::vector<mav::Message> Px4Emulation::take_outgoing() { return std::exchange(outgoing_, {}); }
std::vector<Px4Event> Px4Emulation::take_events() { return std::exchange(events_, {}); }

void Px4Emulation::enter(Px4Mode mode, double now_s, const std::string& why) {
  if (mode_ == mode) return;
  mode_ = mode;
  event(now_s, why.empty() ? name_of(mode) : why);
}

void Px4Emulation::event(double now_s, std::string text) {
  events_.push_back({now_s, std::move(text)});
}

void Px4Emulation::status_text(std::uint8_t severity, std::string text) {
  mav::StatusText message;
  message.severity = severity;
  message.text = std::move(text);
  outgoing_.push_back(std::move(message));
}

void Px4Emulation::acknowledge(const mav::FrameHeader& header, std::uint16_t command,
                               std::uint8_t result) {
  mav::CommandAck ack;
  ack.command = command;
  ack.result = result;
  ack.target_system = header.system_id;
  ack.target_component = header.component_id;
  outgoing_.push_back(ack);
  if (result < counts_.commands_acked.size()) ++counts_.commands_acked[result];
}

void Px4Emulation::queue_home(double now_s) {
  mav::HomePosition home;
  home.x = static_cast<float>(home_.y());  // north
  home.y = static_cast<float>(home_.x());  // east
  home.z = 0.0f;
  home.time_usec = static_cast<std::uint64_t>(std::llround(std::max(0.0, now_s) * 1e6));
  outgoing_.push_back(home);
}

mav::Heartbeat Px4Emulation::heartbeat() const {
  mav::Heartbeat beat;
  beat.type = mav::kTypeQuadrotor;
  beat.autopilot = mav::kAutopilotPx4;
  beat.base_mode = static_cast<std::uint8_t>(mav::kModeFlagCustomModeEnabled |
                                             (armed_ ? mav::kModeFlagSafetyArmed : 0));
  beat.custom_mode = custom_mode_of(mode_);
  beat.system_status = armed_ ? mav::kStateActive : mav::kStateStandby;
  return beat;
}

}  // namespace aloft::sim_tool
