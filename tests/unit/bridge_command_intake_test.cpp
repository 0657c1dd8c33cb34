// The vehicle side's command gate (daemon/bridge/command_intake.*): aloftd's stream is taken, a
// flood far above its rate is refused whole until it stops, sequences going back within a stream
// are refused until a command loss, oversized or broken messages are counted unread, and a
// command with a trailing byte is refused as aloft-sim reads it off a signed bus.
#include "bridge/command_intake.hpp"

#include "bridge/command_message.hpp"
#include "bridge/message_budget.hpp"

#include "signed_bus.hpp"
#include "support/bus_keys.hpp"
#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;

struct Vehicle {
  Mission mission = test::shipped_scenario("default").mission;
  CommandIntake intake{mission};
  std::optional<Command> send(std::uint64_t sequence, double now_s) {
    Command command;
    command.sequence = sequence;
    command.action = Action::fly;
    command.waypoints = {{50.0, 50.0}};
    const std::vector<std::uint8_t> bytes = bytes_of(to_message(command, mission, 1));
    return intake.file(bytes.data(), static_cast<int>(bytes.size()), now_s);
  }
};

TEST(BridgeCommandIntake, AloftdsStreamIsTaken) {
  Vehicle vehicle;
  // 60 s at 20 Hz, a new command every tenth tick and repeats between, with a failsafe hover
  // (its own stream) in the middle.
  std::uint64_t sequence = 1, hover = kHoverSequenceBase;
  for (int k = 0; k < 1200; ++k) {
    if (k % 10 == 0) ++sequence;
    const bool hovering = k >= 600 && k < 620;
    if (k == 600) ++hover;
    const std::optional<Command> taken = vehicle.send(hovering ? hover : sequence, 0.05 * k);
    ASSERT_TRUE(taken) << k << ": " << vehicle.intake.counters().last_refusal;
    EXPECT_EQ(taken->sequence, hovering ? hover : sequence);
  }
  EXPECT_EQ(vehicle.intake.counters().taken, 1200);
  EXPECT_EQ(vehicle.intake.counters().refused(), 0);
}

// Issue 15: valid ALOFT_COMMANDs at 2 kHz took the sim over.
TEST(BridgeCommandIntake, AFloodIsRefusedWholeUntilItStops) {
  Vehicle vehicle;
  // aloftd at 20 Hz, someone else at 2 kHz with ever higher ids, for 2 s of the vehicle's clock.
  int taken_from_flood = 0;
  for (int k = 0; k < 4000; ++k) {
    const double now_s = 0.0005 * k;
    if (k % 100 == 0) vehicle.send(1 + k / 100, now_s);
    if (vehicle.send(1000000 + k, now_s)) ++taken_from_flood;
  }
  EXPECT_TRUE(vehicle.intake.flooded());
  // Only what came before the flood was recognised as one (the first window's first 100).
  EXPECT_LE(taken_from_flood, static_cast<int>(kMaxCommandRate_hz * kCommandWindow_s));
  EXPECT_GT(vehicle.intake.counters().flooded, 3800);
  // The flood over, a whole window within the rate, and aloftd's commands are taken again.
  vehicle.intake.lost();  // the vehicle hovered on its own meanwhile
  for (int k = 0; k < 20; ++k) vehicle.send(100 + k, 2.0 + 0.05 * k);
  EXPECT_TRUE(vehicle.send(200, 3.0));
  EXPECT_FALSE(vehicle.intake.flooded());
}

