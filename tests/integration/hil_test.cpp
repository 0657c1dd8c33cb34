// Hardware-in-the-loop integration tests (ctest label `integration`): aloftd and aloft-sim as real
// processes over real LCM (udpm, a private port per test, ttl=0), probed from this process.
// Times: the daemon runs at --time-scale R against a sim at --rate R, so R daemon (and sim)
// seconds pass per wall second; a bound in sim seconds is checked as wall seconds × R.
#include "agreement.hpp"
#include "hil_support.hpp"
#include "lcm_codec.hpp"

#include "aloft/classification_t.hpp"
#include "aloft/command_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/mission_t.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace aloft::hil {
namespace {

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = HIL_WORK_DIR;

std::string scenario(const std::string& name) {
  return kSource + "/config/scenarios/" + name + ".yaml";
}

// `extra`: more of aloftd's arguments (start_aloftd's).
std::unique_ptr<ChildProcess> start_daemon(int port, double scale, int seed, const std::string& tag,
                                           const std::vector<std::string>& extra = {}) {
  return start_aloftd(ALOFTD_PATH, port, scale, seed, kWork + "/" + tag + "-aloftd", extra);
}

std::unique_ptr<ChildProcess> start_sim(int port, double rate, const std::string& file,
                                        const std::string& tag,
                                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{ALOFT_SIM_PATH,       "--scenario", file,        "--rate",
                                std::to_string(rate), "--lcm-url",  url_of(port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-sim");
}

std::optional<TimedStatus> last_status(const BusProbe& probe) {
  const std::vector<TimedStatus> all = probe.statuses();
  if (all.empty()) return std::nullopt;
  return all.back();
}

bool nominal_and_flying(const BusProbe& probe, double after_sim_s) {
  const auto status = last_status(probe);
  const auto vehicles = probe.vehicles();
  return status && status->status.failsafe_code == status_t::FAILSAFE_NONE && !vehicles.empty() &&
         vehicles.back().state.sim_time_s >= after_sim_s &&
         vehicles.back().state.mode == vehicle_state_t::MODE_FLYING;
}

TEST(Hil, AMissionFliesToItsEndAndTheDaemonAgreesWithTheBench) {
  // The two drivers fly the same core: 8 live episodes (seeds 0-7, sim and daemon at 10x) and 30
  // of the bench's (seeds 0-29, the planner's CPU time charged, flying while planning) must not
  // differ in distribution by the two-sided rank-sum test at 1 %, and the live median must lie
  // inside the bench's range. Ranks, not means: a measured episode now and then ends far below
  // the rest (the bench's lows were 13.7, -8 and -60 over runs of 30, the rest 40-69), and one such
  // episode in either sample moved its mean by more than the means' standard error, so Welch's
  // test on means failed on an outlier while the two bulks agreed.
  const std::vector<double> bench = bench_reference_values(kWork + "/bench-default.csv");
  ASSERT_EQ(bench.size(), 30u);
  std::vector<double> live;
  for (int run = 0; run < 8; ++run) {
    const int port = 7731;
    auto daemon = start_daemon(port, 10.0, run, "run" + std::to_string(run));
    auto sim = start_sim(port, 10.0, scenario("default"), "run" + std::to_string(run));
    ASSERT_EQ(sim->wait(120.0), 0) << sim->stderr_text();
    daemon->send(SIGTERM);
    EXPECT_EQ(daemon->wait(10.0), 0) << daemon->stderr_text();
    const auto value = final_value(sim->stdout_text());
    ASSERT_TRUE(value) << sim->stdout_text();
    live.push_back(*value);
  }
  expect_agreement(live, bench, "");
}

TEST(Hil, SimKilledMidFlightTheDaemonReportsWithinASecondAndResumesWithANewSim) {
  const int port = 7732;
  const double scale = 5.0;
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, scale, 1, "simkill");
  auto sim = start_sim(port, scale, scenario("crossroads"), "simkill");
  ASSERT_TRUE(BusProbe::wait_for([&] { return nominal_and_flying(probe, 2.0); }, 30.0))
      << daemon->stderr_text();
  const double killed = wall_now_s();
  sim->send(SIGKILL);
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = last_status(probe);
        return s && s->status.failsafe_code == status_t::FAILSAFE_VEHICLE_STALE;
      },
      5.0));
  const double reported = last_status(probe)->wall_s;
  // vehicle_stale_s (0.5) after the last state, reported at once: well within 1 s of daemon time.
  EXPECT_LE((reported - killed) * scale, 1.0);
  auto again = start_sim(port, scale, scenario("crossroads"), "simkill-again");
  EXPECT_TRUE(BusProbe::wait_for(
      [&] {
        const auto s = last_status(probe);
        return s && s->status.failsafe_code == status_t::FAILSAFE_NONE && s->wall_s > reported;
      },
      10.0))
      << daemon->stderr_text();
  // The new sim's clock began again: a new run of the mission, and the log says so.
  EXPECT_TRUE(BusProbe::wait_for(
      [&] { return daemon->stderr_text().find("the vehicle restarted") != std::string::npos; },
      3.0))
      << daemon->stderr_text();
}

