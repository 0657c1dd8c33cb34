// aloft-sim --mavlink as a real process (ctest label `integration`): this test plays a minimal
// offboard computer over a real UDP link (mavlink::open_link "udp:127.0.0.1:PORT", the sim given
// "--mavlink udpout:127.0.0.1:PORT", as PX4 SITL and its companion), with the sim's world on a
// private LCM port (ttl=0) watched by a BusProbe.
// Times: the sim runs at --rate 1, so its sim seconds are wall seconds; the one timing bound
// (offboard loss) is derived where it is checked.
#include "hil_support.hpp"

#include "frame.hpp"
#include "link.hpp"
#include "messages.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <regex>
#include <string>
#include <variant>
#include <vector>

namespace aloft::hil {
namespace {

namespace mav = aloft::mavlink;

const std::string kSource = ALOFT_SOURCE_DIR;
const std::string kWork = SIM_MAVLINK_WORK_DIR;
constexpr double kStep_s = 0.05;        // the sim's step
constexpr double kLossTimeout_s = 1.0;  // --offboard-loss-timeout (PX4's COM_OF_LOSS_T)
constexpr float kDown_m = -20.0f;

std::string url_of(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::uint64_t signature_now() {
  return bus::timestamp_of_unix_us(
      static_cast<std::int64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                    std::chrono::system_clock::now().time_since_epoch())
                                    .count()));
}

mav::SetPositionTargetLocalNed setpoint(float north_m, float east_m, float yaw_rad) {
  mav::SetPositionTargetLocalNed sp;
  sp.x = north_m;
  sp.y = east_m;
  sp.z = kDown_m;
  sp.yaw = yaw_rad;
  sp.type_mask = mav::kPositionAndYaw;
  sp.coordinate_frame = mav::kFrameLocalNed;
  sp.target_system = 1;
  sp.target_component = 1;
  return sp;
}

mav::CommandLong command(std::uint16_t id, float param1 = 0, float param2 = 0, float param3 = 0) {
  mav::CommandLong c;
  c.command = id;
  c.param1 = param1;
  c.param2 = param2;
  c.param3 = param3;
  c.target_system = 1;
  c.target_component = 1;
  return c;
}
const mav::CommandLong kOffboard =
    command(mav::kCommandDoSetMode, mav::kModeFlagCustomModeEnabled, mav::kPx4MainOffboard);
const mav::CommandLong kHold = command(mav::kCommandDoSetMode, mav::kModeFlagCustomModeEnabled,
                                       mav::kPx4MainAuto, mav::kPx4SubAutoLoiter);
const mav::CommandLong kArm = command(mav::kCommandComponentArmDisarm, 1);
constexpr std::uint32_t kHoldMode = mav::px4_custom_mode(4, 3);
constexpr std::uint32_t kOffboardMode = mav::px4_custom_mode(6);

struct Heard {
  double wall_s = 0.0;
  mav::ReceivedFrame frame;
  template <typename T>
  const T* as() const {
    return std::get_if<T>(&frame.message);
  }
};

// A minimal offboard computer (system 1, component 191) on its own udp: link: it answers the
// peer it heard, streams a setpoint every 50 ms while told to, and sends a HEARTBEAT at 1 Hz.
// Single-threaded: everything happens inside pump_until().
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

  void stream(std::optional<mav::SetPositionTargetLocalNed> sp) {
    streamed_ = sp;
    next_setpoint_s_ = wall_now_s();
  }
  // When the last streamed setpoint went: just before its send() and just after.
  double last_setpoint_before_s() const { return last_setpoint_before_s_; }
  double last_setpoint_after_s() const { return last_setpoint_after_s_; }

  bool send(const mav::Message& message) {
    return send_bytes(writer_.write(message, signature_now()));
  }
  bool send_bytes(const std::vector<std::uint8_t>& bytes) {
    const bool sent = link_->send(bytes);
    EXPECT_TRUE(sent) << link_->error();
    return sent;
  }
  std::vector<std::uint8_t> frame_of(const mav::Message& message) {
    return writer_.write(message, signature_now());
  }

