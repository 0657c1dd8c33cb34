// aloftd's executor loop (daemon/loops/executor_loop.*, status_publisher.*), driven tick by tick
// over a fake bus: no command without a mission; hover commands with the daemon's own ids while
// the vehicle is stale; a command every tick along the plan, its ids never going back; a request
// for a plan when the executor needs one; ALOFT_STATUS at 1 Hz and at once on a failsafe change,
// with the counters of the inputs and the bus.
#include "loops/executor_loop.hpp"

#include "aloft/command_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/status_t.hpp"
#include "loops/estimator_loop.hpp"
#include "loops/planner_loop.hpp"

#include "support/fake_bus.hpp"
#include "support/loop_rig.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace aloft::daemon {
namespace {

using test::FakeBus;
using test::kRigUnixUs;
using test::LoopRig;

constexpr double kTick_s = 0.05;  // 20 Hz

struct ExecutorRig {
  explicit ExecutorRig(AloftConfig config = paper_config()) : rig(bus, std::move(config)) {
    rig.clock.step_s = 1e-3;  // for the planner's deadline
  }
  FakeBus bus;
  LoopRig rig;
  Mission mission = test::shipped_scenario("default").mission;
  EstimatorLoop estimator{rig.wiring()};
  PlannerLoop planner{rig.wiring(), nullptr};
  ExecutorLoop loop{rig.wiring()};

  void file_mission(double now_s) {
    rig.clock.set(now_s);
    ASSERT_EQ(bus.deliver(rig.channels.mission, bridge::to_message(mission, kRigUnixUs)), 1);
  }
  // The vehicle reports at its start, its clock one second ahead of the daemon's.
  void file_vehicle(double now_s) {
    rig.clock.set(now_s);
    ASSERT_EQ(bus.deliver(rig.channels.vehicle_state,
                          test::vehicle_message(now_s + 1.0, mission.vehicle.start)),
              1);
  }
  // Mission, belief, vehicle and a first plan, all at now_s.
  void ready_to_fly(double now_s) {
    file_mission(now_s);
    estimator.cycle(now_s);
    file_vehicle(now_s);
    rig.clock.set(now_s);
    ASSERT_EQ(planner.cycle(now_s), PlannerLoop::Step::planned);
    bus.take<plan_t>(rig.channels.plan);
  }
  void cycle(double now_s) {
    rig.clock.set(now_s);
    loop.cycle(now_s);
  }
  std::vector<command_t> commands() { return bus.take<command_t>(rig.channels.command); }
  std::vector<status_t> statuses() { return bus.take<status_t>(rig.channels.status); }
};

TEST(ExecutorLoop, WithoutAMissionItCommandsNothingAndReportsAt1Hz) {
  ExecutorRig r;
  int statuses = 0;
  for (int k = 0; k < 40; ++k) {  // 2 s
    r.cycle(k * kTick_s);
    EXPECT_TRUE(r.commands().empty());
    for (const status_t& status : r.statuses()) {
      ++statuses;
      EXPECT_EQ(status.failsafe_code, status_t::FAILSAFE_NO_MISSION);
      EXPECT_EQ(status.failsafe_state, "no_mission: no mission loaded");
      EXPECT_EQ(status.num_threads, 4);
      EXPECT_EQ(status.utime, kRigUnixUs);
    }
  }
  EXPECT_EQ(statuses, 2);  // at 0 and 1 s
}

TEST(ExecutorLoop, AStaleVehicleGetsHoverCommandsWithTheDaemonsOwnIds) {
  ExecutorRig r;
  r.file_mission(0.0);
  r.cycle(0.0);  // a mission, and no vehicle state ever: stale
  std::vector<command_t> sent = r.commands();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].action, command_t::ACTION_HOVER);
  EXPECT_EQ(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase + 1));
  std::vector<status_t> status = r.statuses();
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].failsafe_code, status_t::FAILSAFE_VEHICLE_STALE);
  EXPECT_NE(r.rig.take_log().find("warning failsafe: vehicle_stale ("), std::string::npos);
  // Every tick while it lasts, the same hover (the vehicle acts on it once).
  r.cycle(kTick_s);
  sent = r.commands();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase + 1));
  EXPECT_TRUE(r.statuses().empty());  // not due, nothing changed
}

