// aloft-mavlink as a real process (ctest label `integration`): this test plays a minimal
// autopilot over a real UDP link (mavlink::open_link "udpout:127.0.0.1:PORT" to the bridge's
// "udp:127.0.0.1:PORT", framing by the real codec) and aloftd's side of a private LCM bus (udpm,
// ttl=0, a port per test): it publishes ALOFT_MISSION (config/scenarios/default.yaml) and
// ALOFT_COMMAND, and reads ALOFT_VEHICLE_STATE and ALOFT_MAVLINK_STATUS. The bridge runs at time
// scale 1, so its bridge seconds are wall seconds.
//
// The autopilot's local NED frame is aloft-sim's: its origin is aloft's (0, 0), north = aloft y,
// east = aloft x, and its home is the mission's start, aloft (10, 10) = NED (10, 10, 0). So with
// the bridge's defaults (origin home, bearing 90) aloft (x, y) is NED (y, x) and a heading h is
// the yaw pi/2 - h.
#include "hil_support.hpp"

#include "aloft/mavlink_status_t.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/command_message.hpp"
#include "bridge/mission_message.hpp"
#include "frame.hpp"
#include "lcm_codec.hpp"
#include "link.hpp"
#include "messages.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <csignal>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace aloft::hil {
namespace {

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = MAVLINK_BRIDGE_WORK_DIR;
constexpr double kPi = std::numbers::pi;

std::uint64_t signature_now() { return bus::timestamp_of_unix_us(bus::system_unix_us()); }

bus::BusKey key_of(std::uint8_t fill) {
  std::array<std::uint8_t, bus::kKeySize_bytes> bytes{};
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(fill + i);
  return bus::BusKey(bytes);
}

// A key file the bridge accepts (mode 0600), holding key_of(fill).
std::string write_key_file(const std::string& path, std::uint8_t fill) {
  const bus::BusKey key = key_of(fill);
  ::unlink(path.c_str());
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  EXPECT_GE(fd, 0) << path;
  if (fd >= 0) {
    EXPECT_EQ(::write(fd, key.bytes().data(), key.bytes().size()),
              static_cast<ssize_t>(key.bytes().size()));
    ::close(fd);
  }
  return path;
}

const std::uint32_t kHoldMode =
    mavlink::px4_custom_mode(mavlink::kPx4MainAuto, mavlink::kPx4SubAutoLoiter);
const std::uint32_t kOffboardMode = mavlink::px4_custom_mode(mavlink::kPx4MainOffboard);

struct TimedSetpoint {
  double wall_s = 0.0;
  mavlink::SetPositionTargetLocalNed setpoint;
};
struct TimedCommand {
  double wall_s = 0.0;
  mavlink::CommandLong command;
};

// The autopilot's side: PX4 in miniature. Heartbeats at 1 Hz (HOLD, armed, until told
// otherwise), LOCAL_POSITION_NED and ATTITUDE at 20 Hz from where it is told the vehicle is,
// HOME_POSITION at 1 Hz and on request; every COMMAND_LONG recorded and accepted (DO_SET_MODE
// changes the mode it reports), every setpoint recorded. Its own thread, from construction to
// destruction.
class FakeAutopilot {
 public:
  FakeAutopilot(int port, std::optional<bus::BusKey> key)
      : writer_(1, mavlink::kComponentAutopilot,
                key ? std::optional<mavlink::SigningIdentity>({*key, 1}) : std::nullopt),
        parser_(key) {
    mavlink::LinkOpening opened = mavlink::open_link("udpout:127.0.0.1:" + std::to_string(port));
    if (!opened.link) throw std::runtime_error("FakeAutopilot: " + opened.error);
    link_ = std::move(opened.link);
    start_wall_s_ = wall_now_s();
    thread_ = std::thread([this] { serve(); });
  }
  ~FakeAutopilot() {
    stop_.store(true);
    thread_.join();
  }

  // Where the vehicle is, NED metres and m/s, and its yaw.
  void place(double north, double east, double v_north = 0.0, double v_east = 0.0,
             double yaw = 0.0) {
    const std::lock_guard lock(mutex_);
    north_ = north;
    east_ = east;
    v_north_ = v_north;
    v_east_ = v_east;
    yaw_ = yaw;
  }
  void set_mode(std::uint32_t custom_mode) {
    const std::lock_guard lock(mutex_);
    custom_mode_ = custom_mode;
  }
  // Stops (and resumes) the telemetry, heartbeats included.
  void set_silent(bool silent) { silent_.store(silent); }

  // Bytes as they are, on the autopilot's own socket (the bridge's confirmed peer).
  void send_raw(const std::vector<std::uint8_t>& bytes) {
    const std::lock_guard lock(send_mutex_);
    link_->send(bytes);
  }

