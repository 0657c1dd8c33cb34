// aloft-sim's autopilot: PX4 in offboard mode as a MAVLink offboard computer sees it
// (docs/vehicles.md, "aloft-sim's PX4 face"). It owns the vehicle's
// autopilot state (armed, mode, in the air or on the ground, the setpoint stream's history, the
// payload's classify intent) and turns the frames received into the Simulator's command of each
// step, the COMMAND_ACKs and STATUSTEXTs to send and, from the Simulator's state after a step,
// the telemetry due. Frames: its local NED origin is aloft's (0, 0), north = aloft +y, east =
// aloft +x. Time: sim seconds, passed in; time_boot_ms is the episode's time in ms.
// Pure: no sockets, no clocks (mavlink_live.cpp owns the link). One thread.
#pragma once

#include "aloft/sim/command.hpp"
#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario.hpp"

#include "frame.hpp"
#include "messages.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::sim_tool {

struct Px4EmulationOptions {
  // COM_OF_LOSS_T: sim seconds without a setpoint after which OFFBOARD falls back to HOLD.
  double offboard_loss_timeout_s = 1.0;
  // Sim seconds a classify intent of the payload (an ALOFT_COMMAND) stays fresh.
  double payload_timeout_s = 0.5;
  std::uint8_t system_id = 1;
  std::uint8_t component_id = 1;
};

// PX4's navigation states the emulation has: AUTO.LOITER ("Hold"), OFFBOARD and AUTO.LAND.
enum class Px4Mode { hold, offboard, land };
std::uint32_t custom_mode_of(Px4Mode mode);
const char* name_of(Px4Mode mode);

// Why a SET_POSITION_TARGET_LOCAL_NED was refused (and then changes nothing). A setpoint is
// taken when its type_mask gives the position and the yaw (their ignore bits clear) and is no
// PX4 setpoint type; velocity, acceleration and yaw rate may be given too, as feed-forward (PX4
// adds them to its position control), but the model's vehicle ignores them: it flies straight to
// the position at the mission's speed.
enum class SetpointRefusal : std::size_t {
  addressed_elsewhere,   // target system (or component) neither 0 nor this autopilot's
  not_local_ned,         // coordinate_frame other than MAV_FRAME_LOCAL_NED
  not_position_and_yaw,  // type_mask ignores x, y, z or yaw
  px4_setpoint_type,     // type_mask bits 12-15: PX4's takeoff, land, loiter or idle setpoint
  not_finite,            // x, y, z or yaw NaN or infinite
};
inline constexpr std::size_t kSetpointRefusalKinds = 5;
const char* describe(SetpointRefusal refusal);

struct Px4EmulationCounts {
  long setpoints_taken = 0;
  std::array<long, kSetpointRefusalKinds> setpoints_refused{};  // by SetpointRefusal
  // COMMAND_ACKs sent, by MAV_RESULT (accepted, temporarily rejected, denied, unsupported,
  // failed).
  std::array<long, 5> commands_acked{};
  long commands_elsewhere = 0;  // COMMAND_LONGs for another system or component: not answered
  long offboard_losses = 0;

  long setpoints_refused_total() const;
};

// A change of the autopilot's state, for the log: "armed", "OFFBOARD", "offboard lost: HOLD",
// "took off", "landed", "the payload classifies t1", ...
struct Px4Event {
  double time_s = 0.0;
  std::string text;
};

// The mapping of the face's frames (+x east, +y north: a bearing of 90 degrees): NED (north, east)
// = aloft (y, x), and yaw = pi/2 - heading, wrapped to (-pi, pi]; the same formula maps back.
Vec2 aloft_of_ned(double north_m, double east_m);
double heading_of_yaw(double yaw_rad);
double yaw_of_heading(double heading_rad);

class Px4Emulation {
 public:
  // Copies what it needs of `mission` (the start, which is home; the agents' ids, for the log).
  explicit Px4Emulation(const Mission& mission, Px4EmulationOptions options = {});

  // One frame received at sim time now_s (the time of the step about to be flown). Answers go to
  // the outgoing queue at once.
  void receive(const mavlink::FrameHeader& header, const mavlink::Message& message, double now_s);
  // The payload's latest valid ALOFT_COMMAND at now_s: a classify intent while it is fresh.
  void take_payload_command(const Command& command, double now_s);

  // The command the Simulator flies in the step starting now (sim.time_s()): first the offboard
  // loss rule and take-off, then the motion of the mode with the payload's action. The sequence
  // id changes only when what is asked changes.
  Command command_for_step(const Simulator& sim);
  // The telemetry due at sim.time_s(), after a step (and once before the first).
  void report(const Simulator& sim);

  // What to send, in order, since the last call.
  std::vector<mavlink::Message> take_outgoing();
  std::vector<Px4Event> take_events();

  bool armed() const { return armed_; }
  bool in_air() const { return in_air_; }
  Px4Mode mode() const { return mode_; }
  bool payload_fresh(double now_s) const;
  const Px4EmulationCounts& counts() const { return counts_; }
  const Px4EmulationOptions& options() const { return options_; }

 private:
  struct Setpoint {
    float north_m = 0, east_m = 0, down_m = 0, yaw_rad = 0;
  };
  struct StreamHistory {
    std::optional<double> run_start_s;  // the first setpoint of the unbroken run
    std::optional<double> latest_s;
  };

  // Target 0 is everyone (a broadcast), as in PX4.
  bool addressed_to_us(std::uint8_t target_system, std::uint8_t target_component) const;
  std::optional<SetpointRefusal> refusal_of(
      const mavlink::SetPositionTargetLocalNed& setpoint) const;
  void on_setpoint(const mavlink::SetPositionTargetLocalNed& setpoint, double now_s);
  void log_payload_change(const Command& wanted, double now_s);
  void on_command(const mavlink::FrameHeader& header, const mavlink::CommandLong& command,
                  double now_s);
  std::uint8_t arm_disarm(const mavlink::CommandLong& command, double now_s);
  std::uint8_t set_mode(const mavlink::CommandLong& command, double now_s);
  std::uint8_t land(double now_s);
  bool streaming(double now_s) const;
  void enter(Px4Mode mode, double now_s, const std::string& why = "");
  void event(double now_s, std::string text);
  void status_text(std::uint8_t severity, std::string text);
  void acknowledge(const mavlink::FrameHeader& header, std::uint16_t command, std::uint8_t result);
  void queue_home(double now_s);
  mavlink::Heartbeat heartbeat() const;

  Vec2 home_;  // aloft coordinates of the mission's start
  std::vector<std::string> agent_ids_;
  Px4EmulationOptions options_;

  bool armed_ = false;
  bool in_air_ = false;
  bool landing_ = false;  // landed by a command: this step tries the Simulator's finish
  bool episode_over_ = false;
  Px4Mode mode_ = Px4Mode::hold;
  StreamHistory stream_;
  std::optional<Setpoint> setpoint_;  // the latest taken
  std::optional<int> payload_target_;
  std::optional<double> payload_command_s_;

  Command last_command_;  // the last one handed to the Simulator
  bool commanded_ = false;

  double next_heartbeat_s_ = 0.0, next_extended_state_s_ = 0.0, next_home_s_ = 0.0;
  std::optional<mavlink::Heartbeat> last_heartbeat_;
  std::optional<std::uint8_t> last_landed_state_;

  std::vector<mavlink::Message> outgoing_;
  std::vector<Px4Event> events_;
  Px4EmulationCounts counts_;
};

}  // namespace aloft::sim_tool
