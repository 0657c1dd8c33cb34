// aloft-sim --mavlink as a real process (ctest label `integration`): this test plays a minimal
// offboard computer over a real UDP link (mavlink::open_link "udp:127.0.0.1:PORT", the sim given
// "--mavlink udpout:127.0.0.1:PORT", as PX4 SITL and its companion), with the sim's world on a
// private LCM port (ttl=0) watched, and written to, by a BusProbe. One test stalls the LCM face
// (no --mavlink) the same way, as it shares the live loop.
// Times: the sim runs at --rate 5 (kRate): a sim second is 0.2 s of wall time, and the offboard
// computer streams one setpoint per sim step (every 10 ms). Bounds are checked in sim time
// (MAVLink's time_boot_ms, the sim's log), each derived where it is checked; the wall timeouts
// only bound how long a test waits.
#include "hil_support.hpp"

#include "aloft/sim/simulator.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "frame.hpp"
#include "link.hpp"
#include "messages.hpp"
#include "support/offboard_messages.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace aloft::hil {
namespace {

namespace mav = aloft::mavlink;
using mav::test::position_setpoint;

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = SIM_MAVLINK_WORK_DIR;
const std::string kDefaultScenario = kSource + "/config/scenarios/default.yaml";
constexpr double kRate = 5.0;           // --rate: sim seconds per wall second
constexpr double kStep_s = 0.05;        // the sim's step, sim seconds
constexpr double kLossTimeout_s = 1.0;  // --offboard-loss-timeout (PX4's COM_OF_LOSS_T)
const mav::CommandLong kOffboard = mav::test::px4_offboard();
const mav::CommandLong kHold = mav::test::px4_hold();
const mav::CommandLong kArm = mav::test::arm();
constexpr std::uint32_t kHoldMode = mav::px4_custom_mode(4, 3);
constexpr std::uint32_t kOffboardMode = mav::px4_custom_mode(6);

// Wall seconds of `sim_s` sim seconds.
double wall(double sim_s) { return sim_s / kRate; }

struct Heard {
  double wall_s = 0.0;
  mav::ReceivedFrame frame;
  template <typename Message>
  const Message* as() const {
    return std::get_if<Message>(&frame.message);
  }
};
using Condition = std::function<bool(const Heard&)>;

// What the offboard computer knew when it sent its latest streamed setpoint: the time_boot_ms of
// the last LOCAL_POSITION_NED it had heard (its link read dry just before), and how long reading
// dry and sending took (wall seconds).
struct StreamedSend {
  std::optional<std::uint32_t> heard_boot_ms;
  double window_s = 0.0;
};

// A minimal offboard computer (system 1, component 191) on its own udp: link: it answers the
// peer it heard, streams a setpoint each sim step while told to, and sends a HEARTBEAT each sim
// second. Single-threaded: everything happens inside pump_until().
class OffboardComputer {
 public:
  // Listens on the first free port from a per-process start.
  explicit OffboardComputer(std::optional<bus::BusKey> key = std::nullopt, std::uint8_t link_id = 7)
      : parser_(key),
        writer_(1, mav::kComponentOnboardComputer,
                key ? std::optional<mav::SigningIdentity>(mav::SigningIdentity{*key, link_id})
                    : std::nullopt),
        buffer_(65536) {
    for (int attempt = 0; attempt < 50 && !link_; ++attempt) {
      port_ = 20000 + (static_cast<int>(getpid()) * 7 + attempt * 13) % 30000;
      mav::LinkOpening opening = mav::open_link("udp:127.0.0.1:" + std::to_string(port_));
      link_ = std::move(opening.link);
    }
  }

  bool opened() const { return link_ != nullptr; }
  int port() const { return port_; }

  void stream(std::optional<mav::SetPositionTargetLocalNed> setpoint) {
    streamed_ = setpoint;
    next_setpoint_s_ = wall_now_s();
  }
  const StreamedSend& last_streamed() const { return last_streamed_; }
  // The time_boot_ms of the latest LOCAL_POSITION_NED heard, if any.
  std::optional<std::uint32_t> latest_boot_ms() const { return latest_boot_ms_; }
  std::optional<mav::LocalPositionNed> latest_position() const { return latest_position_; }

  bool send(const mav::Message& message) { return send_bytes(frame_of(message)); }
  bool send_bytes(const std::vector<std::uint8_t>& bytes) {
    const bool sent = link_->send(bytes);
    EXPECT_TRUE(sent) << link_->error();
    return sent;
  }
  std::vector<std::uint8_t> frame_of(const mav::Message& message) {
    return writer_.write(message, bus::system_signature_timestamp());
  }