TEST(Hil, DaemonKilledTheVehicleHoversWithinHalfASecondOfSimTime) {
  const int port = 7733;
  const double scale = 5.0;
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, scale, 2, "daemonkill");
  auto sim = start_sim(port, scale, scenario("default"), "daemonkill");
  ASSERT_TRUE(BusProbe::wait_for([&] { return nominal_and_flying(probe, 2.0); }, 30.0));
  daemon->send(SIGKILL);
  ASSERT_TRUE(daemon->wait(5.0));
  const double last_command = *probe.last_command_wall_s();
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto v = probe.vehicles();
        return !v.empty() && v.back().wall_s > last_command + 2.0 / scale;
      },
      10.0));
  const std::vector<TimedVehicle> vehicles = probe.vehicles();
  // The sim time when the last command came, and when the vehicle first hovered after it.
  double commanded_s = -1.0, hovering_s = -1.0;
  for (const TimedVehicle& v : vehicles) {
    if (v.wall_s <= last_command) commanded_s = v.state.sim_time_s;
    if (v.wall_s > last_command && hovering_s < 0.0 &&
        v.state.mode == vehicle_state_t::MODE_HOVERING && v.state.vx_mps == 0.0 &&
        v.state.vy_mps == 0.0) {
      hovering_s = v.state.sim_time_s;
    }
  }
  ASSERT_GE(commanded_s, 0.0);
  ASSERT_GE(hovering_s, 0.0);
  // The sim's timeout is 0.5 s after the last command, checked every 0.05 s step; the state that
  // preceded the last command may be one step older: 0.5 + 2 steps.
  EXPECT_LE(hovering_s - commanded_s, 0.5 + 2 * 0.05);
}

TEST(Hil, DaemonRestartedMidFlightLearnsTheTargetsAlreadyClassified) {
  // systemd restarts a crashed aloftd (Restart=on-failure): the new daemon must not chase a
  // target the vehicle has classified already. aloft-sim sends every classification so far
  // again each second, after the mission, so the new daemon's belief marks it within a period.
  const int port = 7737;
  const double scale = 5.0;
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, scale, 5, "restart");
  auto sim = start_sim(port, scale, scenario("default"), "restart");
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const auto score = probe.last_score();
        return score && score->classified_targets >= 1;
      },
      60.0))
      << "no target classified; daemon:\n"
      << daemon->stderr_text();
  daemon->send(SIGKILL);
  ASSERT_TRUE(daemon->wait(5.0));
  const double restarted = wall_now_s();
  auto again = start_daemon(port, scale, 6, "restart-again");
  const auto classified_in_new_belief = [&] {
    const auto b = probe.last_belief();
    if (!b || b->wall_s <= restarted) return false;
    for (const agent_belief_t& agent : b->belief.agents)
      if (agent.agent_id == "t1" && agent.classified) return true;
    return false;
  };
  // One mission period (1 s of sim time, 0.2 s here) and a belief publication after it.
  EXPECT_TRUE(BusProbe::wait_for(classified_in_new_belief, 3.0)) << again->stderr_text();
}