  std::vector<TimedSetpoint> setpoints() const {
    const std::lock_guard lock(mutex_);
    return setpoints_;
  }
  std::vector<TimedCommand> commands() const {
    const std::lock_guard lock(mutex_);
    return commands_;
  }
  std::vector<TimedCommand> set_modes() const {
    std::vector<TimedCommand> out;
    for (const TimedCommand& c : commands())
      if (c.command.command == mavlink::kCommandDoSetMode) out.push_back(c);
    return out;
  }
  // The autopilot's clock (time_boot_ms) of the last LOCAL_POSITION_NED it sent.
  std::uint32_t last_time_boot_ms() const { return last_time_boot_ms_.load(); }

 private:
  void send(const mavlink::Message& message) {
    const std::lock_guard lock(send_mutex_);
    link_->send(writer_.write(message, signature_now()));
  }

  std::uint32_t boot_ms() const {
    return static_cast<std::uint32_t>(1000.0 * (wall_now_s() - start_wall_s_));
  }

  void serve() {
    std::array<std::uint8_t, 2048> buffer{};
    double next_position_s = 0.0, next_heartbeat_s = 0.0, next_home_s = 0.0;
    while (!stop_.load()) {
      const long got = link_->receive(buffer, 5);
      if (got > 0) {
        parser_.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(got)),
                     signature_now(), [this](const mavlink::ReceivedFrame& frame) { on(frame); });
      }
      const double now = wall_now_s();
      if (silent_.load()) continue;
      if (now >= next_heartbeat_s) {
        send_heartbeat();
        next_heartbeat_s = now + 1.0;
      }
      if (now >= next_position_s) {
        send_position();
        next_position_s = now + 0.05;
      }
      if (now >= next_home_s) {
        send_home();
        next_home_s = now + 1.0;
      }
    }
  }

  void send_heartbeat() {
    mavlink::Heartbeat heartbeat;
    heartbeat.type = mavlink::kTypeQuadrotor;
    heartbeat.autopilot = mavlink::kAutopilotPx4;
    heartbeat.base_mode = mavlink::kModeFlagCustomModeEnabled | mavlink::kModeFlagSafetyArmed;
    heartbeat.system_status = mavlink::kStateActive;
    {
      const std::lock_guard lock(mutex_);
      heartbeat.custom_mode = custom_mode_;
    }
    send(heartbeat);
  }

  void send_position() {
    mavlink::LocalPositionNed position;
    mavlink::Attitude attitude;
    position.time_boot_ms = attitude.time_boot_ms = boot_ms();
    {
      const std::lock_guard lock(mutex_);
      position.x = static_cast<float>(north_);
      position.y = static_cast<float>(east_);
      position.z = -20.0f;
      position.vx = static_cast<float>(v_north_);
      position.vy = static_cast<float>(v_east_);
      attitude.yaw = static_cast<float>(yaw_);
    }
    send(attitude);
    send(position);
    last_time_boot_ms_.store(position.time_boot_ms);
  }

  void send_home() {
    mavlink::HomePosition home;
    home.x = 10.0f;  // aloft (10, 10), the mission's start
    home.y = 10.0f;
    home.z = 0.0f;
    send(home);
  }

  void on(const mavlink::ReceivedFrame& frame) {
    if (const auto* setpoint = std::get_if<mavlink::SetPositionTargetLocalNed>(&frame.message)) {
      const std::lock_guard lock(mutex_);
      setpoints_.push_back({wall_now_s(), *setpoint});
    } else if (const auto* command = std::get_if<mavlink::CommandLong>(&frame.message)) {
      {
        const std::lock_guard lock(mutex_);
        commands_.push_back({wall_now_s(), *command});
        if (command->command == mavlink::kCommandDoSetMode)
          custom_mode_ = mavlink::px4_custom_mode(static_cast<std::uint8_t>(command->param2),
                                                  static_cast<std::uint8_t>(command->param3));
      }
      if (command->command == mavlink::kCommandRequestMessage) send_home();
      mavlink::CommandAck ack;
      ack.command = command->command;
      ack.result = mavlink::kResultAccepted;
      ack.target_system = frame.header.system_id;
      ack.target_component = frame.header.component_id;
      send(ack);
      if (command->command == mavlink::kCommandDoSetMode) send_heartbeat();
    }
  }

  mavlink::FrameWriter writer_;
  mavlink::FrameParser parser_;
  std::unique_ptr<mavlink::Link> link_;
  double start_wall_s_ = 0.0;
  std::mutex send_mutex_;
  mutable std::mutex mutex_;
  double north_ = 10.0, east_ = 10.0, v_north_ = 0.0, v_east_ = 0.0, yaw_ = 0.0;
  std::uint32_t custom_mode_ = kHoldMode;
  std::vector<TimedSetpoint> setpoints_;
  std::vector<TimedCommand> commands_;
  std::atomic<std::uint32_t> last_time_boot_ms_{0};
  std::atomic<bool> silent_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