  // Receives (and streams) until `condition` holds for a frame heard, or timeout_s (wall) passes.
  bool pump_until(const Condition& condition, double timeout_s) {
    const double deadline_s = wall_now_s() + timeout_s;
    for (;;) {
      double now_s = wall_now_s();
      if (streamed_ && now_s >= next_setpoint_s_) {
        const double reading_from_s = wall_now_s();
        bool held = false;
        while (receive_one(0, condition, held)) {
        }
        last_streamed_.heard_boot_ms = latest_boot_ms_;
        send(*streamed_);
        last_streamed_.window_s = wall_now_s() - reading_from_s;
        // On schedule, but no burst after a stall of this thread.
        next_setpoint_s_ = std::max(next_setpoint_s_ + wall(kStep_s), now_s);
        if (held) return true;
      }
      if (peer_known_ && now_s >= next_heartbeat_s_) {
        mav::Heartbeat beat;
        beat.type = mav::kTypeOnboardController;
        beat.autopilot = mav::kAutopilotInvalid;
        send(beat);
        next_heartbeat_s_ = now_s + wall(1.0);
      }
      now_s = wall_now_s();
      if (now_s >= deadline_s) return false;
      double wait_s = std::min(deadline_s - now_s, 0.01);
      if (streamed_) wait_s = std::min(wait_s, std::max(0.0, next_setpoint_s_ - now_s));
      bool held = false;
      receive_one(static_cast<int>(std::ceil(wait_s * 1000.0)), condition, held);
      if (held) return true;
    }
  }
  void pump_for(double duration_s) {
    pump_until([](const Heard&) { return false; }, duration_s);
  }
  // Sends `command` and waits (wall seconds) for its COMMAND_ACK.
  std::optional<mav::CommandAck> ask(const mav::CommandLong& command, double timeout_s = 3.0) {
    std::optional<mav::CommandAck> ack;
    send(command);
    pump_until(
        [&](const Heard& heard_frame) {
          const auto* answer = heard_frame.as<mav::CommandAck>();
          if (answer == nullptr || answer->command != command.command) return false;
          ack = *answer;
          return true;
        },
        timeout_s);
    return ack;
  }
  // Streams `setpoint` until the vehicle reports its position (wall seconds at most).
  bool fly_to(const mav::SetPositionTargetLocalNed& setpoint, double timeout_s) {
    stream(setpoint);
    return pump_until(
        [&](const Heard& heard_frame) {
          const auto* position = heard_frame.as<mav::LocalPositionNed>();
          return position != nullptr && std::abs(position->x - setpoint.x) < 0.01f &&
                 std::abs(position->y - setpoint.y) < 0.01f;
        },
        timeout_s);
  }

  std::vector<Heard> heard;  // every frame taken, in order

 private:
  // Reads one datagram, waiting timeout_ms at most; whether one came. `held` is set when
  // `condition` held for one of its frames.
  bool receive_one(int timeout_ms, const Condition& condition, bool& held) {
    const long size = link_->receive(buffer_, timeout_ms);
    if (size <= 0) return false;
    bool took = false;
    parser_.feed(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(size)),
                 bus::system_signature_timestamp(), [&](const mav::ReceivedFrame& frame) {
                   took = true;
                   heard.push_back({wall_now_s(), frame});
                   if (const auto* position = heard.back().as<mav::LocalPositionNed>()) {
                     latest_boot_ms_ = position->time_boot_ms;
                     latest_position_ = *position;
                   }
                   if (!held && condition(heard.back())) held = true;
                 });
    if (took) {
      link_->confirm_last_sender();
      peer_known_ = true;
    }
    return true;
  }

  std::unique_ptr<mav::Link> link_;
  int port_ = 0;
  mav::FrameParser parser_;
  mav::FrameWriter writer_;
  std::vector<std::uint8_t> buffer_;
  bool peer_known_ = false;
  std::optional<mav::SetPositionTargetLocalNed> streamed_;
  double next_setpoint_s_ = 0.0, next_heartbeat_s_ = 0.0;
  StreamedSend last_streamed_;
  std::optional<std::uint32_t> latest_boot_ms_;
  std::optional<mav::LocalPositionNed> latest_position_;
};