std::vector<std::uint8_t> random_bytes(std::mt19937& engine) {
  std::uniform_int_distribution<int> size(1, 300), byte(0, 255);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size(engine)));
  for (auto& b : bytes) b = static_cast<std::uint8_t>(byte(engine));
  return bytes;
}

template <typename Message>
std::vector<std::uint8_t> bytes_of(const Message& message) {
  return bus::encode(message);
}

TEST(Hil, GarbageOnEveryInputChannelIsCountedAndTheDaemonKeepsFlying) {
  const int port = 7734;
  const double scale = 5.0;
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, scale, 3, "garbage");
  auto sim = start_sim(port, scale, scenario("default"), "garbage");
  ASSERT_TRUE(BusProbe::wait_for([&] { return nominal_and_flying(probe, 1.0); }, 30.0));
  std::mt19937 engine(7);
  vehicle_state_t far{};
  far.x_m = 1e9;
  far.mode = vehicle_state_t::MODE_FLYING;
  detections_t nan_frame{};
  nan_frame.sim_time_s = std::nan("");
  classification_t nobody{};
  nobody.target_id = "nobody";
  mission_t bad_mission{};
  bad_mission.format_version = 99;
  const std::vector<std::pair<std::string, std::vector<std::uint8_t>>> valid_looking = {
      {"ALOFT_MISSION", bytes_of(bad_mission)},
      {"ALOFT_VEHICLE_STATE", bytes_of(far)},
      {"ALOFT_DETECTIONS", bytes_of(nan_frame)},
      {"ALOFT_CLASSIFICATION", bytes_of(nobody)}};
  // Per channel 1000: random bytes, truncated encodings, and well-formed out-of-range content.
  const std::int64_t drops_before = udp_receive_buffer_drops();
  for (int k = 0; k < 1000; ++k) {
    for (const auto& [channel, good_shape] : valid_looking) {
      std::vector<std::uint8_t> bytes;
      if (k % 3 == 0)
        bytes = random_bytes(engine);
      else if (k % 3 == 1)
        bytes.assign(good_shape.begin(), good_shape.begin() + good_shape.size() / 2);
      else
        bytes = good_shape;
      probe.publish_raw(channel, bytes);
    }
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  BusProbe::wait_for(
      [&] {
        const auto s = last_status(probe);
        return s && s->status.invalid_messages == 4000;
      },
      10.0);
  // Every one that reached the daemon is counted. UDP may drop some when a receive buffer is full
  // (this VM stalls for tens of ms); the kernel counts those drops, over every socket, so their
  // rise bounds the daemon's losses and is the only allowance.
  const std::int64_t counted = last_status(probe)->status.invalid_messages;
  const std::int64_t dropped = udp_receive_buffer_drops() - drops_before;
  EXPECT_LE(counted, 4000);
  EXPECT_GE(counted, 4000 - dropped) << "the kernel dropped " << dropped << " datagram(s)";
  // Still flying: the episode goes on to its end and the sim reports it.
  ASSERT_EQ(sim->wait(120.0), 0) << sim->stderr_text();
  EXPECT_TRUE(final_value(sim->stdout_text()));
  EXPECT_NE(daemon->stderr_text().find("invalid message(s) dropped"), std::string::npos);
}