// aloftd's side of the bus: the mission every second and, while told to, one command every
// 0.05 s (the same sequence id until the command is changed, as aloftd's executor does).
class GroundSide {
 public:
  GroundSide(BusProbe& probe, const Mission& mission) : probe_(probe), mission_(mission) {
    thread_ = std::thread([this] { serve(); });
  }
  ~GroundSide() {
    stop_.store(true);
    thread_.join();
  }
  void command(const Command& command) {
    const std::lock_guard lock(mutex_);
    command_ = command;
  }
  void stop_commands() {
    const std::lock_guard lock(mutex_);
    command_.reset();
  }
  // Wall time of the last command published.
  double last_command_wall_s() const { return last_command_wall_s_.load(); }

 private:
  void serve() {
    double next_mission_s = 0.0;
    while (!stop_.load()) {
      const double now = wall_now_s();
      if (now >= next_mission_s) {
        probe_.publish_raw("ALOFT_MISSION", bus::encode(bridge::to_message(mission_, 1)));
        next_mission_s = now + 1.0;
      }
      std::optional<Command> command;
      {
        const std::lock_guard lock(mutex_);
        command = command_;
      }
      if (command) {
        probe_.publish_raw("ALOFT_COMMAND", bus::encode(bridge::to_message(*command, mission_, 1)));
        last_command_wall_s_.store(wall_now_s());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }

  BusProbe& probe_;
  const Mission& mission_;
  std::mutex mutex_;
  std::optional<Command> command_;
  std::atomic<double> last_command_wall_s_{0.0};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

Mission default_mission() {
  const ScenarioLoadResult loaded = load_scenario_file(kSource + "/config/scenarios/default.yaml");
  EXPECT_TRUE(loaded.scenario.has_value());
  return loaded.scenario ? loaded.scenario->mission : Mission{};
}

Command fly_to(std::uint64_t sequence, Vec2 waypoint, double heading_rad) {
  Command command;
  command.sequence = sequence;
  command.action = Action::fly;
  command.waypoints = {waypoint};
  command.camera_heading_rad = heading_rad;
  return command;
}

// The bridge on `lcm_port` and `mavlink_port`, with more arguments after.
std::unique_ptr<ChildProcess> start_bridge(int lcm_port, int mavlink_port, const std::string& tag,
                                           const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{ALOFT_MAVLINK_PATH, "--link",
                                "udp:127.0.0.1:" + std::to_string(mavlink_port), "--lcm-url",
                                url_of(lcm_port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-bridge");
}

bool setpoint_is(const mavlink::SetPositionTargetLocalNed& s, double north, double east) {
  return std::abs(s.x - north) < 1e-3 && std::abs(s.y - east) < 1e-3;
}

TEST(MavlinkBridge, AFlyCommandsWaypointIsTheNedSetpointAndTheVehicleComesBackInAloftsFrame) {
  const int lcm_port = 7761, mavlink_port = 14761;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  auto bridge = start_bridge(lcm_port, mavlink_port, "fly");
  FakeAutopilot autopilot(mavlink_port, std::nullopt);
  // Hovering east-north-east of the start: NED (25, 40) is aloft (40, 25); moving 3 m/s north
  // and 4 m/s east; yaw 0.2 rad.
  autopilot.place(25.0, 40.0, 3.0, 4.0, 0.2);
  GroundSide ground(probe, mission);
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));

  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto setpoints = autopilot.setpoints();
        return !setpoints.empty() && setpoint_is(setpoints.back().setpoint, 30.0, 50.0);
      },
      15.0))
      << bridge->stderr_text();
  const mavlink::SetPositionTargetLocalNed s = autopilot.setpoints().back().setpoint;
  EXPECT_NEAR(s.x, 30.0, 1e-4);   // north = aloft y
  EXPECT_NEAR(s.y, 50.0, 1e-4);   // east = aloft x
  EXPECT_NEAR(s.z, -20.0, 1e-4);  // 20 m above a home at z 0
  EXPECT_NEAR(s.yaw, kPi / 2.0 - 0.3, 1e-5);
  EXPECT_EQ(s.type_mask, mavlink::kPositionAndYaw);
  EXPECT_EQ(s.coordinate_frame, mavlink::kFrameLocalNed);
  EXPECT_EQ(s.target_system, 1);
  EXPECT_EQ(s.target_component, 1);