  // Receives (and streams) until `condition` holds for a frame heard, or timeout_s passes.
  bool pump_until(const std::function<bool(const Heard&)>& condition, double timeout_s) {
    const double deadline_s = wall_now_s() + timeout_s;
    for (;;) {
      double now_s = wall_now_s();
      if (streamed_ && now_s >= next_setpoint_s_) {
        last_setpoint_before_s_ = wall_now_s();
        send(*streamed_);
        last_setpoint_after_s_ = wall_now_s();
        // On schedule, but no burst after a stall of this thread.
        next_setpoint_s_ = std::max(next_setpoint_s_ + kStep_s, now_s);
      }
      if (link_peer_known_ && now_s >= next_heartbeat_s_) {
        mav::Heartbeat beat;
        beat.type = mav::kTypeOnboardController;
        beat.autopilot = mav::kAutopilotInvalid;
        send(beat);
        next_heartbeat_s_ = now_s + 1.0;
      }
      now_s = wall_now_s();
      if (now_s >= deadline_s) return false;
      double wait_s = std::min(deadline_s - now_s, 0.01);
      if (streamed_) wait_s = std::min(wait_s, std::max(0.0, next_setpoint_s_ - now_s));
      const long size = link_->receive(buffer_, static_cast<int>(std::ceil(wait_s * 1000.0)));
      if (size <= 0) continue;
      bool took = false, held = false;
      parser_.feed(std::span<const std::uint8_t>(buffer_.data(), static_cast<std::size_t>(size)),
                   signature_now(), [&](const mav::ReceivedFrame& frame) {
                     took = true;
                     heard.push_back({wall_now_s(), frame});
                     if (!held && condition(heard.back())) held = true;
                   });
      if (took) {
        link_->confirm_last_sender();
        link_peer_known_ = true;
      }
      if (held) return true;
    }
  }
  void pump_for(double duration_s) {
    pump_until([](const Heard&) { return false; }, duration_s);
  }
  // Sends `c` and waits for its COMMAND_ACK.
  std::optional<mav::CommandAck> ask(const mav::CommandLong& c, double timeout_s = 3.0) {
    std::optional<mav::CommandAck> ack;
    send(c);
    pump_until(
        [&](const Heard& h) {
          const auto* a = h.as<mav::CommandAck>();
          if (a == nullptr || a->command != c.command) return false;
          ack = *a;
          return true;
        },
        timeout_s);
    return ack;
  }

  std::vector<Heard> heard;  // every frame taken, in order

 private:
  std::unique_ptr<mav::Link> link_;
  int port_ = 0;
  mav::FrameParser parser_;
  mav::FrameWriter writer_;
  std::vector<std::uint8_t> buffer_;
  bool link_peer_known_ = false;
  std::optional<mav::SetPositionTargetLocalNed> streamed_;
  double next_setpoint_s_ = 0.0, next_heartbeat_s_ = 0.0;
  double last_setpoint_before_s_ = 0.0, last_setpoint_after_s_ = 0.0;
};

std::unique_ptr<ChildProcess> start_sim(int lcm_port, const OffboardComputer& computer,
                                        const std::string& tag,
                                        const std::vector<std::string>& extra = {}) {
  std::vector<std::string> argv{ALOFT_SIM_PATH,
                                "--scenario",
                                kSource + "/config/scenarios/default.yaml",
                                "--rate",
                                "1",
                                "--lcm-url",
                                url_of(lcm_port),
                                "--mavlink",
                                "udpout:127.0.0.1:" + std::to_string(computer.port()),
                                "--offboard-loss-timeout",
                                std::to_string(kLossTimeout_s)};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(argv, kWork + "/" + tag + "-sim");
}

bool is_heartbeat_from_the_autopilot(const Heard& h) {
  return h.as<mav::Heartbeat>() != nullptr && h.frame.header.system_id == 1 &&
         h.frame.header.component_id == mav::kComponentAutopilot;
}

// The number before `what` in the sim's final "MAVLink summary:" line; -1 if absent.
long summary_count(const std::string& err, const std::string& what) {
  std::smatch line;
  if (!std::regex_search(err, line, std::regex("MAVLink summary: [^\n]*"))) return -1;
  const std::string text = line.str();
  std::smatch count;
  if (!std::regex_search(text, count, std::regex("([0-9]+) " + what))) return -1;
  return std::stol(count[1]);
}

// A key of 32 bytes from a fixed seed, mode 0600, at `path`.
bus::BusKey write_key(const std::string& path, unsigned seed) {
  std::mt19937 engine(seed);
  std::array<std::uint8_t, bus::kKeySize_bytes> bytes{};
  for (std::uint8_t& byte : bytes) byte = static_cast<std::uint8_t>(engine());
  std::remove(path.c_str());
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  EXPECT_GE(fd, 0) << path;
  EXPECT_EQ(write(fd, bytes.data(), bytes.size()), static_cast<ssize_t>(bytes.size()));
  close(fd);
  return bus::BusKey(bytes);
}