TEST(Hil, GarbageCommandsAreRefusedAndCountedByTheSim) {
  // No daemon: every command on the bus is one of ours. 300 of them, a third random bytes, a
  // third truncated, a third well-formed with a non-finite waypoint; the sim refuses each, keeps
  // flying, and counts each that reached it in its summary's refused_commands.
  const int port = 7736;
  BusProbe probe(url_of(port));
  auto sim = start_sim(port, 5.0, scenario("default"), "badcommands");
  ASSERT_TRUE(BusProbe::wait_for([&] { return !probe.vehicles().empty(); }, 10.0))
      << sim->stderr_text();
  std::mt19937 engine(11);
  command_t nan_waypoint{};
  nan_waypoint.sequence = 1;
  nan_waypoint.action = command_t::ACTION_FLY;
  nan_waypoint.num_waypoints = 1;
  nan_waypoint.waypoints.resize(1);
  nan_waypoint.waypoints[0].x_m = std::nan("");
  const std::vector<std::uint8_t> well_formed = bytes_of(nan_waypoint);
  const std::int64_t drops_before = udp_receive_buffer_drops();
  for (int k = 0; k < 300; ++k) {
    std::vector<std::uint8_t> bytes;
    if (k % 3 == 0)
      bytes = random_bytes(engine);
    else if (k % 3 == 1)
      bytes.assign(well_formed.begin(), well_formed.begin() + well_formed.size() / 2);
    else
      bytes = well_formed;
    probe.publish_raw("ALOFT_COMMAND", bytes);
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // delivered and handled
  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  // As for the daemon's garbage test: all 300, less what the kernel reports dropping.
  std::smatch refused;
  const std::string summary = sim->stdout_text();
  ASSERT_TRUE(std::regex_search(summary, refused, std::regex("\"refused_commands\": ([0-9]+),")))
      << summary;
  const std::int64_t dropped = udp_receive_buffer_drops() - drops_before;
  EXPECT_LE(std::stoll(refused[1]), 300);
  EXPECT_GE(std::stoll(refused[1]), 300 - dropped) << "the kernel dropped " << dropped;
  EXPECT_NE(sim->stderr_text().find("invalid command(s), last:"), std::string::npos)
      << sim->stderr_text();
}

struct JitterReading {
  double p99_ms = -1.0, max_ms = -1.0, uptime_s = 0.0;
  double machine_late_ms = 0.0;  // the StallWatch's worst over the same run
};

// One 15 s run of aloftd and aloft-sim at real time on harbour (whose replans are the dearest),
// the estimator's jitter read from ALOFT_STATUS; 15 s at 10 Hz is 150 wakes, so the p99 (over the
// last 1000) is their second worst.
// Waits (40 s at most) for a status with 15 s of uptime and a plan made.
bool wait_for_planning_status(BusProbe& probe) {
  return BusProbe::wait_for(
      [&] {
        const auto s = last_status(probe);
        return s && s->status.uptime_s > 15.0 && s->status.planner_depth_reached > 0;
      },
      40.0);
}

std::optional<JitterReading> read_jitter(int attempt) {
  const int port = 7735;
  BusProbe probe(url_of(port));
  const StallWatch machine;
  const std::string tag = "jitter" + std::to_string(attempt);
  auto daemon = start_daemon(port, 1.0, 4, tag);
  auto sim = start_sim(port, 1.0, scenario("harbour"), tag);
  if (!wait_for_planning_status(probe)) return std::nullopt;
  JitterReading reading;
  const auto s = last_status(probe);
  reading.uptime_s = s->status.uptime_s;
  reading.machine_late_ms = machine.max_late_ms();
  for (const thread_status_t& t : s->status.threads) {
    if (t.name != "estimator") continue;
    reading.p99_ms = t.jitter_p99_ms;
    reading.max_ms = t.jitter_max_ms;
  }
  return reading;
}

TEST(Hil, OnASignedBusForgedAndReplayedMessagesAreDroppedAndCountedAndTheMissionFinishes) {
  // Issue 15's first attack: one well-formed ALOFT_VEHICLE_STATE "mode FINISHED at t = 0" made
  // an open bus's aloftd stop commanding (the vehicle hovered over a danger to the end, -110).
  // Here daemon and sim share a key; the same state comes unsigned, signed with another key, and
  // as a replay of a genuine signed state, as do forged hover commands to the sim: all dropped,
  // counted by kind, and the episode flies on to its finish.
  const int port = 7751;
  const double scale = 5.0;
  const std::string key_file = kWork + "/signed.key";
  const bus::BusKey key = write_bus_key(key_file, 15);
  const bus::BusKey wrong = write_bus_key(kWork + "/wrong.key", 16);
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, scale, 4, "signed", {"--bus-key", key_file});
  auto sim = start_sim(port, scale, scenario("default"), "signed", {"--bus-key", key_file});
  ASSERT_TRUE(BusProbe::wait_for([&] { return nominal_and_flying(probe, 2.0); }, 30.0))
      << daemon->stderr_text();
  const auto status = last_status(probe);
  ASSERT_TRUE(status->status.bus_verified);
  // A genuine signed state, replayed below once newer ones have come.
  const std::optional<std::vector<std::uint8_t>> captured = probe.last_vehicle_bytes();
  ASSERT_TRUE(captured);
  ASSERT_TRUE(BusProbe::wait_for([&] { return probe.last_vehicle_bytes() != captured; }, 5.0));

  vehicle_state_t finished{};
  finished.mode = vehicle_state_t::MODE_FINISHED;
  finished.sim_time_s = 0.0;
  finished.episode_over = true;
  command_t hover{};
  hover.sequence = std::int64_t{1} << 40;
  hover.action = command_t::ACTION_HOVER;
  const std::vector<std::uint8_t> state_bytes = bytes_of(finished);
  const std::vector<std::uint8_t> command_bytes = bytes_of(hover);
  constexpr int kEach = 200;
  const std::int64_t drops_before = udp_receive_buffer_drops();
  const double attack_s = wall_now_s();
  for (int k = 0; k < kEach; ++k) {
    probe.publish_raw("ALOFT_VEHICLE_STATE", state_bytes);
    probe.publish_signed("ALOFT_VEHICLE_STATE", state_bytes, wrong);
    probe.publish_raw("ALOFT_VEHICLE_STATE", *captured);
    probe.publish_raw("ALOFT_COMMAND", command_bytes);
    probe.publish_signed("ALOFT_COMMAND", command_bytes, wrong);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto counted = [&](const status_t& s) {
    return s.bus_unsigned + s.bus_bad_signature + s.bus_replayed;
  };
  BusProbe::wait_for(
      [&] {
        const auto s = last_status(probe);
        return s && counted(s->status) >= 3 * kEach;
      },
      10.0);
  const status_t after = last_status(probe)->status;
  const std::int64_t lost = udp_receive_buffer_drops() - drops_before;
  EXPECT_LE(after.bus_unsigned, kEach);
  EXPECT_GE(after.bus_unsigned, kEach - lost) << "the kernel dropped " << lost;
  EXPECT_LE(after.bus_bad_signature, kEach);
  EXPECT_GE(after.bus_bad_signature, kEach - lost);
  EXPECT_LE(after.bus_replayed, kEach);
  EXPECT_GE(after.bus_replayed, kEach - lost);
  // Not obeyed: the daemon never took the mission for finished while the vehicle flew on.
  const double attacked_s = wall_now_s();
  for (const TimedStatus& seen : probe.statuses()) {
    if (seen.wall_s < attack_s || seen.wall_s > attacked_s) continue;
    EXPECT_NE(seen.status.failsafe_code, status_t::FAILSAFE_FINISHED) << seen.status.failsafe_state;
  }

  ASSERT_EQ(sim->wait(120.0), 0) << sim->stderr_text();
  const std::string summary = sim->stdout_text();
  ASSERT_TRUE(final_value(summary)) << summary;
  EXPECT_NE(summary.find("\"finished\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"refused_commands\": 0,"), std::string::npos) << summary;
  EXPECT_NE(daemon->stderr_text().find("bus signed (link id 1)"), std::string::npos);
  EXPECT_NE(daemon->stderr_text().find("message(s) dropped in the last"), std::string::npos)
      << daemon->stderr_text();
  EXPECT_NE(daemon->stderr_text().find("ALOFT_VEHICLE_STATE: "), std::string::npos);
  const std::string sim_log = sim->stderr_text();
  EXPECT_NE(sim_log.find("dropped from the bus by"), std::string::npos) << sim_log;
  EXPECT_NE(sim_log.find("ALOFT_COMMAND: "), std::string::npos) << sim_log;
  daemon->send(SIGTERM);
  EXPECT_EQ(daemon->wait(10.0), 0);
}

TEST(Hil, WithoutABusKeyTheDaemonSaysLoudlyThatTheBusIsOpen) {
  const int port = 7752;
  BusProbe probe(url_of(port));
  auto daemon = start_daemon(port, 5.0, 1, "open-bus");
  ASSERT_TRUE(BusProbe::wait_for([&] { return last_status(probe).has_value(); }, 10.0));
  EXPECT_FALSE(last_status(probe)->status.bus_verified);
  daemon->send(SIGTERM);
  EXPECT_EQ(daemon->wait(10.0), 0);
  EXPECT_NE(daemon->stderr_text().find(
                "warning NO --bus-key: the LCM bus is OPEN, anyone on it can steer or end the "
                "mission"),
            std::string::npos)
      << daemon->stderr_text();
}

TEST(Hil, EstimatorJitterWhileThePlannerIsBusyIsReportedAndWithinTwoMilliseconds) {
  // The bound holds the daemon to what the machine can give: a run in which the machine itself
  // woke a do-nothing top-priority thread more than 2 ms late (a VM host's stall) says nothing
  // about aloftd and is run again, up to four times. The test fails on a run over 2 ms in which
  // the machine stayed within 2 ms, and is skipped, saying so, if the machine stalled in all four.
  constexpr double kBound_ms = 2.0;
  std::string stalled;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::optional<JitterReading> r = read_jitter(attempt);
    ASSERT_TRUE(r) << "no status with 15 s of uptime and a plan";
    ASSERT_GE(r->p99_ms, 0.0) << "no estimator in the status";
    std::cout << "estimator jitter over " << r->uptime_s << " s: p99 " << r->p99_ms << " ms, max "
              << r->max_ms << " ms; the machine's worst wake " << r->machine_late_ms
              << " ms late\n";
    if (r->p99_ms <= kBound_ms) {
      RecordProperty("estimator_jitter_p99_ms", std::to_string(r->p99_ms));
      return;
    }
    if (r->machine_late_ms <= kBound_ms) {
      FAIL() << "estimator jitter p99 " << r->p99_ms << " ms while the machine stayed within "
             << r->machine_late_ms << " ms";
    }
    stalled += " " + std::to_string(r->machine_late_ms);
  }
  GTEST_SKIP() << "the machine itself stalled by more than " << kBound_ms
               << " ms in every run (ms:" << stalled << "): the bound could not be checked";
}