  // LOCAL_POSITION_NED back as ALOFT_VEHICLE_STATE, in aloft's frame, on the autopilot's clock.
  ASSERT_TRUE(BusProbe::wait_for([&] { return probe.vehicles().size() >= 5; }, 5.0));
  const std::uint32_t boot_ms_now = autopilot.last_time_boot_ms();
  const vehicle_state_t state = probe.vehicles().back().state;
  EXPECT_NEAR(state.x_m, 40.0, 1e-4);
  EXPECT_NEAR(state.y_m, 25.0, 1e-4);
  EXPECT_NEAR(state.vx_mps, 4.0, 1e-4);
  EXPECT_NEAR(state.vy_mps, 3.0, 1e-4);
  EXPECT_NEAR(state.camera_heading_rad, kPi / 2.0 - 0.2, 1e-5);
  EXPECT_EQ(state.mode, vehicle_state_t::MODE_FLYING);
  EXPECT_FALSE(state.episode_over);
  // Its sim time is a time_boot_ms / 1000 the autopilot sent: at most a step behind the last.
  EXPECT_NEAR(state.sim_time_s, boot_ms_now / 1000.0, 0.2);
  EXPECT_NEAR(state.sim_time_s * 1000.0, std::round(state.sim_time_s * 1000.0), 1e-6);
  // One state per LOCAL_POSITION_NED: the clock never goes back.
  const std::vector<TimedVehicle> states = probe.vehicles();
  for (std::size_t i = 1; i < states.size(); ++i)
    EXPECT_GT(states[i].state.sim_time_s, states[i - 1].state.sim_time_s);

  // Not configured to ask for OFFBOARD, nor to arm: nothing is asked of the vehicle.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  for (const TimedCommand& c : autopilot.commands())
    EXPECT_EQ(c.command.command, mavlink::kCommandRequestMessage) << c.command.command;
  bridge->send(SIGTERM);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  const std::string log = bridge->stderr_text();
  EXPECT_NE(log.find("mission 'default' installed"), std::string::npos) << log;
  EXPECT_NE(log.find("home position known"), std::string::npos) << log;
  EXPECT_NE(log.find("mapping: aloft (10, 10) is NED (10.00, 10.00)"), std::string::npos) << log;
  EXPECT_NE(log.find("vehicle heard: mode HOLD, armed"), std::string::npos) << log;
  EXPECT_NE(log.find("streaming setpoints"), std::string::npos) << log;
  EXPECT_NE(log.find("not OFFBOARD: nothing to hand back"), std::string::npos) << log;
}

TEST(MavlinkBridge, SetpointsStreamAtTheConfiguredRate) {
  const int lcm_port = 7762, mavlink_port = 14762;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  auto bridge = start_bridge(lcm_port, mavlink_port, "rate", {"--set", "setpoint_rate_hz=25"});
  FakeAutopilot autopilot(mavlink_port, std::nullopt);
  GroundSide ground(probe, mission);
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  ASSERT_TRUE(BusProbe::wait_for([&] { return autopilot.setpoints().size() >= 10; }, 15.0))
      << bridge->stderr_text();
  // A window of 4 s, well after the start. The bridge sends on an absolute schedule of period
  // 1/25 s (and once more at a new command id: none comes here), so 4 s hold 100 setpoints, +-1
  // for where the window's edges fall. Below that, a stall of the machine longer than a period
  // makes the bridge start its schedule anew and lose the periods missed: 10 % is allowed for
  // that on a loaded 2-core machine; above, nothing.
  const double window_s = 4.0;
  const double from = wall_now_s() + 0.5;
  std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(from + window_s + 0.2))));
  long count = 0;
  for (const TimedSetpoint& s : autopilot.setpoints())
    if (s.wall_s >= from && s.wall_s < from + window_s) ++count;
  const double expected = 25.0 * window_s;
  EXPECT_LE(count, expected + 1) << bridge->stderr_text();
  EXPECT_GE(count, 0.9 * expected - 1) << bridge->stderr_text();
  // The status says the same, over its own 1 s period.
  const std::optional<mavlink_status_t> last = probe.last_mavlink_status();
  ASSERT_TRUE(last.has_value());
  EXPECT_NEAR(last->setpoint_rate_hz, 25.0, 3.0);
  EXPECT_TRUE(last->vehicle_heard);
  EXPECT_EQ(last->autopilot, "px4");
  EXPECT_EQ(last->vehicle_mode, "HOLD");
  EXPECT_FALSE(last->offboard);
  EXPECT_TRUE(last->armed);
  EXPECT_EQ(last->bridge_state, "streaming");
  EXPECT_GE(last->setpoints_sent, count);
  EXPECT_GT(last->frames_received, 100);
  EXPECT_GT(last->frames_sent, last->setpoints_sent);  // heartbeats too
  EXPECT_GE(last->command_age_s, 0.0);
  EXPECT_LT(last->command_age_s, 0.5);
  EXPECT_GE(last->telemetry_age_s, 0.0);
  EXPECT_LT(last->telemetry_age_s, 0.5);
  EXPECT_NE(last->link.find("udp:127.0.0.1:14762"), std::string::npos) << last->link;
  // Another system's valid frames, from another socket, do not become the bridge's peer: the
  // stream stays with the autopilot.
  mavlink::LinkOpening other = mavlink::open_link("udpout:127.0.0.1:14762");
  ASSERT_TRUE(other.link) << other.error;
  mavlink::FrameWriter ground_station(42, 190);
  mavlink::Heartbeat heartbeat;
  heartbeat.type = mavlink::kTypeGcs;
  heartbeat.autopilot = mavlink::kAutopilotInvalid;
  for (int i = 0; i < 3; ++i) other.link->send(ground_station.write(heartbeat));
  const std::size_t before = autopilot.setpoints().size();
  std::array<std::uint8_t, 2048> buffer{};
  long other_got = 0;
  for (int i = 0; i < 25; ++i) other_got += std::max(0L, other.link->receive(buffer, 20));
  EXPECT_EQ(other_got, 0);
  EXPECT_GE(autopilot.setpoints().size(), before + 5);
  bridge->send(SIGINT);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
}

