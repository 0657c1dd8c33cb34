// Hardware-in-the-loop over MAVLink (ctest label `integration`): aloftd, aloft-mavlink and
// aloft-sim's PX4 face as real processes, LCM between aloftd and the bridge (udpm, a private port,
// ttl=0) and MAVLink 2 over UDP on loopback between the bridge and the sim, probed from this
// process. Times: every program runs R times faster than the wall (aloftd and aloft-mavlink
// --time-scale R, aloft-sim --rate R), so a bound in sim seconds is checked as wall seconds x R.
#include "agreement.hpp"
#include "hil_support.hpp"

#include "aloft/command_t.hpp"
#include "aloft/mavlink_status_t.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"
#include "frame.hpp"
#include "lcm_codec.hpp"
#include "link.hpp"
#include "signature.hpp"
#include "signed_bus.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <vector>

namespace aloft::hil {
namespace {

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = HIL_WORK_DIR;

std::string scenario(const std::string& name) {
  return kSource + "/config/scenarios/" + name + ".yaml";
}

// The three processes of the MAVLink path. `mavlink_port` is the bridge's UDP port (the sim sends
// to it, as PX4 SITL sends to 14540); `extra_*` more arguments for each.
struct MavlinkPath {
  std::unique_ptr<ChildProcess> daemon, bridge, sim;
};

std::unique_ptr<ChildProcess> start_daemon(int lcm_port, double scale, int seed,
                                           const std::string& tag,
                                           const std::vector<std::string>& extra = {}) {
  return start_aloftd(ALOFTD_PATH, lcm_port, scale, seed, kWork + "/" + tag + "-aloftd", extra);
}

// The bridge as a test flies it: told to arm the sim and ask for OFFBOARD (never its default).
std::unique_ptr<ChildProcess> start_bridge(int lcm_port, int mavlink_port, double scale,
                                           const std::string& tag,
                                           const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{ALOFT_MAVLINK_PATH,
                                "--lcm-url",
                                url_of(lcm_port),
                                "--link",
                                "udp:127.0.0.1:" + std::to_string(mavlink_port),
                                "--time-scale",
                                std::to_string(scale),
                                "--set",
                                "vehicle.request_offboard=true",
                                "--set",
                                "vehicle.arm=true"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-bridge");
}

std::unique_ptr<ChildProcess> start_sim(int lcm_port, int mavlink_port, double rate,
                                        const std::string& file, const std::string& tag,
                                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{
      ALOFT_SIM_PATH,   "--scenario",         file,
      "--rate",         std::to_string(rate), "--lcm-url",
      url_of(lcm_port), "--mavlink",          "udpout:127.0.0.1:" + std::to_string(mavlink_port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-sim");
}

// The value at quantile q (0..1) of `samples`, by the nearest rank.
double quantile(std::vector<double> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::min(samples.size() - 1, rank == 0 ? 0 : rank - 1)];
}

// The difference of two headings, in [0, pi].
double heading_gap_rad(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * std::numbers::pi);
  return std::abs(d);
}

TEST(MavlinkHil, AMissionFlownThroughTheBridgeScoresAsTheLcmPathDoes) {
  // The same comparison as the LCM path's (hil_test.cpp, AMissionFliesToItsEnd...): 8 live
  // episodes (seeds 0-7, at 10x) flown aloftd -> aloft-mavlink -> MAVLink -> aloft-sim against the
  // bench's 30 (hil_bench_reference), by the two-sided rank-sum test at 1 %, and the live median
  // inside the bench's range. What the MAVLink path adds (the arming and OFFBOARD handshake, about
  // 1 s of hovering at the start, and the waypoint switching of the bridge) costs a time cost of
  // the order of c_t x 1 s = 0.2 points, far inside the bulk's spread of 40-69.
  const std::vector<double> bench = bench_reference_values(kWork + "/bench-default.csv");
  ASSERT_EQ(bench.size(), 30u);
  std::vector<double> live;
  for (int run = 0; run < 8; ++run) {
    const int lcm_port = 7741, mavlink_port = 14741;
    const std::string tag = "mavlink-run" + std::to_string(run);
    auto daemon = start_daemon(lcm_port, 10.0, run, tag);
    auto bridge = start_bridge(lcm_port, mavlink_port, 10.0, tag);
    auto sim = start_sim(lcm_port, mavlink_port, 10.0, scenario("default"), tag);
    ASSERT_EQ(sim->wait(120.0), 0) << sim->stderr_text() << "\nbridge:\n" << bridge->stderr_text();
    bridge->send(SIGTERM);
    daemon->send(SIGTERM);
    EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
    EXPECT_EQ(daemon->wait(10.0), 0) << daemon->stderr_text();
    const auto value = final_value(sim->stdout_text());
    ASSERT_TRUE(value) << sim->stdout_text();
    live.push_back(*value);
  }
  expect_agreement(live, bench, "over MAVLink: ");
}

TEST(MavlinkHil, SignedLinksCountForgedFramesAndTheBridgeHoldsWithinHalfASecondOfAloftdsDeath) {
  // Both buses signed (LCM with the bus key, MAVLink with its own). Mid-flight, a stranger on
  // loopback sends the bridge's MAVLink port garbage, frames signed with another key and unsigned
  // frames: each kind is counted in ALOFT_MAVLINK_STATUS, the bridge's peer stays the sim (its
  // vehicle states keep coming) and the mission keeps flying. Then aloftd is killed: the bridge
  // holds the vehicle (no motion) within command_timeout_s (0.5 s) of the last command, keeps
  // streaming its hold so the sim stays in OFFBOARD, and says so.
  const int lcm_port = 7742, mavlink_port = 14742;
  const double scale = 5.0;
  const std::string bus_key = kWork + "/mavlink-hil-bus.key";
  const std::string mavlink_key = kWork + "/mavlink-hil-link.key";
  write_bus_key(bus_key, 1);
  write_bus_key(mavlink_key, 2);
  BusProbe probe(url_of(lcm_port));
  auto daemon = start_daemon(lcm_port, scale, 3, "mavlink-signed", {"--bus-key", bus_key});
  auto bridge = start_bridge(lcm_port, mavlink_port, scale, "mavlink-signed",
                             {"--bus-key", bus_key, "--mavlink-key", mavlink_key});
  auto sim = start_sim(lcm_port, mavlink_port, scale, scenario("default"), "mavlink-signed",
                       {"--bus-key", bus_key, "--mavlink-key", mavlink_key});
  const auto flying_after = [&](double after_sim_s) {
    const auto vehicles = probe.vehicles();
    return !vehicles.empty() && vehicles.back().state.sim_time_s >= after_sim_s &&
           vehicles.back().state.mode == vehicle_state_t::MODE_FLYING;
  };
  ASSERT_TRUE(BusProbe::wait_for([&] { return flying_after(3.0); }, 30.0))
      << "bridge:\n"
      << bridge->stderr_text() << "\nsim:\n"
      << sim->stderr_text();

  // The stranger: its own UDP socket, sending to the bridge's port.
  mavlink::LinkOpening stranger =
      mavlink::open_link("udpout:127.0.0.1:" + std::to_string(mavlink_port));
  ASSERT_TRUE(stranger.link) << stranger.error;
  std::mt19937 engine(17);
  std::uniform_int_distribution<int> size(1, 200), byte(0, 255);
  constexpr int kGarbage = 40, kForged = 20, kUnsigned = 10;
  for (int i = 0; i < kGarbage; ++i) {
    std::vector<std::uint8_t> junk(static_cast<std::size_t>(size(engine)));
    for (auto& b : junk) b = static_cast<std::uint8_t>(byte(engine));
    std::replace(junk.begin(), junk.end(), std::uint8_t{mavlink::kMagicV2}, std::uint8_t{0});
    stranger.link->send(junk);
  }
  mavlink::FrameWriter forger(
      1, 1, mavlink::SigningIdentity{write_bus_key(kWork + "/forger.key", 99), 1});
  mavlink::FrameWriter plain(1, 1);
  mavlink::LocalPositionNed fake;  // the vehicle, somewhere else
  fake.x = 150.0F;
  fake.y = 150.0F;
  for (int i = 0; i < kForged; ++i)
    stranger.link->send(forger.write(fake, bus::system_signature_timestamp()));
  for (int i = 0; i < kUnsigned; ++i)
    stranger.link->send(plain.write(fake, bus::system_signature_timestamp()));
  const auto counted = [&] {
    const auto s = probe.last_mavlink_status();
    return s && s->bad_signature >= kForged && s->unsigned_refused >= kUnsigned &&
           s->garbage_bytes > 0;
  };
  EXPECT_TRUE(BusProbe::wait_for(counted, 5.0)) << bridge->stderr_text();
  const double after_attack = wall_now_s();
  EXPECT_TRUE(BusProbe::wait_for(
      [&] {
        const auto v = probe.vehicles();
        return !v.empty() && v.back().wall_s > after_attack + 1.0;
      },
      5.0))
      << "the bridge stopped publishing the vehicle after the stranger's frames";
  // The forged position never reached aloftd's bus.
  for (const TimedVehicle& v : probe.vehicles()) {
    EXPECT_FALSE(std::abs(v.state.x_m - 150.0) < 1e-3 && std::abs(v.state.y_m - 150.0) < 1e-3);
  }

  daemon->send(SIGKILL);
  ASSERT_TRUE(daemon->wait(5.0));
  const double last_command = *probe.last_command_wall_s();
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto v = probe.vehicles();
        return !v.empty() && v.back().wall_s > last_command + 3.0 / scale;
      },
      10.0));
  double commanded_s = -1.0, held_s = -1.0;
  for (const TimedVehicle& v : probe.vehicles()) {
    if (v.wall_s <= last_command) commanded_s = v.state.sim_time_s;
    if (v.wall_s > last_command && held_s < 0.0 &&
        std::hypot(v.state.vx_mps, v.state.vy_mps) < 0.01) {
      held_s = v.state.sim_time_s;
    }
  }
  ASSERT_GE(commanded_s, 0.0);
  ASSERT_GE(held_s, 0.0) << bridge->stderr_text();
  // The bridge's command timeout (0.5 s) is checked on each of its setpoint ticks (20 Hz: up to
  // 0.05 s late), the sim flies the hold from its next step (up to 0.05 s), and the state that
  // preceded the last command may be one step older (0.05 s): 0.5 + 3 x 0.05.
  EXPECT_LE(held_s - commanded_s, 0.5 + 3 * 0.05) << bridge->stderr_text();
  // Holding through the stream, not handed back: the sim is still in OFFBOARD 2 s later (well
  // inside handback_after_s, 10 s).
  const double killed = wall_now_s();
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = probe.last_mavlink_status();
        return s && s->utime > 0 && wall_now_s() > killed + 2.0 / scale;
      },
      5.0));
  const auto last_status = probe.last_mavlink_status();
  ASSERT_TRUE(last_status);
  EXPECT_TRUE(last_status->offboard)
      << last_status->vehicle_mode << ", " << last_status->bridge_state;
  EXPECT_NE(last_status->bridge_state.find("holding"), std::string::npos)
      << last_status->bridge_state;
}

