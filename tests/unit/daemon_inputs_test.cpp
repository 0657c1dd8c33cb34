// aloftd's input filing (daemon/core/inputs.*): the mission loads once per content, vehicle states,
// frames and classifications are filed against it, and garbage of every kind on every channel is
// counted and dropped without harm.
#include "core/inputs.hpp"

#include "aloft/core/random.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"

#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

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
  // Different content is a new mission, with progress afresh.
  mission.name = "another";
  bus.send(bus.channels.mission, bridge::to_message(mission, 300), 3.0);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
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
  bus.send(bus.channels.vehicle_state, vehicle_at(12, 34, bridge::VehicleMode::finished), 0.5);
  EXPECT_TRUE(bus.inputs.progress().finished);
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
        if (channel == bus.channels.mission) bytes = bytes_of(bridge::to_message(mission, 1));
        else bytes = bytes_of(vehicle_at(1, 1));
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

vehicle_state_t vehicle_at_time(double time_s) {
  bridge::VehicleState state;
  state.time_s = time_s;
  state.position = {10, 10};
  return bridge::to_message(state, 1);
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
  // Back by 48 s: a new run of the same mission, progress afresh, the new state kept.
  bus.send(bus.channels.vehicle_state, vehicle_at_time(2.0), 0.4);
  EXPECT_EQ(bus.inputs.mission()->generation, 2u);
  EXPECT_EQ(bus.inputs.mission()->mission.name, mission.name);
  EXPECT_EQ(bus.inputs.mission()->loaded_s, 0.4);
  EXPECT_FALSE(bus.inputs.progress().classified[target]);
  ASSERT_NE(bus.inputs.vehicle(), nullptr);
  EXPECT_EQ(bus.inputs.vehicle()->state.time_s, 2.0);
  EXPECT_EQ(bus.inputs.counters().vehicle_restarts, 1);
  EXPECT_NE(bus.inputs.counters().last_restart.find("from 50.00 s to 2.00 s"),
            std::string::npos);
  // The 1 Hz mission repeat of the new run is the same mission: no third generation.
  bus.send(bus.channels.mission, bridge::to_message(mission, 2), 0.5);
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

}  // namespace
}  // namespace aloft::daemon
