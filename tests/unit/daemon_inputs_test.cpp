// aloftd's input filing (daemon/core/inputs.*): the mission loads once per content, vehicle states,
// frames and classifications are filed against it, and garbage of every kind on every channel is
// counted and dropped without harm.
#include "core/inputs.hpp"

#include "aloft/core/random.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/message_budget.hpp"
#include "bridge/mission_message.hpp"

#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <string>
#include <vector>

// A replaceable operator new for this test binary that can be told to fail its n-th allocation
// from now (std::bad_alloc, as when a memory limit is reached). Not under a sanitizer, which
// brings its own.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ALOFT_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define ALOFT_TEST_SANITIZED 1
#endif
#endif

namespace test_new {
#ifdef ALOFT_TEST_SANITIZED
inline constexpr bool kReplaced = false;
#else
inline constexpr bool kReplaced = true;
#endif
long g_countdown = 0;  // 0: no failure armed; n: the n-th allocation from now fails
bool g_failed = false;
// Arms (n > 0) or disarms (n = 0) the failure; returns whether one happened since arming.
bool fail_allocation(long n) {
  const bool failed = g_failed;
  g_failed = false;
  g_countdown = n;
  return failed;
}
}  // namespace test_new

#ifndef ALOFT_TEST_SANITIZED
// Not inlined: GCC would pair the free() below with the `new` it sees and warn of a mismatch.
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (test_new::g_countdown > 0 && --test_new::g_countdown == 0) {
    test_new::g_failed = true;
    throw std::bad_alloc();
  }
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace aloft::daemon {
namespace {

using test::bytes_of;
using test::over_the_wire;

Mission default_mission() { return test::shipped_scenario("default").mission; }

struct Bus {
  ChannelNames channels;
  DaemonInputs inputs{channels, 4};
  template <typename Message>
  void send(const std::string& channel, const Message& message, double now_s) {
    const std::vector<std::uint8_t> bytes = bytes_of(message);
    inputs.file(channel, bytes.data(), static_cast<int>(bytes.size()), now_s);
  }
};

vehicle_state_t vehicle_at(double x, double y,
                           bridge::VehicleMode mode = bridge::VehicleMode::hovering) {
  bridge::VehicleState state;
  state.position = {x, y};
  state.mode = mode;
  return bridge::to_message(state, 1);
}

vehicle_state_t vehicle_at_time(double time_s, Vec2 position = {10, 10},
                                bridge::VehicleMode mode = bridge::VehicleMode::flying) {
  bridge::VehicleState state;
  state.time_s = time_s;
  state.position = position;
  state.mode = mode;
  return bridge::to_message(state, 1);
}

TEST(DaemonInputs, TheMissionLoadsOncePerContentAndGatesEverythingElse) {
  Bus bus;
  bus.send(bus.channels.vehicle_state, vehicle_at(10, 10), 0.5);
  EXPECT_EQ(bus.inputs.counters().before_mission, 1);
  EXPECT_EQ(bus.inputs.vehicle(), nullptr);

  Mission mission = default_mission();
  bus.send(bus.channels.mission, bridge::to_message(mission, 100), 1.0);
  ASSERT_NE(bus.inputs.mission(), nullptr);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.mission()->loaded_s, 1.0);
  // The 1 Hz repeat (another utime) is the same mission.
  bus.send(bus.channels.mission, bridge::to_message(mission, 200), 2.0);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.mission()->loaded_s, 1.0);
  // Different content is a new mission, with progress afresh (once the hold-off has passed).
  mission.name = "another";
  bus.send(bus.channels.mission, bridge::to_message(mission, 300), 1.0 + kMissionHoldOff_s);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
  EXPECT_EQ(bus.inputs.counters().missions_installed, 2);
  EXPECT_EQ(bus.inputs.counters().last_install, "'another' as generation 2");
  EXPECT_EQ(bus.inputs.mission()->mission.name, "another");
  EXPECT_EQ(bus.inputs.progress().classified.size(), mission.agents.size());
}