TEST(MavlinkBridge, CommandsStoppingMakeTheSetpointAHoldWithinTheCommandTimeout) {
  const int lcm_port = 7763, mavlink_port = 14763;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  auto bridge = start_bridge(lcm_port, mavlink_port, "loss");
  FakeAutopilot autopilot(mavlink_port, std::nullopt);
  autopilot.set_mode(kOffboardMode);  // the pilot switched: the bridge is flying it
  autopilot.place(20.0, 30.0);        // aloft (30, 20), on its way
  GroundSide ground(probe, mission);
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = autopilot.setpoints();
        return s.size() >= 20 && setpoint_is(s.back().setpoint, 30.0, 50.0);
      },
      15.0))
      << bridge->stderr_text();
  ground.stop_commands();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const double last_command_s = ground.last_command_wall_s();
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = autopilot.setpoints();
        return setpoint_is(s.back().setpoint, 20.0, 30.0);
      },
      3.0))
      << bridge->stderr_text();
  double hold_s = 0.0;
  for (const TimedSetpoint& s : autopilot.setpoints()) {
    if (s.wall_s > last_command_s && setpoint_is(s.setpoint, 20.0, 30.0)) {
      hold_s = s.wall_s;
      break;
    }
  }
  // command_timeout_s 0.5 after the last command, and within a setpoint period (0.05 s) and the
  // machine's scheduling (0.2 s allowed) of it; never before.
  EXPECT_GE(hold_s - last_command_s, 0.45);
  EXPECT_LE(hold_s - last_command_s, 0.5 + 0.05 + 0.2);
  // The stream goes on (the vehicle stays in OFFBOARD, holding), the yaw kept.
  std::this_thread::sleep_for(std::chrono::milliseconds(1200));
  const auto setpoints = autopilot.setpoints();
  EXPECT_TRUE(setpoint_is(setpoints.back().setpoint, 20.0, 30.0));
  EXPECT_NEAR(setpoints.back().setpoint.yaw, kPi / 2.0 - 0.3, 1e-5);
  EXPECT_GT(setpoints.back().wall_s, wall_now_s() - 0.2);
  EXPECT_TRUE(autopilot.set_modes().empty());  // well before handback_after_s (10 s)
  const std::optional<mavlink_status_t> last = probe.last_mavlink_status();
  ASSERT_TRUE(last.has_value());
  EXPECT_EQ(last->bridge_state.rfind("holding: no command for", 0), 0u) << last->bridge_state;
  EXPECT_TRUE(last->offboard);
  EXPECT_EQ(probe.vehicles().back().state.mode, vehicle_state_t::MODE_HOVERING);
  // Commands come back: followed again.
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  EXPECT_TRUE(BusProbe::wait_for(
      [&] { return setpoint_is(autopilot.setpoints().back().setpoint, 30.0, 50.0); }, 3.0));
  bridge->send(SIGTERM);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  const std::string log = bridge->stderr_text();
  EXPECT_NE(log.find("no command for 0.5 s: holding where the vehicle is"), std::string::npos)
      << log;
  EXPECT_NE(log.find("commands again after"), std::string::npos) << log;
  // On SIGTERM from OFFBOARD it hands the vehicle back: HOLD (4, 3).
  const std::vector<TimedCommand> modes = autopilot.set_modes();
  ASSERT_EQ(modes.size(), 1u);
  EXPECT_EQ(modes[0].command.param2, 4.0f);
  EXPECT_EQ(modes[0].command.param3, 3.0f);
}

