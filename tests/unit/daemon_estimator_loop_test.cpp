// aloftd's estimator loop (daemon/loops/estimator_loop.*), driven cycle by cycle over a fake bus:
// nothing before a mission, the belief handed over and ALOFT_BELIEF every 0.5 s, a tick per
// sensor frame, a vehicle clock that goes back, a new mission afresh.
#include "loops/estimator_loop.hpp"

#include "aloft/belief_t.hpp"

#include "support/fake_bus.hpp"
#include "support/loop_rig.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace aloft::daemon {
namespace {

using test::FakeBus;
using test::kRigUnixUs;
using test::LoopRig;

struct EstimatorRig {
  FakeBus bus;
  LoopRig rig{bus};
  Mission mission = test::shipped_scenario("default").mission;
  EstimatorLoop loop{rig.wiring()};

  void file_mission(double now_s) {
    rig.clock.set(now_s);
    ASSERT_EQ(bus.deliver(rig.channels.mission, bridge::to_message(mission, kRigUnixUs)), 1);
  }
  // A frame of no detections at vehicle time time_s, looking from the vehicle's start.
  void file_frame(double time_s) {
    SensorFrame frame;
    frame.time_s = time_s;
    frame.camera = Camera(mission.vehicle.start, 0.0, mission.vehicle.camera_fov_rad,
                          mission.vehicle.camera_range_m);
    frame.detections.assign(mission.agents.size(), std::nullopt);
    ASSERT_EQ(bus.deliver(rig.channels.detections, bridge::to_message(frame, mission, kRigUnixUs)),
              1);
  }
  std::vector<belief_t> beliefs() { return bus.take<belief_t>(rig.channels.belief); }
};

TEST(EstimatorLoop, DoesNothingBeforeAMission) {
  EstimatorRig r;
  r.loop.cycle(0.0);
  r.loop.cycle(1.0);
  EXPECT_TRUE(r.bus.sent().empty());
  EXPECT_EQ(r.rig.handoffs.belief.version(), 0u);
}

TEST(EstimatorLoop, HandsOverTheBeliefAndPublishesItEveryHalfSecond) {
  EstimatorRig r;
  r.file_mission(0.0);
  r.loop.cycle(0.0);
  const auto belief = r.rig.handoffs.belief.get();
  ASSERT_NE(belief, nullptr);
  EXPECT_EQ(belief->generation, 1u);
  EXPECT_EQ(belief->snapshot->agents.size(), r.mission.agents.size());
  EXPECT_NE(r.rig.take_log().find("info estimator: " + std::to_string(r.mission.agents.size()) +
                                  " filters for mission '" + r.mission.name + "'"),
            std::string::npos);
  std::vector<belief_t> sent = r.beliefs();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].utime, kRigUnixUs);
  EXPECT_EQ(sent[0].num_agents, static_cast<int>(r.mission.agents.size()));
  // At 10 Hz: one ALOFT_BELIEF each 0.5 s, whatever the cycles in between.
  int published = 0;
  for (int k = 1; k <= 20; ++k) {
    r.loop.cycle(0.1 * k);
    published += static_cast<int>(r.beliefs().size());
  }
  EXPECT_EQ(published, 4);  // at 0.5, 1.0, 1.5, 2.0
  // Without frames the belief stands: handed over once.
  EXPECT_EQ(r.rig.handoffs.belief.version(), 1u);
}

TEST(EstimatorLoop, TicksWithEverySensorFrameAndSkipsOneOutOfOrder) {
  EstimatorRig r;
  r.file_mission(0.0);
  r.loop.cycle(0.0);
  r.file_frame(0.1);
  r.file_frame(0.2);
  r.loop.cycle(0.1);
  const auto belief = r.rig.handoffs.belief.get();
  EXPECT_EQ(r.rig.handoffs.belief.version(), 2u);  // once a cycle, however many frames
  EXPECT_EQ(belief->snapshot->ticks, 2u);
  EXPECT_DOUBLE_EQ(belief->snapshot->time_s, 0.2);
  // A frame older than the last (by less than a restart): the belief has moved past it.
  r.file_frame(0.15);
  r.loop.cycle(0.2);
  EXPECT_EQ(r.rig.handoffs.belief.version(), 2u);
  EXPECT_EQ(r.rig.handoffs.belief.get()->snapshot->ticks, 2u);
}

TEST(EstimatorLoop, AVehicleClockThatGoesBackIsResyncedAndSaidSo) {
  EstimatorRig r;
  r.file_mission(0.0);
  r.loop.cycle(0.0);
  r.file_frame(5.0);
  r.loop.cycle(0.1);
  r.rig.take_log();
  r.file_frame(1.0);  // 4 s back: a restarted vehicle
  r.file_frame(1.1);
  r.loop.cycle(0.2);
  const std::string log = r.rig.take_log();
  EXPECT_NE(log.find("warning estimator: sensor time went back from 5.00 s to 1.00 s; resyncing"),
            std::string::npos)
      << log;
  const auto belief = r.rig.handoffs.belief.get();
  EXPECT_EQ(belief->snapshot->ticks, 3u);
  // 5 s, then 0 s for the jump back, then 0.1 s.
  EXPECT_NEAR(belief->snapshot->time_s, 5.1, 1e-9);
}

TEST(EstimatorLoop, ANewMissionBeginsTheBeliefAfresh) {
  EstimatorRig r;
  r.file_mission(0.0);
  r.loop.cycle(0.0);
  r.file_frame(0.1);
  r.loop.cycle(0.1);
  ASSERT_EQ(r.rig.handoffs.belief.get()->snapshot->ticks, 1u);
  r.mission.name = "another";
  r.file_mission(kMissionHoldOff_s + 1.0);
  r.rig.take_log();
  r.loop.cycle(kMissionHoldOff_s + 1.0);
  const auto belief = r.rig.handoffs.belief.get();
  EXPECT_EQ(belief->generation, 2u);
  EXPECT_EQ(belief->snapshot->ticks, 0u);
  EXPECT_NE(r.rig.take_log().find("filters for mission 'another'"), std::string::npos);
}

}  // namespace
}  // namespace aloft::daemon