TEST(DaemonInputs, FilesVehicleStatesFramesAndProgress) {
  Bus bus;
  const Mission mission = default_mission();
  bus.send(bus.channels.mission, bridge::to_message(mission, 1), 0.0);
  bus.send(bus.channels.vehicle_state, vehicle_at(12, 34), 0.25);
  ASSERT_NE(bus.inputs.vehicle(), nullptr);
  EXPECT_EQ(bus.inputs.vehicle()->state.position, Vec2(12, 34));
  EXPECT_EQ(bus.inputs.vehicle()->received_s, 0.25);

  // Six frames into an inbox of four: the oldest two go, counted.
  for (int k = 0; k < 6; ++k) {
    SensorFrame frame;
    frame.time_s = 0.1 * k;
    frame.camera = Camera({50, 50}, 0.0, 1.0, 60.0);
    frame.detections.assign(mission.agents.size(), std::nullopt);
    bus.send(bus.channels.detections, bridge::to_message(frame, mission, 1), 0.3);
  }
  const std::vector<SensorFrame> frames = bus.inputs.take_frames();
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_DOUBLE_EQ(frames.front().time_s, 0.2);
  EXPECT_EQ(bus.inputs.counters().frame_drops, 2);

  const int target = test::first_target(mission);
  ASSERT_GE(target, 0);
  bus.send(bus.channels.classification,
           bridge::to_message(ClassificationEvent{5.0, target}, mission, 1), 0.4);
  EXPECT_TRUE(bus.inputs.progress().classified[target]);
  EXPECT_FALSE(bus.inputs.progress().finished);
  // Finished where the vehicle can be (40 s later, in the finish area at (170..190, 170..190)).
  bus.send(bus.channels.vehicle_state,
           vehicle_at_time(40.0, {180, 180}, bridge::VehicleMode::finished), 40.0);
  EXPECT_TRUE(bus.inputs.progress().finished);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 0);
}

TEST(DaemonInputs, GarbageOnEveryChannelIsCountedAndChangesNothing) {
  Bus bus;
  const Mission mission = default_mission();
  bus.send(bus.channels.mission, bridge::to_message(mission, 1), 0.0);
  bus.send(bus.channels.vehicle_state, vehicle_at(12, 34), 0.1);
  const std::vector<std::string> channels = {bus.channels.mission, bus.channels.vehicle_state,
                                             bus.channels.detections, bus.channels.classification};
  // For each channel: 1000 messages, a third random bytes, a third valid ones truncated, a third
  // valid encodings of out-of-range content.
  Rng rng(99);
  std::int64_t sent = 0;
  for (const std::string& channel : channels) {
    for (int k = 0; k < 1000; ++k, ++sent) {
      std::vector<std::uint8_t> bytes;
      if (k % 3 == 0) {
        bytes.resize(1 + static_cast<std::size_t>(rng.uniform() * 300));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng.uniform() * 256);
      } else if (k % 3 == 1) {
        if (channel == bus.channels.mission)
          bytes = bytes_of(bridge::to_message(mission, 1));
        else
          bytes = bytes_of(vehicle_at(1, 1));
        bytes.resize(bytes.size() / 2);
      } else if (channel == bus.channels.mission) {
        mission_t bad = bridge::to_message(mission, 1);
        bad.duration_s = -k;
        bytes = bytes_of(bad);
      } else if (channel == bus.channels.vehicle_state) {
        bytes = bytes_of(vehicle_at(1e9, k));
      } else if (channel == bus.channels.detections) {
        detections_t bad{};  // lcm-gen leaves fields uninitialised: counts must be 0
        bad.sim_time_s = std::numeric_limits<double>::quiet_NaN();
        bytes = bytes_of(bad);
      } else {
        classification_t bad{};
        bad.target_id = "nobody-" + std::to_string(k);
        bytes = bytes_of(bad);
      }
      bus.inputs.file(channel, bytes.data(), static_cast<int>(bytes.size()), 1.0);
    }
  }
  EXPECT_EQ(bus.inputs.counters().invalid, sent);
  EXPECT_FALSE(bus.inputs.counters().last_invalid.empty());
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.vehicle()->state.position, Vec2(12, 34));
  EXPECT_TRUE(bus.inputs.take_frames().empty());
  // Someone else's channel is not ours: ignored, not counted.
  bus.inputs.file("SOMEONE_ELSE", "x", 1, 2.0);
  EXPECT_EQ(bus.inputs.counters().invalid, sent);
}