TEST(MavlinkBridge, ItAsksForOffboardOnlyWhenConfiguredOrSignalled) {
  const Mission mission = default_mission();
  {
    // Not configured: streaming for 4 s, nothing asked; SIGUSR1: asked at once.
    const int lcm_port = 7764, mavlink_port = 14764;
    BusProbe probe(url_of(lcm_port));
    auto bridge = start_bridge(lcm_port, mavlink_port, "offboard-off");
    FakeAutopilot autopilot(mavlink_port, std::nullopt);
    GroundSide ground(probe, mission);
    ground.command(fly_to(1, {50.0, 30.0}, 0.3));
    ASSERT_TRUE(BusProbe::wait_for([&] { return autopilot.setpoints().size() >= 5; }, 15.0))
        << bridge->stderr_text();
    std::this_thread::sleep_for(std::chrono::seconds(4));
    EXPECT_TRUE(autopilot.set_modes().empty());
    bridge->send(SIGUSR1);
    ASSERT_TRUE(BusProbe::wait_for([&] { return !autopilot.set_modes().empty(); }, 3.0))
        << bridge->stderr_text();
    const mavlink::CommandLong asked = autopilot.set_modes().front().command;
    EXPECT_EQ(asked.param1, 1.0f);
    EXPECT_EQ(asked.param2, 6.0f);
    EXPECT_EQ(asked.param3, 0.0f);
    bridge->send(SIGTERM);
    EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
    EXPECT_NE(bridge->stderr_text().find("asked for OFFBOARD (SIGUSR1)"), std::string::npos);
  }
  {
    // Configured: asked once, after 1 s of streaming; accepted, the bridge follows.
    const int lcm_port = 7765, mavlink_port = 14765;
    BusProbe probe(url_of(lcm_port));
    auto bridge = start_bridge(lcm_port, mavlink_port, "offboard-on",
                               {"--set", "vehicle.request_offboard=true"});
    FakeAutopilot autopilot(mavlink_port, std::nullopt);
    GroundSide ground(probe, mission);
    ground.command(fly_to(1, {50.0, 30.0}, 0.3));
    ASSERT_TRUE(BusProbe::wait_for([&] { return !autopilot.set_modes().empty(); }, 15.0))
        << bridge->stderr_text();
    const std::vector<TimedSetpoint> setpoints = autopilot.setpoints();
    ASSERT_FALSE(setpoints.empty());
    const TimedCommand asked = autopilot.set_modes().front();
    EXPECT_EQ(asked.command.param2, 6.0f);
    EXPECT_GE(asked.wall_s - setpoints.front().wall_s, 1.0 - 0.05);  // the stream came first
    ASSERT_TRUE(BusProbe::wait_for(
        [&] {
          const std::optional<mavlink_status_t> last = probe.last_mavlink_status();
          return last && last->offboard && last->bridge_state == "following";
        },
        5.0))
        << bridge->stderr_text();
    std::this_thread::sleep_for(std::chrono::seconds(2));
    EXPECT_EQ(autopilot.set_modes().size(), 1u);  // once
    bridge->send(SIGTERM);
    EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
    const std::vector<TimedCommand> modes = autopilot.set_modes();
    ASSERT_EQ(modes.size(), 2u);
    EXPECT_EQ(modes[1].command.param2, 4.0f);  // handed back on exit
    EXPECT_EQ(modes[1].command.param3, 3.0f);
    const std::string log = bridge->stderr_text();
    EXPECT_NE(log.find("vehicle.request_offboard: asking for OFFBOARD once"), std::string::npos)
        << log;
    EXPECT_NE(log.find("OFFBOARD: DO_SET_MODE ACCEPTED"), std::string::npos) << log;
    EXPECT_NE(log.find("vehicle mode HOLD -> OFFBOARD"), std::string::npos) << log;
    EXPECT_NE(log.find("stopping: handing the vehicle back"), std::string::npos) << log;
  }
}