// Publishes `command` on ALOFT_COMMAND through `probe` every step of sim time (10 ms), as aloftd
// does, from its own thread, until destroyed.
class CommandStream {
 public:
  CommandStream(BusProbe& probe, const command_t& command)
      : thread_([this, &probe, bytes = bus::encode(command)] {
          while (!stop_.load()) {
            probe.publish_raw("ALOFT_COMMAND", bytes);
            std::this_thread::sleep_for(std::chrono::duration<double>(wall(kStep_s)));
          }
        }) {}
  ~CommandStream() {
    stop_.store(true);
    thread_.join();
  }
  CommandStream(const CommandStream&) = delete;
  CommandStream& operator=(const CommandStream&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

std::unique_ptr<ChildProcess> start_sim(int lcm_port, const std::string& tag,
                                        const std::vector<std::string>& extra) {
  std::vector<std::string> argv{ALOFT_SIM_PATH, "--scenario",    kDefaultScenario, "--rate", "5",
                                "--lcm-url",    url_of(lcm_port)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-sim");
}

std::unique_ptr<ChildProcess> start_mavlink_sim(int lcm_port, const OffboardComputer& computer,
                                                const std::string& tag,
                                                const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{"--mavlink", "udpout:127.0.0.1:" + std::to_string(computer.port()),
                                "--offboard-loss-timeout", std::to_string(kLossTimeout_s)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return start_sim(lcm_port, tag, argv);
}

Condition heartbeat_from_the_autopilot(std::uint8_t system_id = 1) {
  return [system_id](const Heard& heard_frame) {
    return heard_frame.as<mav::Heartbeat>() != nullptr &&
           heard_frame.frame.header.system_id == system_id &&
           heard_frame.frame.header.component_id == mav::kComponentAutopilot;
  };
}

bool is_hold_heartbeat(const Heard& heard_frame) {
  const auto* beat = heard_frame.as<mav::Heartbeat>();
  return beat != nullptr && beat->custom_mode == kHoldMode;
}

// Streams a setpoint for 1.5 s of sim time (PX4 wants 1 s of it), then takes OFFBOARD and arms,
// and waits for the HEARTBEAT that says so.
void take_off(OffboardComputer& computer, const mav::SetPositionTargetLocalNed& setpoint,
              const ChildProcess& sim) {
  computer.stream(setpoint);
  computer.pump_for(wall(1.5));
  const std::optional<mav::CommandAck> offboard = computer.ask(kOffboard);
  ASSERT_TRUE(offboard) << sim.stderr_text();
  ASSERT_EQ(offboard->result, mav::kResultAccepted) << sim.stderr_text();
  const std::optional<mav::CommandAck> armed = computer.ask(kArm);
  ASSERT_TRUE(armed);
  ASSERT_EQ(armed->result, mav::kResultAccepted);
  ASSERT_TRUE(computer.pump_until(
      [](const Heard& heard_frame) {
        const auto* beat = heard_frame.as<mav::Heartbeat>();
        return beat != nullptr && beat->custom_mode == kOffboardMode &&
               (beat->base_mode & mav::kModeFlagSafetyArmed) != 0;
      },
      2.0));
}

// The number `pattern`'s one group captures in the sim's final "MAVLink summary:" line, e.g.
// "setpoints ([0-9]+) taken"; -1 if the line or the pattern is absent.
long summary_count(const std::string& err, const std::string& pattern) {
  std::smatch line;
  if (!std::regex_search(err, line, std::regex("MAVLink summary: [^\n]*"))) return -1;
  const std::string text = line.str();
  std::smatch count;
  if (!std::regex_search(text, count, std::regex(pattern))) return -1;
  return std::stol(count[1]);
}

// Every number `pattern`'s one group captures in `text`, in order.
std::vector<double> all_numbers(const std::string& text, const std::string& pattern) {
  std::vector<double> numbers;
  const std::regex expression(pattern);
  for (auto match = std::sregex_iterator(text.begin(), text.end(), expression);
       match != std::sregex_iterator(); ++match)
    numbers.push_back(std::stod((*match)[1]));
  return numbers;
}

// The largest time_boot_ms of the LOCAL_POSITION_NEDs heard before wall time `until_s`.
std::optional<std::uint32_t> latest_boot_ms_before(const std::vector<Heard>& heard,
                                                   double until_s) {
  std::optional<std::uint32_t> latest;
  for (const Heard& heard_frame : heard)
    if (const auto* position = heard_frame.as<mav::LocalPositionNed>();
        position != nullptr && heard_frame.wall_s < until_s)
      latest = std::max(latest.value_or(0), position->time_boot_ms);
  return latest;
}

TEST(SimMavlink, AnOffboardComputerTakesOffboardFliesToAPointAndLosingItsStreamHolds) {
  OffboardComputer computer;
  ASSERT_TRUE(computer.opened());
  const int lcm_port = 7851;
  BusProbe probe(url_of(lcm_port));
  auto sim = start_mavlink_sim(lcm_port, computer, "offboard");

  // The sim's HEARTBEAT: PX4, a quadrotor, disarmed in HOLD; then its home, the mission's start
  // (10, 10) as north 10, east 10.
  ASSERT_TRUE(computer.pump_until(heartbeat_from_the_autopilot(), 10.0)) << sim->stderr_text();
  const mav::Heartbeat first = *computer.heard.back().as<mav::Heartbeat>();
  EXPECT_EQ(first.autopilot, mav::kAutopilotPx4);
  EXPECT_EQ(first.type, mav::kTypeQuadrotor);
  EXPECT_EQ(first.custom_mode, kHoldMode);
  EXPECT_EQ(first.base_mode & mav::kModeFlagSafetyArmed, 0);
  std::optional<mav::HomePosition> home;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& heard_frame) {
        if (const auto* position = heard_frame.as<mav::HomePosition>()) home = *position;
        return home.has_value();
      },
      wall(3.0)));
  EXPECT_FLOAT_EQ(home->x, 10.0f);
  EXPECT_FLOAT_EQ(home->y, 10.0f);

  // OFFBOARD: refused without a stream and after 0.4 s of one, taken after 1.5 s.
  std::optional<mav::CommandAck> ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack) << sim->stderr_text();
  EXPECT_EQ(ack->result, mav::kResultTemporarilyRejected);
  EXPECT_EQ(ack->target_component, mav::kComponentOnboardComputer);
  computer.stream(position_setpoint(10, 10, 0));
  computer.pump_for(wall(0.4));
  ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultTemporarilyRejected);
  computer.pump_for(wall(1.1));
  ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultAccepted) << sim->stderr_text();
  ack = computer.ask(kArm);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultAccepted);
  EXPECT_TRUE(computer.pump_until(
      [](const Heard& heard_frame) {
        const auto* beat = heard_frame.as<mav::Heartbeat>();
        return beat != nullptr && beat->custom_mode == kOffboardMode &&
               (beat->base_mode & mav::kModeFlagSafetyArmed) != 0;
      },
      2.0));

  // Fly to north 40, east 10 (aloft (10, 40): 30 m along x = 10, clear of every building),
  // facing 0.7 rad east of north. Garbage on the way: ten datagrams of bytes that are no start
  // marker (640 garbage bytes), a frame with a broken checksum, a NaN setpoint.
  const auto there = position_setpoint(40, 10, 0.7f);
  computer.stream(there);
  computer.pump_for(wall(0.3));
  std::mt19937 engine(17);
  std::uniform_int_distribution<int> not_a_marker(0, 0xFC);
  for (int datagram = 0; datagram < 10; ++datagram) {
    std::vector<std::uint8_t> garbage(64);
    for (std::uint8_t& byte : garbage) byte = static_cast<std::uint8_t>(not_a_marker(engine));
    computer.send_bytes(garbage);
  }
  std::vector<std::uint8_t> broken = computer.frame_of(there);
  broken[mav::kHeaderSize_bytes] ^= 0x01;  // the payload's first byte
  computer.send_bytes(broken);
  auto nan = there;
  nan.x = std::numeric_limits<float>::quiet_NaN();
  computer.send(nan);
  // The payload still reads ALOFT_COMMAND through the intake: garbage there is refused, counted.
  const std::int64_t drops_before = udp_receive_buffer_drops();
  for (int message = 0; message < 5; ++message)
    probe.publish_raw("ALOFT_COMMAND", {1, 2, 3, 4, 5, 6, 7});
  ASSERT_TRUE(computer.fly_to(there, wall(10.0)))
      << "last at " << (computer.latest_position() ? computer.latest_position()->x : -1) << ", "
      << (computer.latest_position() ? computer.latest_position()->y : -1) << "\n"
      << sim->stderr_text();
  EXPECT_FLOAT_EQ(computer.latest_position()->z, mav::test::kSetpointDown_m);
  std::optional<mav::Attitude> attitude;
  std::optional<mav::PositionTargetLocalNed> target;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& heard_frame) {
        if (const auto* heard_attitude = heard_frame.as<mav::Attitude>())
          attitude = *heard_attitude;
        if (const auto* heard_target = heard_frame.as<mav::PositionTargetLocalNed>())
          target = *heard_target;
        return attitude && target;
      },
      1.0));
  EXPECT_NEAR(attitude->yaw, 0.7f, 1e-5);
  EXPECT_FLOAT_EQ(target->x, 40.0f);
  EXPECT_FLOAT_EQ(target->y, 10.0f);

  // Stop streaming: HOLD, in sim time, within [T, T + 2 steps] of the telemetry heard when the
  // last setpoint went (T the loss timeout). Derived: the sim stamps a frame with the time s of
  // the step about to be flown, and reads its link dry just before each step. The computer read
  // its link dry just before sending, its latest LOCAL_POSITION_NED then stamped h (sent after the
  // step that ended at h), so the sim had not yet flown past h when that telemetry went: s >= h.
  // While the computer read and sent (a window of microseconds), the sim can have flown at most
  // one more step, and the setpoint is read before the step after the one then flying: s <= h + 2
  // steps. Steps are on the 0.05 s grid and the loss rule holds at the first step starting T after
  // s (with 1e-6 s of tolerance): HOLD at X = s + T, in the step whose telemetry, sent with the
  // HOLD HEARTBEAT, is stamped X + one step. A window longer than a step (this test's thread
  // preempted between reading and sending) widens the upper end by the steps it spans. The
  // sim's own stalls widen nothing: it reads before every step and does not fly a stall in a burst.
  computer.stream(std::nullopt);
  const StreamedSend last_send = computer.last_streamed();
  ASSERT_TRUE(last_send.heard_boot_ms);
  const std::size_t before_hold = computer.heard.size();
  ASSERT_TRUE(computer.pump_until(is_hold_heartbeat, wall(kLossTimeout_s) + 3.0))
      << sim->stderr_text();
  std::optional<std::uint32_t> hold_step_end_ms;
  for (std::size_t index = before_hold; index < computer.heard.size(); ++index) {
    if (!is_hold_heartbeat(computer.heard[index])) continue;
    for (std::size_t after = index + 1; after < computer.heard.size() && !hold_step_end_ms; ++after)
      if (const auto* position = computer.heard[after].as<mav::LocalPositionNed>())
        hold_step_end_ms = position->time_boot_ms;
    if (!hold_step_end_ms)
      computer.pump_until(
          [&](const Heard& heard_frame) {
            if (const auto* position = heard_frame.as<mav::LocalPositionNed>())
              hold_step_end_ms = position->time_boot_ms;
            return hold_step_end_ms.has_value();
          },
          1.0);
    break;
  }
  ASSERT_TRUE(hold_step_end_ms);
  const double heard_s = *last_send.heard_boot_ms / 1000.0;
  const double hold_s = *hold_step_end_ms / 1000.0 - kStep_s;
  const double window_steps = std::floor(last_send.window_s * kRate / kStep_s);
  std::cout << "HOLD at " << hold_s << " s of sim time, " << hold_s - heard_s
            << " s after the telemetry heard with the last setpoint (window "
            << last_send.window_s * 1e3 << " ms)\n";
  EXPECT_GE(hold_s - heard_s, kLossTimeout_s - 1e-3);
  EXPECT_LE(hold_s - heard_s, kLossTimeout_s + (2 + window_steps) * kStep_s + 1e-3);
  computer.pump_for(wall(0.2));
  bool told = false;
  for (const Heard& heard_frame : computer.heard)
    if (const auto* text = heard_frame.as<mav::StatusText>())
      told = told || text->text == "Offboard control lost: HOLD";
  EXPECT_TRUE(told);

  // HOLD does not go back to OFFBOARD by itself, setpoints or not; the vehicle hovers there.
  const std::size_t since = computer.heard.size();
  computer.stream(there);
  computer.pump_for(wall(1.5));
  computer.stream(std::nullopt);
  int beats = 0;
  for (std::size_t index = since; index < computer.heard.size(); ++index) {
    if (const auto* beat = computer.heard[index].as<mav::Heartbeat>()) {
      ++beats;
      EXPECT_EQ(beat->custom_mode, kHoldMode);
    }
    if (const auto* position = computer.heard[index].as<mav::LocalPositionNed>()) {
      EXPECT_NEAR(position->x, 40.0f, 0.01f);
      EXPECT_FLOAT_EQ(position->vx, 0.0f);
    }
  }
  EXPECT_GE(beats, 1);

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_NE(err.find("OFFBOARD at "), std::string::npos) << err;
  EXPECT_NE(err.find("armed at "), std::string::npos) << err;
  EXPECT_NE(err.find("MAVLink refused by "), std::string::npos) << err;
  // The log's time of the loss is the one the telemetry gave.
  const std::vector<double> lost_at = all_numbers(err, "offboard lost: HOLD at ([0-9.]+) s");
  ASSERT_EQ(lost_at.size(), 1u) << err;
  EXPECT_NEAR(lost_at[0], hold_s, 1e-3);
  // Every garbage byte counted (a broken frame's bytes after its marker may count as garbage
  // too, at most its length), the broken frame, the NaN setpoint.
  const long garbage = summary_count(err, "([0-9]+) garbage bytes");
  EXPECT_GE(garbage, 640) << err;
  EXPECT_LE(garbage, 640 + static_cast<long>(broken.size())) << err;
  EXPECT_EQ(summary_count(err, "([0-9]+) bad checksum"), 1) << err;
  EXPECT_EQ(summary_count(err, "([0-9]+) not finite"), 1) << err;
  // Frames: every setpoint and command and the HEARTBEATs; setpoints: those streamed while the
  // sim listened, at one a step for more than 4 s of sim time.
  EXPECT_GT(summary_count(err, "([0-9]+) frames taken"), 80) << err;
  EXPECT_GT(summary_count(err, "setpoints ([0-9]+) taken"), 80) << err;
  EXPECT_EQ(summary_count(err, "offboard lost ([0-9]+) time"), 1) << err;
  std::smatch invalid;
  ASSERT_TRUE(std::regex_search(err, invalid, std::regex("; ([0-9]+) invalid command\\(s\\)")));
  EXPECT_LE(std::stol(invalid[1]), 5);
  EXPECT_GE(std::stol(invalid[1]), 5 - (udp_receive_buffer_drops() - drops_before));
  EXPECT_NE(sim->stdout_text().find("{\"value\": "), std::string::npos);
  // The world went on LCM, the vehicle did not: ALOFT_VEHICLE_STATE is the bridge's.
  EXPECT_TRUE(probe.last_score().has_value());
  EXPECT_TRUE(probe.vehicles().empty());
}