TEST(SimMavlink, AnOffboardComputerTakesOffboardFliesToAPointAndLosingItsStreamHolds) {
  OffboardComputer computer;
  ASSERT_TRUE(computer.opened());
  const int lcm_port = 7851;
  BusProbe probe(url_of(lcm_port));
  auto sim = start_sim(lcm_port, computer, "offboard");

  // The sim's HEARTBEAT: PX4, a quadrotor, disarmed in HOLD; then its home, the mission's start
  // (10, 10) as north 10, east 10.
  ASSERT_TRUE(computer.pump_until(is_heartbeat_from_the_autopilot, 10.0)) << sim->stderr_text();
  const mav::Heartbeat first = *computer.heard.back().as<mav::Heartbeat>();
  EXPECT_EQ(first.autopilot, mav::kAutopilotPx4);
  EXPECT_EQ(first.type, mav::kTypeQuadrotor);
  EXPECT_EQ(first.custom_mode, kHoldMode);
  EXPECT_EQ(first.base_mode & mav::kModeFlagSafetyArmed, 0);
  std::optional<mav::HomePosition> home;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& h) {
        if (const auto* p = h.as<mav::HomePosition>()) home = *p;
        return home.has_value();
      },
      3.0));
  EXPECT_FLOAT_EQ(home->x, 10.0f);
  EXPECT_FLOAT_EQ(home->y, 10.0f);

  // OFFBOARD: refused without a stream and after 0.4 s of one, taken after 1.5 s.
  std::optional<mav::CommandAck> ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack) << sim->stderr_text();
  EXPECT_EQ(ack->result, mav::kResultTemporarilyRejected);
  EXPECT_EQ(ack->target_component, mav::kComponentOnboardComputer);
  computer.stream(setpoint(10, 10, 0));
  computer.pump_for(0.4);
  ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultTemporarilyRejected);
  computer.pump_for(1.1);
  ack = computer.ask(kOffboard);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultAccepted) << sim->stderr_text();
  ack = computer.ask(kArm);
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, mav::kResultAccepted);
  EXPECT_TRUE(computer.pump_until(
      [](const Heard& h) {
        const auto* beat = h.as<mav::Heartbeat>();
        return beat != nullptr && beat->custom_mode == kOffboardMode &&
               (beat->base_mode & mav::kModeFlagSafetyArmed) != 0;
      },
      2.0));

  // Fly to north 40, east 10 (aloft (10, 40): 30 m along x = 10, clear of every building),
  // facing 0.7 rad east of north. Garbage on the way: ten datagrams of bytes that are no start
  // marker (640 garbage bytes), a frame with a broken checksum, a NaN setpoint.
  const auto there = setpoint(40, 10, 0.7f);
  computer.stream(there);
  computer.pump_for(0.3);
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
  for (int k = 0; k < 5; ++k) probe.publish_raw("ALOFT_COMMAND", {1, 2, 3, 4, 5, 6, 7});
  std::optional<mav::LocalPositionNed> at;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& h) {
        const auto* p = h.as<mav::LocalPositionNed>();
        if (p == nullptr) return false;
        at = *p;
        return std::abs(p->x - 40.0f) < 0.01f && std::abs(p->y - 10.0f) < 0.01f;
      },
      10.0))
      << "last at " << (at ? at->x : -1) << ", " << (at ? at->y : -1) << "\n"
      << sim->stderr_text();
  EXPECT_FLOAT_EQ(at->z, kDown_m);
  std::optional<mav::Attitude> attitude;
  std::optional<mav::PositionTargetLocalNed> target;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& h) {
        if (const auto* a = h.as<mav::Attitude>()) attitude = *a;
        if (const auto* t = h.as<mav::PositionTargetLocalNed>()) target = *t;
        return attitude && target;
      },
      1.0));
  EXPECT_NEAR(attitude->yaw, 0.7f, 1e-5);
  EXPECT_FLOAT_EQ(target->x, 40.0f);
  EXPECT_FLOAT_EQ(target->y, 10.0f);

  // Stop streaming. The bound, derived: the sim reads a frame while it waits for its next step
  // and stamps it with its clock then, t, which it shows from one step before that step is due
  // (at wall d) until d. It holds in the step starting at t + T, which runs at wall d + T (R = 1)
  // and sends its HEARTBEAT at once. So HOLD leaves between T and T + one step after the last
  // setpoint was read. Delays on top: loopback UDP, well under a millisecond, and the wake-ups of
  // the sim and of this test, for which 0.25 s of slack on a loaded 2-core machine (the hil tests
  // see stalls of tens of ms). Not sooner than T after the send, unless the sim read it late
  // (a stalled wake-up after d: 0.1 s allowed).
  const double slack_s = 0.25, late_s = 0.1;
  computer.stream(std::nullopt);
  std::optional<double> hold_s;
  ASSERT_TRUE(computer.pump_until(
      [&](const Heard& h) {
        const auto* beat = h.as<mav::Heartbeat>();
        if (beat == nullptr || beat->custom_mode != kHoldMode) return false;
        hold_s = h.wall_s;
        return true;
      },
      kLossTimeout_s + 3.0))
      << sim->stderr_text();
  std::cout << "HOLD heard " << *hold_s - computer.last_setpoint_after_s()
            << " s after the last setpoint was sent\n";
  EXPECT_LE(*hold_s - computer.last_setpoint_after_s(), kLossTimeout_s + kStep_s + slack_s);
  EXPECT_GE(*hold_s - computer.last_setpoint_before_s(), kLossTimeout_s - late_s);
  computer.pump_for(0.2);
  bool told = false;
  for (const Heard& h : computer.heard)
    if (const auto* text = h.as<mav::StatusText>())
      told = told || text->text == "Offboard control lost: HOLD";
  EXPECT_TRUE(told);

  // HOLD does not go back to OFFBOARD by itself, setpoints or not; the vehicle hovers there.
  const std::size_t since = computer.heard.size();
  computer.stream(there);
  computer.pump_for(1.5);
  computer.stream(std::nullopt);
  int beats = 0;
  for (std::size_t k = since; k < computer.heard.size(); ++k) {
    if (const auto* beat = computer.heard[k].as<mav::Heartbeat>()) {
      ++beats;
      EXPECT_EQ(beat->custom_mode, kHoldMode);
    }
    if (const auto* p = computer.heard[k].as<mav::LocalPositionNed>()) {
      EXPECT_NEAR(p->x, 40.0f, 0.01f);
      EXPECT_FLOAT_EQ(p->vx, 0.0f);
    }
  }
  EXPECT_GE(beats, 1);

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_NE(err.find("OFFBOARD at "), std::string::npos) << err;
  EXPECT_NE(err.find("armed at "), std::string::npos) << err;
  EXPECT_NE(err.find("offboard lost: HOLD at "), std::string::npos) << err;
  EXPECT_NE(err.find("MAVLink refused by "), std::string::npos) << err;
  // Every garbage byte counted (a broken frame's bytes after its marker may count as garbage
  // too, at most its length), the broken frame, the NaN setpoint.
  const long garbage = summary_count(err, "garbage bytes");
  EXPECT_GE(garbage, 640) << err;
  EXPECT_LE(garbage, 640 + static_cast<long>(broken.size())) << err;
  EXPECT_EQ(summary_count(err, "bad checksum"), 1) << err;
  EXPECT_EQ(summary_count(err, "not finite"), 1) << err;
  EXPECT_GT(summary_count(err, "taken"), 40) << err;
  std::smatch invalid;
  ASSERT_TRUE(std::regex_search(err, invalid, std::regex("; ([0-9]+) invalid command\\(s\\)")));
  EXPECT_LE(std::stol(invalid[1]), 5);
  EXPECT_GE(std::stol(invalid[1]), 5 - (udp_receive_buffer_drops() - drops_before));
  EXPECT_NE(sim->stdout_text().find("{\"value\": "), std::string::npos);
  // The world went on LCM, the vehicle did not: ALOFT_VEHICLE_STATE is the bridge's.
  EXPECT_TRUE(probe.last_score().has_value());
  EXPECT_TRUE(probe.vehicles().empty());
}