// One run of aloftd at 16 agents × 1000 particles (issue 13, part 5): what its status and its
// plans said after 15 s of uptime, and what the machine did meanwhile.
struct ScaleReading {
  double p99_ms = -1.0, max_ms = -1.0, uptime_s = 0.0;
  double rate_hz = 0.0;        // the estimator's, the mean over the statuses from 5 s of uptime on
  std::int64_t overruns = -1;  // the estimator's, since start
  double machine_late_ms = 0.0;     // the StallWatch's worst over the same run
  double deadline_ms = 0.0;         // the planner's, as the last status reports it
  double status_used_max_ms = 0.0;  // the largest planner_time_used_ms of any status
  double status_used_last_ms = 0.0;
  std::vector<double> plan_ms;  // every ALOFT_PLAN's plan_time_ms, in order
  double plan_deadline_max_ms = 0.0, plan_deadline_min_ms = 0.0;
  int deepest = 0, deadline_stops = 0;
};

// aloftd (--set filter.particles=1000) and aloft-sim at real time on large-industrial (16 agents:
// 9 dangers, 7 targets), read once the daemon has been up 15 s and has a plan: 15 s at 10 Hz is
// 150 wakes, so the estimator's p99 (over the last 1000) is their second worst.
std::optional<ScaleReading> read_at_scale(int attempt) {
  const int port = 7738;
  BusProbe probe(url_of(port));
  const StallWatch machine;
  const std::string tag = "scale" + std::to_string(attempt);
  auto daemon = start_daemon(port, 1.0, 13, tag, {"--set", "filter.particles=1000"});
  auto sim = start_sim(port, 1.0, scenario("large-industrial"), tag);
  if (!wait_for_planning_status(probe)) return std::nullopt;
  ScaleReading reading;
  reading.machine_late_ms = machine.max_late_ms();
  const std::vector<TimedStatus> statuses = probe.statuses();
  const status_t& last = statuses.back().status;
  reading.uptime_s = last.uptime_s;
  reading.deadline_ms = last.planner_deadline_ms;
  reading.status_used_last_ms = last.planner_time_used_ms;
  double rate_sum = 0.0;
  int rates = 0;
  for (const TimedStatus& s : statuses) {
    reading.status_used_max_ms =
        std::max(reading.status_used_max_ms, s.status.planner_time_used_ms);
    for (const thread_status_t& t : s.status.threads) {
      if (t.name != "estimator") continue;
      if (s.status.uptime_s >= 5.0) {
        rate_sum += t.rate_hz;
        ++rates;
      }
      if (&s == &statuses.back()) {
        reading.p99_ms = t.jitter_p99_ms;
        reading.max_ms = t.jitter_max_ms;
        reading.overruns = t.overruns;
      }
    }
  }
  if (rates > 0) reading.rate_hz = rate_sum / rates;
  const std::vector<TimedPlan> plans = probe.plans();
  reading.plan_deadline_min_ms = std::numeric_limits<double>::infinity();
  for (const TimedPlan& plan : plans) {
    reading.plan_ms.push_back(plan.plan_time_ms);
    reading.plan_deadline_max_ms = std::max(reading.plan_deadline_max_ms, plan.deadline_ms);
    reading.plan_deadline_min_ms = std::min(reading.plan_deadline_min_ms, plan.deadline_ms);
    reading.deepest = std::max(reading.deepest, static_cast<int>(plan.depth_reached));
    if (plan.growth_stop == plan_t::GROWTH_DEADLINE) ++reading.deadline_stops;
  }
  return reading;
}