TEST(SimMavlink, AStalledSimReadsItsLinkBeforeFlyingOnAndFliesNoBurst) {
  // SIGSTOP holds the sim for half a second (2.5 s of sim time) while the computer streams on.
  // Flown as a burst of 50 steps before the link is read, that second would lose OFFBOARD; the
  // sim instead reads what queued before its next step and skips the stall.
  OffboardComputer computer;
  ASSERT_TRUE(computer.opened());
  auto sim = start_mavlink_sim(7853, computer, "stall");
  ASSERT_TRUE(computer.pump_until(heartbeat_from_the_autopilot(), 10.0)) << sim->stderr_text();
  take_off(computer, position_setpoint(10, 150, 1.57f), *sim);
  if (HasFatalFailure()) return;
  computer.pump_for(wall(1.0));

  const double stall_s = 0.5;
  const double stopped_s = wall_now_s();
  sim->send(SIGSTOP);
  computer.pump_for(stall_s);
  const double resumed_s = wall_now_s();
  sim->send(SIGCONT);
  computer.pump_for(wall(3.0));
  const double ended_s = wall_now_s();
  const std::optional<std::uint32_t> before_ms = latest_boot_ms_before(computer.heard, resumed_s);
  const std::optional<std::uint32_t> after_ms = computer.latest_boot_ms();
  ASSERT_TRUE(before_ms && after_ms);
  // Sim time went on at the rate after the stall, plus at most the steps a catch-up flies back to
  // back (two) and the one or two in flight when it stopped: 0.5 s of slack. A burst would add
  // the stall's 2.5 s.
  const double flown_s = (*after_ms - *before_ms) / 1000.0;
  std::cout << "sim time " << flown_s << " s over " << ended_s - resumed_s
            << " s of wall time after the stall\n";
  EXPECT_LE(flown_s, (ended_s - resumed_s) * kRate + 0.5);
  EXPECT_GE(flown_s, 0.5 * (ended_s - resumed_s) * kRate);
  const long holds_after_stall =
      std::count_if(computer.heard.begin(), computer.heard.end(), [&](const Heard& heard_frame) {
        return heard_frame.wall_s >= stopped_s && is_hold_heartbeat(heard_frame);
      });
  EXPECT_EQ(holds_after_stall, 0);
  computer.stream(std::nullopt);

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_EQ(err.find("offboard lost: HOLD"), std::string::npos) << err;
  EXPECT_EQ(summary_count(err, "offboard lost ([0-9]+) time"), 0) << err;
  // The stall is said, once a period and at the end.
  EXPECT_NE(err.find("stall(s) by "), std::string::npos) << err;
  EXPECT_NE(err.find("s of wall time not flown"), std::string::npos) << err;
}