TEST(SimMavlink, WithAKeyOnlyFramesSignedWithItAreTaken) {
  const bus::BusKey key = write_key(kWork + "/mavlink.key", 21);
  const bus::BusKey wrong = write_key(kWork + "/wrong-mavlink.key", 22);
  OffboardComputer computer(key);
  ASSERT_TRUE(computer.opened());
  auto sim = start_sim(7852, computer, "signed", {"--mavlink-key", kWork + "/mavlink.key"});
  ASSERT_TRUE(computer.pump_until(is_heartbeat_from_the_autopilot, 10.0)) << sim->stderr_text();
  EXPECT_TRUE(computer.heard.back().frame.signature_verified);

  // Unsigned, and signed with another key: not taken, so not answered.
  mav::FrameWriter unsigned_writer(1, mav::kComponentOnboardComputer);
  computer.send_bytes(unsigned_writer.write(kHold));
  mav::FrameWriter forger(1, mav::kComponentOnboardComputer, mav::SigningIdentity{wrong, 7});
  computer.send_bytes(forger.write(kHold, signature_now()));
  const bool answered =
      computer.pump_until([](const Heard& h) { return h.as<mav::CommandAck>() != nullptr; }, 1.0);
  EXPECT_FALSE(answered);
  const std::optional<mav::CommandAck> ack = computer.ask(kHold);
  ASSERT_TRUE(ack) << sim->stderr_text();
  EXPECT_EQ(ack->result, mav::kResultAccepted);

  sim->send(SIGINT);
  ASSERT_EQ(sim->wait(10.0), 0) << sim->stderr_text();
  const std::string err = sim->stderr_text();
  EXPECT_EQ(summary_count(err, "unsigned"), 1) << err;
  EXPECT_EQ(summary_count(err, "bad signature"), 1) << err;
  EXPECT_NE(err.find("(signed)"), std::string::npos) << err;
}

}  // namespace
}  // namespace aloft::hil
