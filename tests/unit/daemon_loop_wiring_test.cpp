// aloftd's loops over a real bus::SignedBus on LCM's in-process transport (memq://, no network):
// the inputs subscribed as aloftd subscribes them (daemon/loops/loop_wiring.*) take a mission the
// simulator's link signed and drop an unsigned vehicle state; the executor loop's status, signed
// on aloftd's link, reaches another subscriber verified and reports what the bus dropped.
#include "loops/loop_wiring.hpp"

#include "aloft/command_t.hpp"
#include "aloft/status_t.hpp"
#include "loops/executor_loop.hpp"
#include "signed_bus.hpp"

#include "support/bus_keys.hpp"
#include "support/loop_rig.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace aloft::daemon {
namespace {

using test::kRigUnixUs;
using test::LoopRig;

void deliver_all(lcm::LCM& lcm) {
  while (lcm.handleTimeout(0) > 0) {
  }
}

TEST(LoopWiring, OverASignedMemqBusTheLoopsHearOnlySignedInputAndSignWhatTheySay) {
  lcm::LCM lcm{"memq://"};
  ASSERT_TRUE(lcm.good());
  const bus::BusKey key = bus::test::key_of(7);
  bus::SignedBus daemon_bus(lcm, key, bus::kLinkAloftd);
  bus::SignedBus sim_bus(lcm, key, bus::kLinkAloftSim);
  LoopRig rig(daemon_bus);
  const Mission mission = test::shipped_scenario("default").mission;

  // The simulator's side hears the daemon's status and commands, verified.
  std::vector<status_t> statuses;
  std::vector<command_t> commands;
  sim_bus.subscribe_decoded<status_t>(
      rig.channels.status,
      [&](const std::string&, const status_t& status) { statuses.push_back(status); });
  sim_bus.subscribe_decoded<command_t>(
      rig.channels.command,
      [&](const std::string&, const command_t& command) { commands.push_back(command); });

  ASSERT_EQ(sim_bus.publish(rig.channels.mission, bridge::to_message(mission, kRigUnixUs)), 0);
  // Unsigned, straight onto LCM: refused by the daemon's bus, counted.
  const vehicle_state_t forged = test::vehicle_message(1.0, mission.vehicle.start);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(forged.getEncodedSize()));
  forged.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  ASSERT_EQ(lcm.publish(rig.channels.vehicle_state, bytes.data(),
                        static_cast<unsigned int>(bytes.size())),
            0);
  deliver_all(lcm);
  ASSERT_NE(rig.inputs.mission(), nullptr);
  EXPECT_EQ(rig.inputs.mission()->mission.name, mission.name);
  EXPECT_EQ(rig.inputs.vehicle(), nullptr);
  EXPECT_EQ(rig.handoffs.messages.load(), 1);  // only what the bus let through

  ExecutorLoop executor(rig.wiring());
  executor.cycle(0.0);  // no vehicle state: stale, a hover
  deliver_all(lcm);
  ASSERT_EQ(statuses.size(), 1u);
  EXPECT_TRUE(statuses[0].bus_verified);
  EXPECT_EQ(statuses[0].bus_unsigned, 1);
  EXPECT_EQ(statuses[0].failsafe_code, status_t::FAILSAFE_VEHICLE_STALE);
  EXPECT_EQ(statuses[0].missions_installed, 1);
  ASSERT_EQ(commands.size(), 1u);
  EXPECT_EQ(commands[0].action, command_t::ACTION_HOVER);
  EXPECT_EQ(sim_bus.counts().total.accepted, 2);
  EXPECT_EQ(sim_bus.counts().total.dropped(), 0);
  EXPECT_NE(rig.take_log().find("bus: 1 message(s) dropped in the last"), std::string::npos);

  // A signed vehicle state is taken, filed at the daemon clock's time.
  ASSERT_EQ(sim_bus.publish(rig.channels.vehicle_state,
                            test::vehicle_message(1.0, mission.vehicle.start)),
            0);
  rig.clock.set(0.05);
  deliver_all(lcm);
  ASSERT_NE(rig.inputs.vehicle(), nullptr);
  EXPECT_DOUBLE_EQ(rig.inputs.vehicle()->received_s, 0.05);
}

}  // namespace
}  // namespace aloft::daemon