TEST(SimMavlink, OnLcmTooAStalledSimReadsItsCommandsBeforeFlyingOn) {
  // The LCM face's live loop, stalled the same way while a command stream goes on: were the
  // stall flown as a burst before LCM is read, the command timeout (1 s) would make it hover.
  const int lcm_port = 7854;
  BusProbe probe(url_of(lcm_port));
  auto sim = start_sim(lcm_port, "stall-lcm", {"--command-timeout", "1"});
  command_t fly{};
  fly.sequence = 1;
  fly.action = command_t::ACTION_FLY;
  fly.waypoints = {waypoint_t{150.0, 10.0}};
  fly.num_waypoints = 1;
  const CommandStream commands(probe, fly);
  ASSERT_TRUE(BusProbe::wait_for(
      [&] {
        const std::vector<TimedVehicle> states = probe.vehicles();
        return !states.empty() && states.back().state.mode == vehicle_state_t::MODE_FLYING &&
               states.back().state.sim_time_s > 1.0;
      },
      10.0))
      << sim->stderr_text();

  const double stall_s = 0.5;
  sim->send(SIGSTOP);
  std::this_thread::sleep_for(std::chrono::duration<double>(stall_s));
  const double resumed_s = wall_now_s();
  sim->send(SIGCONT);
  std::this_thread::sleep_for(std::chrono::duration<double>(wall(3.0)));
  const double ended_s = wall_now_s();
  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();

  const std::string err = sim->stderr_text();
  EXPECT_EQ(err.find("no command for"), std::string::npos) << err;
  EXPECT_NE(err.find("stall(s) by "), std::string::npos) << err;
  double before_s = -1.0, after_s = -1.0;
  int not_flying = 0;  // after the stall
  for (const TimedVehicle& state : probe.vehicles()) {
    if (state.wall_s < resumed_s) before_s = std::max(before_s, state.state.sim_time_s);
    if (state.wall_s <= ended_s) after_s = std::max(after_s, state.state.sim_time_s);
    if (state.wall_s >= resumed_s && state.wall_s <= ended_s)
      not_flying += state.state.mode != vehicle_state_t::MODE_FLYING;
  }
  EXPECT_EQ(not_flying, 0);
  ASSERT_GE(before_s, 0.0);
  // As in the MAVLink test: no burst of the stall's 2.5 s.
  EXPECT_LE(after_s - before_s, (ended_s - resumed_s) * kRate + 0.5);
}