TEST(
    Hil,
    SixteenAgentsOfAThousandParticlesKeepTheEstimatorWithinAMillisecondAndThePlannerInsideItsDeadline) {
  // Issue 13, part 5: "aloftd with 16 agents × 1000 particles keeps its 10 Hz estimator (jitter
  // p99 <= 1 ms on a quiet machine) and plans inside its deadline".
  //
  // The estimator, as in the 2 ms jitter test above but at 1 ms: a run in which the machine itself
  // woke a do-nothing top-priority thread more than 1 ms late says nothing about aloftd and is
  // run again, up to four times. The test fails on a run over 1 ms in which the machine stayed
  // within 1 ms, and is skipped, saying so, if the machine stalled in all four. A judged run (its
  // p99 within 1 ms, or the machine quiet) must also have kept the 10 Hz rate (the mean of the
  // statuses' 1 s windows within 0.2 Hz of it: fewer than two wakes in 10 s lost) and overrun no
  // period: a tick is ≈ 0.8 ms of the 100 ms (docs/benchmarks.md), so only a stall of
  // the machine longer than a period could make one, and in a run with such a stall the
  // overruns are not judged.
  //
  // The planner, in every run: each plan's time, and the status's planner_time_used_ms, within
  // its deadline (planner_deadline_s, 0.5 s) and an allowance. What the daemon measures
  // (daemon/loops/planner_loop.cpp, PlannerLoop::cycle) is from the top of the cycle to just after
  // the planner returns; the deadline starts inside it, after the mission's PlanningContext is
  // built, and bounds point selection (sized by its price, never cut), problem generation and the
  // search (which polls it at every node). So beyond the deadline it holds only (1) the context's
  // build, in the first plan of a mission only (on large-industrial the first plan took 12–27 ms,
  // the next shallow ones 2–3 ms), (2) the search node in flight when the deadline passes and the
  // answer's assembly (well under 1 ms), and (3) time the planner thread (SCHED_OTHER) spent off
  // the CPU after its last poll: the machine's own stall, which the StallWatch sees, or other
  // runnable work's turn (a few CFS slices). 50 ms and the machine's worst wake cover these; a
  // point selection that alone ran past the deadline is not covered, and fails.
  constexpr double kBound_ms = 1.0;
  constexpr double kPlannerAllowance_ms = 50.0;
  constexpr double kDeadline_ms = 500.0;  // config/default.yaml: daemon.planner_deadline_s
  std::string stalled;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::optional<ScaleReading> r = read_at_scale(attempt);
    ASSERT_TRUE(r) << "no status with 15 s of uptime and a plan";
    ASSERT_GE(r->p99_ms, 0.0) << "no estimator in the status";
    ASSERT_FALSE(r->plan_ms.empty()) << "no ALOFT_PLAN heard";
    std::vector<double> sorted = r->plan_ms;
    std::sort(sorted.begin(), sorted.end());
    const double median_ms = sorted[sorted.size() / 2], most_ms = sorted.back();
    std::cout << "16 agents x 1000 particles, " << r->uptime_s << " s: estimator jitter p99 "
              << r->p99_ms << " ms, max " << r->max_ms << " ms, rate " << r->rate_hz
              << " Hz, overruns " << r->overruns << "; the machine's worst wake "
              << r->machine_late_ms << " ms late; " << r->plan_ms.size() << " plans, " << median_ms
              << " ms median, " << most_ms << " ms most (first " << r->plan_ms.front()
              << " ms), deepest " << r->deepest << ", " << r->deadline_stops
              << " stopped by the deadline; status time used " << r->status_used_last_ms
              << " ms (most " << r->status_used_max_ms << ") of " << r->deadline_ms << " ms\n";
    // The planner, judged in every run.
    const double allowed_ms = kDeadline_ms + kPlannerAllowance_ms + r->machine_late_ms;
    EXPECT_EQ(r->deadline_ms, kDeadline_ms);
    EXPECT_EQ(r->plan_deadline_min_ms, kDeadline_ms);
    EXPECT_EQ(r->plan_deadline_max_ms, kDeadline_ms);
    EXPECT_LE(most_ms, allowed_ms) << "a plan took " << most_ms << " ms";
    EXPECT_LE(r->status_used_max_ms, allowed_ms);
    EXPECT_GT(r->status_used_last_ms, 0.0);
    const bool quiet = r->machine_late_ms <= kBound_ms;
    if (r->p99_ms <= kBound_ms || quiet) {
      EXPECT_NEAR(r->rate_hz, 10.0, 0.2) << "the estimator's mean rate";
      if (r->p99_ms > kBound_ms) {
        FAIL() << "estimator jitter p99 " << r->p99_ms << " ms while the machine stayed within "
               << r->machine_late_ms << " ms";
      }
      // A p99 within the bound in a run whose machine stalled by more than a period may hold
      // that stall's overrun.
      if (r->machine_late_ms < 100.0 - kBound_ms) {
        EXPECT_EQ(r->overruns, 0);
      }
      RecordProperty("estimator_jitter_p99_ms", std::to_string(r->p99_ms));
      RecordProperty("estimator_jitter_max_ms", std::to_string(r->max_ms));
      RecordProperty("machine_worst_wake_ms", std::to_string(r->machine_late_ms));
      RecordProperty("planner_most_ms", std::to_string(most_ms));
      return;
    }
    stalled += " " + std::to_string(r->machine_late_ms);
  }
  GTEST_SKIP() << "the machine itself stalled by more than " << kBound_ms
               << " ms in every run (ms:" << stalled << "): the bound could not be checked";
}

}  // namespace
}  // namespace aloft::hil