TEST(DaemonInputs, AVehicleWhoseClockGoesBackBeginsTheMissionAgain) {
  Bus bus;
  const Mission mission = default_mission();
  bus.send(bus.channels.mission, bridge::to_message(mission, 1), 0.0);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.0), 0.1);
  const int target = test::first_target(mission);
  ASSERT_GE(target, 0);
  bus.send(bus.channels.classification,
           bridge::to_message(ClassificationEvent{49.0, target}, mission, 1), 0.2);
  ASSERT_TRUE(bus.inputs.progress().classified[target]);
  // Late by less than kVehicleRestart_s: a reordered message, dropped; the newer state stands.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(49.5), 0.3);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 0);
  EXPECT_EQ(bus.inputs.counters().late_vehicle_states, 1);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.0);
  // Back by 48 s, to the start of a run: a candidate restart, held until its clock has run
  // kRestartConfirm_s with nothing of the old run in between.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(2.0), 0.4);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(2.1), 0.5);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  // Then a new run of the same mission, progress afresh, the new state kept.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(2.0 + kRestartConfirm_s), 0.65);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
  EXPECT_EQ(bus.inputs.mission()->mission.name, mission.name);
  EXPECT_EQ(bus.inputs.mission()->loaded_s, 0.65);
  EXPECT_FALSE(bus.inputs.progress().classified[target]);
  ASSERT_NE(bus.inputs.vehicle(), nullptr);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 2.0 + kRestartConfirm_s);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 1);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 0);
  EXPECT_NE(bus.inputs.counters().last_restart.find("from 50.00 s to 2.00 s"), std::string::npos);
  // The 1 Hz mission repeat of the new run is the same mission: no third generation.
  bus.send(bus.channels.mission, bridge::to_message(mission, 2), 0.7);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
}

TEST(DaemonInputs, AFixedMissionIgnoresTheBusAndAnInvalidOneIsRefused) {
  Bus bus;
  Mission mission = default_mission();
  bus.inputs.fix_mission(mission, 0.0);
  Mission other = mission;
  other.name = "from the bus";
  bus.send(bus.channels.mission, bridge::to_message(other, 1), 1.0);
  EXPECT_EQ(bus.inputs.mission()->mission.name, mission.name);
  Bus fresh;
  mission.duration_s = -1.0;
  EXPECT_THROW(fresh.inputs.fix_mission(mission, 0.0), std::invalid_argument);
  EXPECT_EQ(fresh.inputs.mission(), nullptr);
}

// A mission flying for 50 s, the vehicle at (12, 34): where the attacks below begin.
struct Flying : Bus {
  Mission mission = default_mission();
  Flying() {
    send(channels.mission, bridge::to_message(mission, 1), 0.0);
    for (int k = 0; k <= 50; ++k) send(channels.vehicle_state, vehicle_at_time(k, {12, 34}), k);
  }
};

// Issue 15: one well-formed state with mode = FINISHED and t = 0 made aloftd stop commanding.
TEST(DaemonInputs, OneForgedFinishedStateAtTimeZeroIsRefused) {
  Flying bus;
  bus.send(bus.channels.vehicle_state,
           vehicle_at_time(0.0, {12, 34}, bridge::VehicleMode::finished), 50.01);
  EXPECT_FALSE(bus.inputs.progress().finished);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.0);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 0);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 1);
  EXPECT_NE(bus.inputs.counters().last_implausible.find("from 50.00 s to 0.00 s, the episode over"),
            std::string::npos)
      << bus.inputs.counters().last_implausible;
  // The real vehicle goes on as before.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.05, {12, 34}), 50.05);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.05);
}

TEST(DaemonInputs, FinishedIsTakenOnlyInAFinishAreaTheRunReached) {
  Flying bus;
  const auto finished = bridge::VehicleMode::finished;
  // Where the vehicle is, but outside every finish area.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.05, {12, 34}, finished), 50.05);
  // In a finish area, 220 m away 0.05 s later: faster than ten times the vehicle's 8 m/s.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.1, {180, 180}, finished), 50.1);
  EXPECT_FALSE(bus.inputs.progress().finished);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 2);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.0);
  // Flown there (30 s at 8 m/s) and finished there: taken.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(80.0, {180, 180}, finished), 80.0);
  EXPECT_TRUE(bus.inputs.progress().finished);
  // Nothing but finished follows finished in the same run.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(80.05, {180, 180}), 80.05);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 3);
  EXPECT_NE(bus.inputs.counters().last_implausible.find("from finished to flying"),
            std::string::npos);
  EXPECT_EQ(bus.inputs.vehicle()->state.mode, finished);
}

TEST(DaemonInputs, AFirstStateFinishedIsRefused) {
  Bus bus;
  bus.send(bus.channels.mission, bridge::to_message(default_mission(), 1), 0.0);
  bus.send(bus.channels.vehicle_state,
           vehicle_at_time(3.0, {180, 180}, bridge::VehicleMode::finished), 0.1);
  EXPECT_FALSE(bus.inputs.progress().finished);
  EXPECT_EQ(bus.inputs.vehicle(), nullptr);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 1);
}