// Where the default scenario's target t1 truly is, by sim time: its motion does not depend on
// the vehicle's (lib/sim/simulator.hpp), so a Simulator of the same scenario, hovering, tells.
class TargetTruth {
 public:
  explicit TargetTruth(double until_s) {
    ScenarioLoadResult loaded = load_scenario_source(kDefaultScenario);
    if (!loaded.scenario) throw std::runtime_error("TargetTruth: " + kDefaultScenario);
    Simulator truth(std::move(*loaded.scenario));
    std::size_t target = 0;
    while (truth.mission().agents[target].id != "t1") ++target;
    Command hover;
    hover.sequence = 1;
    while (truth.time_s() < until_s) {
      positions_.push_back(truth.agent_position(target));
      truth.step(kStep_s, hover);
    }
  }
  Vec2 at(double time_s) const {
    const auto step = static_cast<std::size_t>(std::max(0.0, std::round(time_s / kStep_s)));
    return positions_[std::min(step, positions_.size() - 1)];
  }

 private:
  std::vector<Vec2> positions_;
};

TEST(SimMavlink, AClassifyIntentOnLcmClassifiesTheTargetAndLandingInAFinishAreaFinishes) {
  // The payload's intent comes on LCM (ALOFT_COMMAND classify t1) while the computer flies the
  // vehicle over MAVLink 8 m south of the target, facing it; then NAV_LAND inside a finish area
  // is the mission's finish, and the sim ends by itself.
  const TargetTruth truth(120.0);
  OffboardComputer computer;
  ASSERT_TRUE(computer.opened());
  const int lcm_port = 7855;
  BusProbe probe(url_of(lcm_port));
  auto sim = start_mavlink_sim(lcm_port, computer, "classify-land");
  ASSERT_TRUE(computer.pump_until(heartbeat_from_the_autopilot(), 10.0)) << sim->stderr_text();

  // Around the L-shaped building: along y = 20 to aloft (165, 20), then north to (150, 76).
  const auto east = position_setpoint(20, 165);
  take_off(computer, east, *sim);
  if (HasFatalFailure()) return;
  ASSERT_TRUE(computer.fly_to(east, wall(30.0))) << sim->stderr_text();
  ASSERT_TRUE(computer.fly_to(position_setpoint(76, 150), wall(15.0))) << sim->stderr_text();

  command_t classify{};
  classify.sequence = 1;
  classify.action = command_t::ACTION_CLASSIFY;
  classify.target_id = "t1";
  classify.camera_heading_rad = 1.57;  // unused over MAVLink: the camera points with the yaw
  std::optional<CommandStream> payload;
  payload.emplace(probe, classify);
  // Chase: every quarter of a sim second a setpoint 8 m south of where the target is, yawed at it.
  double next_chase_s = 0.0;
  const auto chase = [&](const Heard& heard_frame) {
    const auto* position = heard_frame.as<mav::LocalPositionNed>();
    if (position != nullptr && position->time_boot_ms / 1000.0 >= next_chase_s) {
      const double now_s = position->time_boot_ms / 1000.0;
      next_chase_s = now_s + 0.25;
      const Vec2 target = truth.at(now_s + 0.25);
      const float yaw_rad =
          static_cast<float>(std::atan2(target.x() - position->y, target.y() - position->x));
      computer.stream(position_setpoint(static_cast<float>(target.y() - 8.0),
                                        static_cast<float>(target.x()), yaw_rad));
    }
    const std::optional<score_t> score = probe.last_score();
    return score && score->classified_targets >= 1;
  };
  ASSERT_TRUE(computer.pump_until(chase, wall(40.0))) << sim->stderr_text();
  payload.reset();

  // Into the finish area [175, 195] x [5, 25] by its east side, and land.
  ASSERT_TRUE(computer.fly_to(position_setpoint(76, 160), wall(15.0))) << sim->stderr_text();
  ASSERT_TRUE(computer.fly_to(position_setpoint(15, 185), wall(15.0))) << sim->stderr_text();
  const std::optional<mav::CommandAck> landed =
      computer.ask(mav::test::command_long(mav::kCommandNavLand));
  ASSERT_TRUE(landed) << sim->stderr_text();
  EXPECT_EQ(landed->result, mav::kResultAccepted);
  computer.stream(std::nullopt);
  computer.pump_for(0.2);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();

  const std::string err = sim->stderr_text();
  EXPECT_NE(err.find("the payload classifies t1 at "), std::string::npos) << err;
  EXPECT_NE(err.find("the payload stops classifying at "), std::string::npos) << err;
  EXPECT_NE(err.find("landed at "), std::string::npos) << err;
  EXPECT_NE(err.find("episode over: finished at "), std::string::npos) << err;
  const std::string summary = sim->stdout_text();
  EXPECT_NE(summary.find("\"classified\": 1"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"finished\": true"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"finish_reward\": 20"), std::string::npos) << summary;
}