TEST(MavlinkBridge, AFinishInsideAFinishAreaLandsAndReportsFinished) {
  const int lcm_port = 7767, mavlink_port = 14767;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  auto bridge = start_bridge(lcm_port, mavlink_port, "finish");
  FakeAutopilot autopilot(mavlink_port, std::nullopt);
  autopilot.set_mode(kOffboardMode);
  autopilot.place(160.0, 180.0);  // aloft (180, 160): 10 m short of the finish area [170, 190]
  GroundSide ground(probe, mission);
  Command finish = fly_to(1, {180.0, 180.0}, 0.0);
  finish.action = Action::finish;
  ground.command(finish);
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = autopilot.setpoints();
        return !s.empty() && setpoint_is(s.back().setpoint, 180.0, 180.0);
      },
      15.0))
      << bridge->stderr_text();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto lands = [&] {
    long count = 0;
    for (const TimedCommand& c : autopilot.commands())
      if (c.command.command == mavlink::kCommandNavLand) ++count;
    return count;
  };
  EXPECT_EQ(lands(), 0);  // outside: no land
  EXPECT_EQ(probe.vehicles().back().state.mode, vehicle_state_t::MODE_FLYING);
  autopilot.place(171.0, 180.0);  // inside
  ASSERT_TRUE(BusProbe::wait_for([&] { return lands() >= 1; }, 3.0)) << bridge->stderr_text();
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto v = probe.vehicles();
        return !v.empty() && v.back().state.mode == vehicle_state_t::MODE_FINISHED;
      },
      3.0))
      << bridge->stderr_text();
  EXPECT_TRUE(probe.vehicles().back().state.episode_over);
  // Taken at once: one land, and the stream stops.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const std::size_t streamed = autopilot.setpoints().size();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(autopilot.setpoints().size(), streamed);
  EXPECT_EQ(lands(), 1);
  bridge->send(SIGTERM);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  const std::string log = bridge->stderr_text();
  EXPECT_NE(log.find("FINISH: the vehicle is inside a finish area at (180.0, 171.0)"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("asking for LAND (NAV_LAND)"), std::string::npos) << log;
  EXPECT_NE(log.find("LAND: NAV_LAND ACCEPTED"), std::string::npos) << log;
  EXPECT_NE(log.find("finished: the vehicle lands where it is"), std::string::npos) << log;
  // No HOLD on exit: it would stop the landing.
  EXPECT_TRUE(autopilot.set_modes().empty());
  EXPECT_NE(log.find("stopping: the vehicle landed at the finish: nothing to hand back"),
            std::string::npos)
      << log;
}

TEST(MavlinkBridge, ItsFailsafesHandTheVehicleBackToHold) {
  const int lcm_port = 7768, mavlink_port = 14768;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  auto bridge = start_bridge(lcm_port, mavlink_port, "handback", {"--set", "handback_after_s=1.5"});
  FakeAutopilot autopilot(mavlink_port, std::nullopt);
  autopilot.set_mode(kOffboardMode);
  GroundSide ground(probe, mission);
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  ASSERT_TRUE(BusProbe::wait_for([&] { return autopilot.setpoints().size() >= 10; }, 15.0))
      << bridge->stderr_text();
  // Commands gone for 1.5 s: HOLD, and the stream stops.
  ground.stop_commands();
  ASSERT_TRUE(BusProbe::wait_for([&] { return !autopilot.set_modes().empty(); }, 4.0))
      << bridge->stderr_text();
  const TimedCommand hold = autopilot.set_modes().front();
  EXPECT_EQ(hold.command.param2, 4.0f);
  EXPECT_EQ(hold.command.param3, 3.0f);
  EXPECT_GE(hold.wall_s - ground.last_command_wall_s(), 1.5 - 0.1);
  EXPECT_LE(hold.wall_s - ground.last_command_wall_s(), 1.5 + 0.5);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const std::size_t streamed = autopilot.setpoints().size();
  std::this_thread::sleep_for(std::chrono::milliseconds(700));
  EXPECT_EQ(autopilot.setpoints().size(), streamed);
  ASSERT_TRUE(probe.last_mavlink_status().has_value());
  EXPECT_EQ(probe.last_mavlink_status()->bridge_state, "handed back: no command for 1.5 s");
  // Commands back: the stream again, but OFFBOARD is not asked for.
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  ASSERT_TRUE(
      BusProbe::wait_for([&] { return autopilot.setpoints().size() >= streamed + 10; }, 3.0));
  EXPECT_EQ(autopilot.set_modes().size(), 1u);
  // The pilot puts it back in OFFBOARD; then the telemetry stops: HOLD again.
  autopilot.set_mode(kOffboardMode);
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        return probe.last_mavlink_status() &&
               probe.last_mavlink_status()->bridge_state == "following";
      },
      3.0));
  autopilot.set_silent(true);
  const double silent_s = wall_now_s();
  ASSERT_TRUE(BusProbe::wait_for([&] { return autopilot.set_modes().size() >= 2; }, 4.0))
      << bridge->stderr_text();
  const TimedCommand stale = autopilot.set_modes()[1];
  EXPECT_EQ(stale.command.param2, 4.0f);
  EXPECT_GE(stale.wall_s - silent_s, 1.0 - 0.1);
  EXPECT_LE(stale.wall_s - silent_s, 1.0 + 0.5);
  bridge->send(SIGTERM);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  const std::string log = bridge->stderr_text();
  EXPECT_NE(log.find("handing the vehicle back (no command for 1.5 s)"), std::string::npos) << log;
  EXPECT_NE(log.find("streaming setpoints again: commands are back"), std::string::npos) << log;
  EXPECT_NE(log.find("handing the vehicle back (telemetry stale)"), std::string::npos) << log;
}