TEST(ExecutorLoop, CommandsEveryTickAlongThePlanAndHoversWhenTheVehicleFallsSilent) {
  ExecutorRig r;
  r.ready_to_fly(0.0);
  double now = 0.0;
  std::int64_t last_sequence = 0;
  for (int k = 0; k < 20; ++k, now += kTick_s) {
    r.file_vehicle(now);
    r.cycle(now);
    const std::vector<command_t> sent = r.commands();
    ASSERT_EQ(sent.size(), 1u) << "tick " << k;  // every tick: the vehicle's heartbeat
    EXPECT_GE(sent[0].sequence, last_sequence);
    EXPECT_GE(sent[0].sequence, 1);
    EXPECT_LT(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase));
    last_sequence = sent[0].sequence;
  }
  const std::vector<status_t> nominal = r.statuses();
  ASSERT_FALSE(nominal.empty());
  EXPECT_EQ(nominal.back().failsafe_code, status_t::FAILSAFE_NONE);
  r.rig.take_log();

  // Silence from the vehicle for longer than vehicle_stale_s: a hover, and a status at once.
  const double silent_s = now - kTick_s;
  now = silent_s + r.rig.config.daemon.vehicle_stale_s + kTick_s;
  r.cycle(now);
  std::vector<command_t> sent = r.commands();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].action, command_t::ACTION_HOVER);
  EXPECT_EQ(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase + 1));
  std::vector<status_t> status = r.statuses();
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].failsafe_code, status_t::FAILSAFE_VEHICLE_STALE);
  EXPECT_NE(r.rig.take_log().find("warning failsafe: vehicle_stale"), std::string::npos);

  // It comes back: the executor goes on from its own ids, and the failsafe clears.
  now += kTick_s;
  r.file_vehicle(now);
  r.cycle(now);
  sent = r.commands();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_GE(sent[0].sequence, last_sequence);
  EXPECT_LT(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase));
  status = r.statuses();
  ASSERT_EQ(status.size(), 1u);
  EXPECT_EQ(status[0].failsafe_code, status_t::FAILSAFE_NONE);
  EXPECT_NE(r.rig.take_log().find("info failsafe: cleared, nominal"), std::string::npos);

  // Silent again: a new hover, with a new id.
  now += r.rig.config.daemon.vehicle_stale_s + kTick_s;
  r.cycle(now);
  sent = r.commands();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, static_cast<std::int64_t>(bridge::kHoverSequenceBase + 2));
}

TEST(ExecutorLoop, WithoutAPlanItAsksThePlannerForOne) {
  ExecutorRig r;
  r.file_mission(0.0);
  r.estimator.cycle(0.0);
  r.file_vehicle(0.0);
  EXPECT_FALSE(r.rig.handoffs.replan_requested.load());
  r.cycle(0.0);
  EXPECT_TRUE(r.rig.handoffs.replan_requested.load());
  const auto flight = r.rig.handoffs.flight.get();
  ASSERT_NE(flight, nullptr);
  EXPECT_EQ(flight->generation, 1u);
  EXPECT_FALSE(flight->acting);
  EXPECT_EQ(r.commands().size(), 1u);
}

TEST(ExecutorLoop, TheStatusCarriesTheCountersOfTheInputsAndTheBus) {
  ExecutorRig r;
  r.bus.set_signing(true);
  bus::BusCounts counts;
  counts.total.unsigned_messages = 3;
  counts.total.replayed = 1;
  counts.by_channel["ALOFT_VEHICLE_STATE"] = counts.total;
  r.bus.set_counts(counts);
  r.ready_to_fly(0.0);
  const std::vector<std::uint8_t> garbage = {1, 2, 3};
  ASSERT_EQ(r.bus.deliver_bytes(r.rig.channels.detections, garbage), 1);
  r.file_vehicle(0.0);
  r.cycle(0.0);
  const std::vector<status_t> status = r.statuses();
  ASSERT_EQ(status.size(), 1u);
  EXPECT_TRUE(status[0].bus_verified);
  EXPECT_EQ(status[0].bus_unsigned, 3);
  EXPECT_EQ(status[0].bus_replayed, 1);
  EXPECT_EQ(status[0].invalid_messages, 1);
  EXPECT_EQ(status[0].missions_installed, 1);
  EXPECT_EQ(status[0].planner_n_points, r.rig.handoffs.planner_figures.get()->plan.n_pg_used);
  EXPECT_DOUBLE_EQ(status[0].planner_deadline_ms, 1e3 * r.rig.config.daemon.planner_deadline_s);
  ASSERT_EQ(status[0].num_threads, 4);
  EXPECT_EQ(status[0].threads[0].name, "lcm-io");
  // Four messages filed in the first window (1 ms at least): mission, vehicle x2, garbage.
  EXPECT_GT(status[0].threads[0].rate_hz, 0.0);
  EXPECT_EQ(status[0].threads[2].name, "planner");
  EXPECT_EQ(r.rig.handoffs.messages.load(), 0);  // taken by the status
  const std::string log = r.rig.take_log();
  EXPECT_NE(log.find("warning 1 invalid message(s) dropped"), std::string::npos) << log;
  EXPECT_NE(log.find("warning bus: 4 message(s) dropped in the last"), std::string::npos) << log;
  EXPECT_NE(log.find("ALOFT_VEHICLE_STATE: 3 unsigned, 1 replayed"), std::string::npos) << log;
  EXPECT_NE(log.find("info mission '" + r.mission.name + "' as generation 1 installed"),
            std::string::npos)
      << log;
  // Logged once: the next status says nothing of what it already said.
  r.file_vehicle(1.0);
  r.cycle(1.0);
  ASSERT_EQ(r.statuses().size(), 1u);
  EXPECT_EQ(r.rig.take_log().find("dropped"), std::string::npos);
}

}  // namespace
}  // namespace aloft::daemon