TEST(SimMavlink, WithAKeyOnlyFreshFramesSignedWithItAreTakenAndRefusalsAreToldOnceASecond) {
  const bus::BusKey key = write_bus_key(kWork + "/mavlink.key", 21);
  const bus::BusKey wrong = write_bus_key(kWork + "/wrong-mavlink.key", 22);
  OffboardComputer computer(key);
  ASSERT_TRUE(computer.opened());
  auto sim = start_mavlink_sim(7852, computer, "signed", {"--mavlink-key", kWork + "/mavlink.key"});
  ASSERT_TRUE(computer.pump_until(heartbeat_from_the_autopilot(), 10.0)) << sim->stderr_text();
  EXPECT_TRUE(computer.heard.back().frame.signature_verified);
  const auto is_ack = [](const Heard& heard_frame) {
    return heard_frame.as<mav::CommandAck>() != nullptr;
  };

  // Unsigned, and signed with another key: not taken, so not answered.
  mav::FrameWriter unsigned_writer(1, mav::kComponentOnboardComputer);
  computer.send_bytes(unsigned_writer.write(kHold));
  mav::FrameWriter forger(1, mav::kComponentOnboardComputer, mav::SigningIdentity{wrong, 7});
  computer.send_bytes(forger.write(kHold, bus::system_signature_timestamp()));
  EXPECT_FALSE(computer.pump_until(is_ack, wall(2.0)));
  // A genuine frame is answered once; the same bytes again are a replay, not answered.
  const std::vector<std::uint8_t> genuine = computer.frame_of(kHold);
  computer.send_bytes(genuine);
  ASSERT_TRUE(computer.pump_until(is_ack, 3.0)) << sim->stderr_text();
  EXPECT_EQ(computer.heard.back().as<mav::CommandAck>()->result, mav::kResultAccepted);
  computer.send_bytes(genuine);
  EXPECT_FALSE(computer.pump_until(is_ack, wall(2.0)));

  // Unsigned frames for 5 s of sim time, one a step: refused all along, told once a second.
  const int flood_steps = 100;
  for (int step = 0; step < flood_steps; ++step) {
    computer.send_bytes(unsigned_writer.write(kHold));
    computer.pump_for(wall(kStep_s));
  }

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_EQ(summary_count(err, "([0-9]+) unsigned"), 1 + flood_steps) << err;
  EXPECT_EQ(summary_count(err, "([0-9]+) bad signature"), 1) << err;
  EXPECT_EQ(summary_count(err, "([0-9]+) replayed"), 1) << err;
  EXPECT_NE(err.find("(signed)"), std::string::npos) << err;
  // The refusal lines, at sim times: in the loop at least a second apart (the last, at the end,
  // may come sooner); over the flood's 5 s at least four of them, and never more than one for
  // each second of the run.
  const std::vector<double> told_at = all_numbers(err, "MAVLink refused by ([0-9.]+) s:");
  ASSERT_GE(told_at.size(), 5u) << err;
  for (std::size_t line = 1; line + 1 < told_at.size(); ++line)
    EXPECT_GE(told_at[line] - told_at[line - 1], 1.0 - 1e-3) << err;
  const std::vector<double> ended_at = all_numbers(err, "stopped at ([0-9.]+) s");
  ASSERT_EQ(ended_at.size(), 1u) << err;
  EXPECT_LE(static_cast<double>(told_at.size()), ended_at[0] + 1.0) << err;
}

TEST(SimMavlink, TheAutopilotIsTheSystemItIsToldToBe) {
  OffboardComputer computer;
  ASSERT_TRUE(computer.opened());
  auto sim = start_mavlink_sim(7856, computer, "system-id", {"--mavlink-system-id", "2"});
  // Its frames go out as system 2; it obeys system 2's commands, and not system 1's.
  ASSERT_TRUE(computer.pump_until(heartbeat_from_the_autopilot(2), 10.0)) << sim->stderr_text();
  const std::optional<mav::CommandAck> ack = computer.ask(mav::test::px4_hold(2));
  ASSERT_TRUE(ack) << sim->stderr_text();
  EXPECT_EQ(ack->result, mav::kResultAccepted);
  EXPECT_EQ(computer.heard.back().frame.header.system_id, 2);
  EXPECT_FALSE(computer.ask(kHold, wall(2.0)));
  for (const Heard& heard_frame : computer.heard) EXPECT_EQ(heard_frame.frame.header.system_id, 2);

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_EQ(summary_count(err, "; ([0-9]+) for another system or component"), 1) << err;
  EXPECT_NE(err.find("the vehicle as PX4 (system 2)"), std::string::npos) << err;
}

}  // namespace
}  // namespace aloft::hil