TEST(MavlinkBridge, GarbageAndWronglySignedFramesAreCountedAndTheLinkKeepsItsPeer) {
  const int lcm_port = 7766, mavlink_port = 14766;
  BusProbe probe(url_of(lcm_port));
  const Mission mission = default_mission();
  const std::string key_file = write_key_file(kWork + "/mavlink.key", 7);
  auto bridge = start_bridge(lcm_port, mavlink_port, "garbage", {"--mavlink-key", key_file});
  FakeAutopilot autopilot(mavlink_port, key_of(7));
  GroundSide ground(probe, mission);
  ground.command(fly_to(1, {50.0, 30.0}, 0.3));
  ASSERT_TRUE(BusProbe::wait_for([&] { return autopilot.setpoints().size() >= 5; }, 15.0))
      << bridge->stderr_text();
  // Every setpoint the bridge sent was signed with the key (the autopilot's parser takes only
  // those): the stream is there.

  // 200 bytes without a start marker.
  std::vector<std::uint8_t> garbage(200);
  for (std::size_t i = 0; i < garbage.size(); ++i)
    garbage[i] = static_cast<std::uint8_t>(0x10 + (i * 37) % 0xD0);  // never 0xFD or 0xFE
  autopilot.send_raw(garbage);
  // A heartbeat signed with another key, one unsigned, and one with its checksum broken.
  mavlink::Heartbeat heartbeat;
  heartbeat.type = mavlink::kTypeQuadrotor;
  heartbeat.autopilot = mavlink::kAutopilotPx4;
  heartbeat.custom_mode = kOffboardMode;  // were it taken, the bridge would see OFFBOARD
  mavlink::FrameWriter other_key(1, 1, mavlink::SigningIdentity{key_of(99), 1});
  mavlink::FrameWriter unsigned_writer(1, 1);
  autopilot.send_raw(other_key.write(heartbeat, signature_now()));
  autopilot.send_raw(unsigned_writer.write(heartbeat));
  // An intruder on another socket: its garbage must not become the bridge's peer.
  mavlink::LinkOpening intruder =
      mavlink::open_link("udpout:127.0.0.1:" + std::to_string(mavlink_port));
  ASSERT_TRUE(intruder.link) << intruder.error;
  intruder.link->send(garbage);
  intruder.link->send(unsigned_writer.write(heartbeat));
  // Last, as the parser skips only the marker of a frame whose checksum fails and reads on
  // inside it: a 0xFD in its tail may start a phantom frame that swallows what follows.
  mavlink::FrameWriter right_key(1, 1, mavlink::SigningIdentity{key_of(7), 3});
  std::vector<std::uint8_t> broken = right_key.write(heartbeat, signature_now());
  broken[mavlink::kHeaderSize_bytes] ^= 0x55;  // the payload's first byte
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  autopilot.send_raw(broken);

  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const std::optional<mavlink_status_t> last = probe.last_mavlink_status();
        return last && last->garbage_bytes >= 400 && last->bad_signature >= 1 &&
               last->unsigned_refused >= 2 && last->bad_checksum >= 1;
      },
      5.0))
      << bridge->stderr_text();
  const mavlink_status_t last = *probe.last_mavlink_status();
  EXPECT_EQ(last.bad_signature, 1);
  EXPECT_EQ(last.unsigned_refused, 2);
  EXPECT_GE(last.bad_checksum, 1);
  EXPECT_EQ(last.replayed, 0);
  EXPECT_EQ(last.mavlink1, 0);
  EXPECT_FALSE(last.offboard);  // none of them was believed
  EXPECT_EQ(last.vehicle_mode, "HOLD");
  // The stream still goes to the autopilot, not to the intruder.
  const std::size_t before = autopilot.setpoints().size();
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_GE(autopilot.setpoints().size(), before + 5);
  std::array<std::uint8_t, 2048> buffer{};
  long intruder_got = 0;
  for (int i = 0; i < 10; ++i) intruder_got += std::max(0L, intruder.link->receive(buffer, 20));
  EXPECT_EQ(intruder_got, 0);
  bridge->send(SIGTERM);
  EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  const std::string log = bridge->stderr_text();
  EXPECT_NE(log.find("MAVLink: refused"), std::string::npos) << log;
  EXPECT_NE(log.find("MAVLink signed"), std::string::npos) << log;
}

}  // namespace
}  // namespace aloft::hil