TEST(DaemonInputs, AClockRunningFarAheadOfTheDaemonsIsRefused) {
  Flying bus;
  // 0.1 s of daemon time may take the vehicle's clock 2 x 0.1 + 1 s ahead, not 950 s.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(1000.0, {12, 34}), 50.1);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.0);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 1);
  EXPECT_NE(bus.inputs.counters().last_implausible.find("jumped from 50.00 s to 1000.00 s"),
            std::string::npos);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(51.1, {12, 34}), 50.1);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 51.1);
}

// A forged new run (a state at t = 0, idle) would begin the mission again, belief and progress
// afresh: it is only a candidate, and the real vehicle's next state ends it.
TEST(DaemonInputs, AForgedRestartIsCancelledByTheRunGoingOn) {
  Flying bus;
  const auto idle = bridge::VehicleMode::idle;
  bus.send(bus.channels.vehicle_state, vehicle_at_time(0.0, {10, 10}, idle), 50.01);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.05, {12, 34}), 50.05);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(0.3, {10, 10}, idle), 50.06);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.1, {12, 34}), 50.1);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 0);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 2);
  EXPECT_NE(bus.inputs.counters().last_implausible.find("was no restart"), std::string::npos);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.1);
  // A restart that begins late in its run is no restart either.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(30.0, {12, 34}), 50.2);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 3);
  EXPECT_NE(bus.inputs.counters().last_implausible.find("no restart (a new run begins within"),
            std::string::npos);
}

// A burst of forged states runs the vehicle's clock on at once: the daemon's has to run as well.
TEST(DaemonInputs, ABurstOfForgedStatesIsNoRestart) {
  Flying bus;
  const auto idle = bridge::VehicleMode::idle;
  bus.send(bus.channels.vehicle_state, vehicle_at_time(0.0, {10, 10}, idle), 50.01);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(0.3, {10, 10}, idle), 50.01);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 0);
  bus.send(bus.channels.vehicle_state, vehicle_at_time(50.05, {12, 34}), 50.05);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 0);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 50.05);
}

TEST(DaemonInputs, ARealRestartIsTakenOnceItsClockHasRun) {
  Flying bus;
  // aloft-sim restarted: its states from one step on, every 0.05 s, nothing more of the old run.
  for (int k = 1; k <= 10; ++k)
    bus.send(bus.channels.vehicle_state, vehicle_at_time(0.05 * k), 51.0 + 0.05 * k);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 1);
  EXPECT_EQ(bus.inputs.counters().implausible_vehicle_states, 0);
  EXPECT_DOUBLE_EQ(bus.inputs.vehicle()->state.time_s, 0.5);
}

// Issue 15: a copy of the mission with a changing name at 50 Hz re-installed it 1 496 times.
TEST(DaemonInputs, NewMissionContentIsHeldOffAfterAnInstall) {
  Bus bus;
  Mission mission = default_mission();
  bus.send(bus.channels.mission, bridge::to_message(mission, 1), 0.0);
  const Mission real = mission;
  for (int k = 1; k < 500; ++k) {  // 10 s at 50 Hz
    mission.name = "copy " + std::to_string(k);
    bus.send(bus.channels.mission, bridge::to_message(mission, 1), 0.02 * k);
    bus.send(bus.channels.mission, bridge::to_message(real, 1), 0.02 * k);  // the real one too
  }
  // The first new mission after the hold-off, nothing between: at 0 s and 5 s.
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
  EXPECT_EQ(bus.inputs.counters().missions_installed, 2);
  EXPECT_EQ(bus.inputs.counters().last_install, "'copy 250' as generation 2");
  // The real mission's repeats were new content while a copy was installed, too.
  EXPECT_EQ(bus.inputs.counters().missions_held_off, 2 * 499 - 1 - 249);
  EXPECT_EQ(bus.inputs.counters().invalid, 0);
}