// ALOFT_COMMAND for the latency probes: a hover with the camera at `heading_rad`, a new id.
std::vector<std::uint8_t> hover_command(std::int64_t sequence, double heading_rad) {
  command_t command{};
  command.utime = 0;
  command.sequence = sequence;
  command.action = command_t::ACTION_HOVER;
  command.num_waypoints = 0;
  command.camera_heading_rad = heading_rad;
  command.target_id = "";
  return bus::encode(command);
}

TEST(MavlinkHil, CommandLatencyFromTheBusToTheWireAndThroughTheSim) {
  // A figure, not a bound (docs/benchmarks.md, "aloft-mavlink"): this process stands in for
  // aloftd's executor and publishes hovers whose camera heading alternates between east and north,
  // a new command id each, at real time (scale 1).
  //  1. To the wire: this process is also the autopilot (HEARTBEAT in OFFBOARD, HOME_POSITION,
  //     LOCAL_POSITION_NED at 20 Hz) and times each command from its publication to the first
  //     SET_POSITION_TARGET_LOCAL_NED carrying its yaw.
  //  2. Through the sim and back: aloft-sim is the autopilot; each command is timed to the first
  //     ALOFT_VEHICLE_STATE whose camera heading is the new one, which includes the sim's wait for
  //     its next 0.05 s step and its ATTITUDE's way back through the bridge.
  const int lcm_port = 7743, mavlink_port = 14743;
  const Scenario world = *load_scenario_file(scenario("default")).scenario;
  const std::vector<std::uint8_t> mission = bus::encode(bridge::to_message(world.mission, 0));
  BusProbe probe(url_of(lcm_port));
  constexpr int kSamples = 100;
  const std::array<double, 2> headings{0.0, std::numbers::pi / 2};
  constexpr double kWarmUpHeading_rad = std::numbers::pi;

  std::vector<double> to_wire_ms;
  {
    // This autopilot answers no COMMAND_LONG: the bridge is not to wait for a hand-back at exit.
    auto bridge = start_bridge(lcm_port, mavlink_port, 1.0, "mavlink-latency-wire",
                               {"--set", "vehicle.handback_on_exit=false"});
    mavlink::LinkOpening autopilot =
        mavlink::open_link("udpout:127.0.0.1:" + std::to_string(mavlink_port));
    ASSERT_TRUE(autopilot.link) << autopilot.error;
    mavlink::FrameWriter writer(1, 1);
    mavlink::FrameParser parser;
    mavlink::Heartbeat heartbeat;
    heartbeat.type = mavlink::kTypeQuadrotor;
    heartbeat.autopilot = mavlink::kAutopilotPx4;
    heartbeat.base_mode = mavlink::kModeFlagCustomModeEnabled | mavlink::kModeFlagSafetyArmed;
    heartbeat.custom_mode = mavlink::px4_custom_mode(mavlink::kPx4MainOffboard);
    heartbeat.system_status = mavlink::kStateActive;
    mavlink::HomePosition home;  // the mission's start, north = y, east = x
    home.x = static_cast<float>(world.mission.vehicle.start.y());
    home.y = static_cast<float>(world.mission.vehicle.start.x());
    mavlink::LocalPositionNed position;
    position.x = home.x;
    position.y = home.y;
    position.z = -20.0F;
    const double start = wall_now_s();
    double next_telemetry = start, next_mission = start, next_command = start + 3.0;
    std::int64_t sequence = 1;
    // Command -1 is the warm-up, west, not timed: the stream's yaw before it is whatever the
    // bridge held, which could equal the first timed command's.
    int published = -1;
    std::optional<double> pending_since;
    double pending_yaw = 0.0;
    std::array<std::uint8_t, 2048> buffer{};
    while (static_cast<int>(to_wire_ms.size()) < kSamples && wall_now_s() < start + 60.0) {
      const double now = wall_now_s();
      if (now >= next_telemetry) {
        position.time_boot_ms = static_cast<std::uint32_t>((now - start) * 1000.0);
        for (const mavlink::Message& m : std::vector<mavlink::Message>{heartbeat, home, position})
          autopilot.link->send(writer.write(m));
        next_telemetry += 0.05;
      }
      if (now >= next_mission) {
        probe.publish_raw("ALOFT_MISSION", mission);
        next_mission += 1.0;
      }
      if (now >= next_command && !pending_since) {
        const double heading = published < 0 ? kWarmUpHeading_rad : headings[published % 2];
        pending_yaw = std::remainder(std::numbers::pi / 2 - heading, 2 * std::numbers::pi);
        pending_since = wall_now_s();
        probe.publish_raw("ALOFT_COMMAND", hover_command(sequence++, heading));
        ++published;
        next_command = now + 0.03;
      }
      const long got = autopilot.link->receive(buffer, 2);
      if (got <= 0) continue;
      const double received = wall_now_s();
      parser.feed({buffer.data(), static_cast<std::size_t>(got)}, bus::system_signature_timestamp(),
                  [&](const mavlink::ReceivedFrame& frame) {
                    const auto* setpoint =
                        std::get_if<mavlink::SetPositionTargetLocalNed>(&frame.message);
                    if (!setpoint || !pending_since) return;
                    if (heading_gap_rad(setpoint->yaw, pending_yaw) > 1e-4) return;
                    if (published > 0) to_wire_ms.push_back((received - *pending_since) * 1000.0);
                    pending_since.reset();
                  });
    }
    bridge->send(SIGTERM);
    EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  }
  ASSERT_EQ(static_cast<int>(to_wire_ms.size()), kSamples) << "setpoints that carried a command";

  std::vector<double> round_trip_ms;
  {
    auto bridge = start_bridge(lcm_port, mavlink_port, 1.0, "mavlink-latency-sim");
    auto sim = start_sim(lcm_port, mavlink_port, 1.0, scenario("default"), "mavlink-latency-sim");
    // The warm-up: commands west at aloftd's 20 Hz until the vehicle shows it, which it does only
    // once the bridge has armed it and it is in OFFBOARD.
    std::int64_t sequence = 1000;
    const double warm_up_until = wall_now_s() + 20.0;
    bool warm = false;
    while (!warm && wall_now_s() < warm_up_until) {
      probe.publish_raw("ALOFT_COMMAND", hover_command(sequence, kWarmUpHeading_rad));
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      const auto v = probe.vehicles();
      warm = !v.empty() &&
             heading_gap_rad(v.back().state.camera_heading_rad, kWarmUpHeading_rad) < 1e-4;
    }
    ASSERT_TRUE(warm) << bridge->stderr_text() << sim->stderr_text();
    ++sequence;
    // Each command at a random phase of the sim's 0.05 s step: the loop below would otherwise
    // lock onto it (it publishes a fixed time after a state arrived, just after a step).
    std::mt19937 engine(5);
    std::uniform_int_distribution<int> phase_us(0, 50'000);
    for (int i = 0; i < kSamples; ++i) {
      std::this_thread::sleep_for(std::chrono::microseconds(phase_us(engine)));
      const double heading = headings[i % 2];
      const double sent = wall_now_s();
      probe.publish_raw("ALOFT_COMMAND", hover_command(sequence++, heading));
      std::optional<double> seen;
      BusProbe::wait_for(
          [&] {
            const auto v = probe.vehicles();
            for (auto it = v.rbegin(); it != v.rend() && it->wall_s >= sent; ++it) {
              if (heading_gap_rad(it->state.camera_heading_rad, heading) < 1e-4) seen = it->wall_s;
            }
            return seen.has_value();
          },
          2.0);
      if (seen) round_trip_ms.push_back((*seen - sent) * 1000.0);
      // The next command comes within 0.1 s (the phase, and this one's trip of at most a step
      // and a half), well inside the bridge's command timeout (0.5 s): it never holds on its own.
    }
    sim->send(SIGTERM);
    bridge->send(SIGTERM);
    EXPECT_EQ(sim->wait(10.0), 0);
    EXPECT_EQ(bridge->wait(10.0), 0) << bridge->stderr_text();
  }
  ASSERT_EQ(static_cast<int>(round_trip_ms.size()), kSamples) << "commands the vehicle showed";

  const double wire_p50 = quantile(to_wire_ms, 0.5), wire_p99 = quantile(to_wire_ms, 0.99);
  const double trip_p50 = quantile(round_trip_ms, 0.5), trip_p99 = quantile(round_trip_ms, 0.99);
  std::cout << "ALOFT_COMMAND -> SET_POSITION_TARGET_LOCAL_NED on the wire: p50 " << wire_p50
            << " ms, p99 " << wire_p99 << " ms, max "
            << *std::max_element(to_wire_ms.begin(), to_wire_ms.end()) << " ms (" << kSamples
            << " commands)\nALOFT_COMMAND -> aloft-sim -> ALOFT_VEHICLE_STATE: p50 " << trip_p50
            << " ms, p99 " << trip_p99 << " ms, max "
            << *std::max_element(round_trip_ms.begin(), round_trip_ms.end()) << " ms\n";
  RecordProperty("to_wire_p50_ms", std::to_string(wire_p50));
  RecordProperty("to_wire_p99_ms", std::to_string(wire_p99));
  RecordProperty("round_trip_p50_ms", std::to_string(trip_p50));
  RecordProperty("round_trip_p99_ms", std::to_string(trip_p99));
}

}  // namespace
}  // namespace aloft::hil