TEST(BridgeCommandIntake, ASequenceGoingBackIsRefusedUntilACommandLoss) {
  Vehicle vehicle;
  EXPECT_TRUE(vehicle.send(40, 0.0));
  EXPECT_TRUE(vehicle.send(40, 0.05));  // a repeat: the Simulator ignores it
  EXPECT_FALSE(vehicle.send(39, 0.1));
  EXPECT_EQ(vehicle.intake.counters().backwards, 1);
  EXPECT_EQ(vehicle.intake.counters().last_refusal, "sequence 39 after 40");
  // aloftd's hovers are their own stream, and back from a hover its executor goes on.
  EXPECT_TRUE(vehicle.send(kHoverSequenceBase + 1, 0.15));
  EXPECT_TRUE(vehicle.send(41, 0.2));
  EXPECT_FALSE(vehicle.send(kHoverSequenceBase, 0.25));
  // A restarted aloftd numbers from 1 again: taken once the vehicle lost its commands.
  EXPECT_FALSE(vehicle.send(1, 0.3));
  vehicle.intake.lost();
  EXPECT_TRUE(vehicle.send(1, 1.0));
  EXPECT_EQ(vehicle.intake.counters().backwards, 3);
}

TEST(BridgeCommandIntake, BrokenAndOversizedMessagesAreCountedUnread) {
  Vehicle vehicle;
  const std::vector<std::uint8_t> big(kCommandBudget_bytes + 1, 0);
  EXPECT_FALSE(vehicle.intake.file(big.data(), static_cast<int>(big.size()), 0.0));
  EXPECT_EQ(vehicle.intake.counters().oversized, 1);
  EXPECT_EQ(vehicle.intake.counters().last_refusal,
            std::to_string(big.size()) + " bytes, over its budget of " +
                std::to_string(kCommandBudget_bytes) + " bytes");
  EXPECT_FALSE(vehicle.intake.file("garbage", 7, 0.0));
  EXPECT_FALSE(vehicle.intake.file(nullptr, 0, 0.0));
  EXPECT_EQ(vehicle.intake.counters().invalid, 3);
  EXPECT_TRUE(vehicle.send(1, 0.1));
}

// aloft-sim's live mode as it wires the intake (tools/sim/live_command.cpp): SignedBus cuts a
// signed command's trailer and the intake takes the payload only when it is exactly one command_t
// (bus/lcm_codec.hpp). A command signed with one byte more after its encoding is let through by
// the bus (its signature is good) and refused by the intake for that byte.
TEST(BridgeCommandIntake, AsAloftSimWiresItACommandWithATrailingByteIsRefused) {
  lcm::LCM lcm("memq://");
  ASSERT_TRUE(lcm.good());
  const bus::BusKey key = bus::test::key_of(3);
  bus::SignedBus daemon(lcm, key, bus::kLinkAloftd);
  bus::SignedBus sim(lcm, key, bus::kLinkAloftSim);
  Vehicle vehicle;
  std::vector<Command> taken;
  sim.subscribe(
      "ALOFT_COMMAND", [&](const std::string&, const std::uint8_t* data, std::size_t size) {
        if (std::optional<Command> command = vehicle.intake.file(data, static_cast<int>(size), 0.0))
          taken.push_back(*command);
      });
  Command command;
  command.sequence = 5;
  command.action = Action::fly;
  command.waypoints = {{50.0, 50.0}};
  std::vector<std::uint8_t> bytes = bytes_of(to_message(command, vehicle.mission, 1));
  ASSERT_EQ(daemon.publish_bytes("ALOFT_COMMAND", bytes.data(), bytes.size()), 0);
  bytes.push_back(0);
  ASSERT_EQ(daemon.publish_bytes("ALOFT_COMMAND", bytes.data(), bytes.size()), 0);
  while (lcm.handleTimeout(0) > 0) {
  }
  EXPECT_EQ(sim.counts().total.accepted, 2);  // both validly signed
  ASSERT_EQ(taken.size(), 1u);                // the signed one without its trailer
  EXPECT_EQ(taken[0].sequence, 5u);
  EXPECT_EQ(vehicle.intake.counters().invalid, 1);
  EXPECT_EQ(vehicle.intake.counters().last_refusal, "1 trailing byte after a command_t");
}

}  // namespace
}  // namespace aloft::bridge