TEST(DaemonInputs, AMessageOverItsBudgetIsRefusedUnread) {
  Flying bus;
  const std::vector<std::uint8_t> big(1000, 0);
  bus.inputs.file(bus.channels.vehicle_state, big.data(), static_cast<int>(big.size()), 50.1);
  EXPECT_EQ(bus.inputs.counters().oversized, 1);
  EXPECT_EQ(bus.inputs.counters().last_invalid,
            bus.channels.vehicle_state + ": 1000 bytes, over its budget of " +
                std::to_string(bridge::kVehicleStateBudget_bytes) + " bytes");
  // A mission one byte over its budget is not even walked.
  const std::vector<std::uint8_t> huge(bridge::kMissionBudget_bytes + 1, 0);
  bus.inputs.file(bus.channels.mission, huge.data(), static_cast<int>(huge.size()), 60.0);
  EXPECT_EQ(bus.inputs.counters().oversized, 2);
  EXPECT_NE(bus.inputs.counters().last_invalid.find(bus.channels.mission + ": " +
                                                    std::to_string(huge.size()) + " bytes"),
            std::string::npos);
  // More obstacles than a mission may have: refused before decoding (decoded, each 6-byte
  // obstacle would take some 60 bytes).
  mission_t many = bridge::to_message(bus.mission, 1);
  many.obstacles.assign(static_cast<std::size_t>(bridge::kMaxObstacles) * 20, obstacle_t{});
  for (obstacle_t& o : many.obstacles) o.num_vertices = 0;
  many.num_obstacles = static_cast<std::int32_t>(many.obstacles.size());
  bus.send(bus.channels.mission, many, 60.0);
  EXPECT_EQ(bus.inputs.counters().oversized, 3);
  EXPECT_NE(bus.inputs.counters().last_invalid.find(
                "obstacles: count " + std::to_string(many.num_obstacles) + " outside 0.." +
                std::to_string(bridge::kMaxObstacles)),
            std::string::npos)
      << bus.inputs.counters().last_invalid;
  EXPECT_EQ(bus.inputs.counters().invalid, 3);
  EXPECT_EQ(bus.inputs.mission()->generation, 1u);
}

// Issue 15: under a memory limit, std::bad_alloc escaped DaemonInputs::file and aborted aloftd.
// Each allocation of filing a new mission, then of a vehicle state, fails in turn (the test's
// operator new, at the end of this file): each time the message is dropped and counted, what was
// in force stays in force, and the next message is filed as usual.
TEST(DaemonInputs, AnAllocationFailureAnywhereDropsTheMessageAndFilingGoesOn) {
  if (!test_new::kReplaced) GTEST_SKIP() << "a sanitizer owns operator new";
  const Mission first = default_mission();
  Mission second = first;
  second.name = "second";
  const std::vector<std::uint8_t> second_bytes = bytes_of(bridge::to_message(second, 2));
  const std::vector<std::uint8_t> state_bytes = bytes_of(vehicle_at_time(20.0));
  int failures = 0;
  for (long n = 1;; ++n) {
    Bus bus;
    bus.send(bus.channels.mission, bridge::to_message(first, 1), 0.0);
    bus.send(bus.channels.vehicle_state, vehicle_at_time(10.0), 10.0);
    test_new::fail_allocation(n);
    bus.inputs.file(bus.channels.mission, second_bytes.data(),
                    static_cast<int>(second_bytes.size()), 10.0);
    const bool failed = test_new::fail_allocation(0);
    InputCounters counters = bus.inputs.counters();
    if (!failed) {  // n is past the last allocation: the mission went in
      EXPECT_EQ(bus.inputs.mission()->mission.name, "second");
      EXPECT_EQ(counters.input_failures, 0);
      break;
    }
    ++failures;
    ASSERT_EQ(counters.input_failures, 1) << n;
    ASSERT_EQ(counters.invalid, 1) << n;
    ASSERT_EQ(bus.inputs.mission()->mission.name, first.name) << n;
    ASSERT_EQ(bus.inputs.mission()->generation, 1u) << n;
    // The same mission again is taken now: the failure left nothing half-installed.
    bus.send(bus.channels.mission, bridge::to_message(second, 3), 10.0);
    ASSERT_EQ(bus.inputs.mission()->mission.name, "second") << n;
  }
  EXPECT_GT(failures, 10);
  for (long n = 1;; ++n) {
    Bus bus;
    bus.send(bus.channels.mission, bridge::to_message(first, 1), 0.0);
    bus.send(bus.channels.vehicle_state, vehicle_at_time(10.0), 10.0);
    test_new::fail_allocation(n);
    bus.inputs.file(bus.channels.vehicle_state, state_bytes.data(),
                    static_cast<int>(state_bytes.size()), 20.0);
    if (!test_new::fail_allocation(0)) break;
    ASSERT_EQ(bus.inputs.counters().input_failures, 1) << n;
    ASSERT_EQ(bus.inputs.vehicle()->state.time_s, 10.0) << n;
    bus.send(bus.channels.vehicle_state, vehicle_at_time(20.0), 20.0);
    ASSERT_EQ(bus.inputs.vehicle()->state.time_s, 20.0) << n;
  }
}

}  // namespace
}  // namespace aloft::daemon
