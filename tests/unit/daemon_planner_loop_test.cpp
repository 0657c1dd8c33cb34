// aloftd's planner loop (daemon/loops/planner_loop.*), driven cycle by cycle over a fake bus: it
// waits for a mission, a belief of it and a vehicle; plans when due (every T_r, or when the
// executor asks; compute-aware: when asked, or once the plan is half as old as plan-stale);
// hands each plan over and publishes ALOFT_PLAN numbered from 1; beats after the roadmap.
#include "loops/planner_loop.hpp"

#include "aloft/plan_t.hpp"
#include "loops/estimator_loop.hpp"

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
using Step = PlannerLoop::Step;

struct PlannerRig {
  explicit PlannerRig(AloftConfig config = paper_config()) : rig(bus, std::move(config)) {
    // Each reading of the clock is 1 ms of planning: a deadline expires after a known count.
    rig.clock.step_s = 1e-3;
  }
  FakeBus bus;
  LoopRig rig;
  Mission mission = test::shipped_scenario("default").mission;
  EstimatorLoop estimator{rig.wiring()};
  int beats = 0;
  PlannerLoop loop{rig.wiring(), [this] { ++beats; }};

  void file_mission(double now_s) {
    rig.clock.set(now_s);
    ASSERT_EQ(bus.deliver(rig.channels.mission, bridge::to_message(mission, kRigUnixUs)), 1);
  }
  void file_vehicle(double time_s, double now_s) {
    rig.clock.set(now_s);
    ASSERT_EQ(bus.deliver(rig.channels.vehicle_state,
                          test::vehicle_message(time_s, mission.vehicle.start)),
              1);
  }
  Step cycle(double now_s) {
    rig.clock.set(now_s);
    return loop.cycle(now_s);
  }
  std::vector<plan_t> plans() { return bus.take<plan_t>(rig.channels.plan); }
};

TEST(PlannerLoop, WaitsForAMissionABeliefOfItAndAVehicle) {
  PlannerRig r;
  EXPECT_EQ(r.cycle(0.0), Step::waiting);
  r.file_mission(0.0);
  EXPECT_EQ(r.cycle(0.1), Step::waiting);  // no belief yet
  r.estimator.cycle(0.1);
  EXPECT_EQ(r.cycle(0.2), Step::waiting);  // no vehicle yet
  EXPECT_TRUE(r.plans().empty());
  EXPECT_EQ(r.rig.handoffs.plans.version(), 0u);
  EXPECT_EQ(r.beats, 0);
  r.file_vehicle(0.5, 0.3);
  EXPECT_EQ(r.cycle(0.3), Step::planned);
  EXPECT_EQ(r.plans().size(), 1u);
}

TEST(PlannerLoop, PlansEveryReplanPeriodOrWhenAskedAndNumbersItsPlans) {
  PlannerRig r;
  const double period_s = r.rig.config.planner.replan_period_s;
  ASSERT_GT(period_s, 0.5);
  r.file_mission(0.0);
  r.estimator.cycle(0.0);
  r.file_vehicle(2.0, 1.0);
  ASSERT_EQ(r.cycle(1.25), Step::planned);
  EXPECT_EQ(r.beats, 1);  // after the roadmap
  std::vector<plan_t> sent = r.plans();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, 1);
  EXPECT_EQ(sent[0].utime, kRigUnixUs);
  // The vehicle's time when it reported, plus the daemon time since.
  EXPECT_DOUBLE_EQ(sent[0].sim_time_s, 2.25);
  EXPECT_DOUBLE_EQ(sent[0].deadline_ms, 1e3 * r.rig.config.daemon.planner_deadline_s);
  EXPECT_GT(sent[0].num_nodes, 0);
  const auto handed = r.rig.handoffs.plans.get();
  ASSERT_NE(handed, nullptr);
  EXPECT_EQ(handed->generation, 1u);
  EXPECT_GT(handed->made_s, 1.25);  // when it was done, on the clock
  EXPECT_EQ(r.rig.handoffs.plans_made.load(), 1);
  EXPECT_EQ(r.rig.handoffs.planning_cycles.load(), 1u);
  EXPECT_FALSE(r.rig.handoffs.planning.load());
  const auto figures = r.rig.handoffs.planner_figures.get();
  ASSERT_NE(figures, nullptr);
  EXPECT_DOUBLE_EQ(figures->deadline_ms, sent[0].deadline_ms);
  EXPECT_DOUBLE_EQ(figures->time_used_ms, sent[0].plan_time_ms);
  EXPECT_NE(r.rig.take_log().find("debug plan 1: depth "), std::string::npos);

  // Not due: neither asked nor T_r old.
  EXPECT_EQ(r.cycle(handed->made_s + 0.5 * period_s), Step::waiting);
  // Asked by the executor: planned at once, the request answered, the roadmap kept.
  r.rig.handoffs.replan_requested.store(true);
  ASSERT_EQ(r.cycle(handed->made_s + 0.6 * period_s), Step::planned);
  EXPECT_FALSE(r.rig.handoffs.replan_requested.load());
  EXPECT_EQ(r.beats, 1);
  sent = r.plans();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, 2);
  // T_r after the last plan: planned unasked.
  const double last_s = r.rig.handoffs.plans.get()->made_s;
  EXPECT_EQ(r.cycle(last_s + 0.99 * period_s), Step::waiting);
  ASSERT_EQ(r.cycle(last_s + period_s), Step::planned);
  sent = r.plans();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, 3);
  EXPECT_EQ(r.rig.handoffs.plans.version(), 3u);
}

TEST(PlannerLoop, ABeliefOfAnotherMissionIsWaitedOut) {
  PlannerRig r;
  r.file_mission(0.0);
  r.estimator.cycle(0.0);
  r.file_vehicle(1.0, 0.5);
  ASSERT_EQ(r.cycle(0.5), Step::planned);
  r.plans();
  r.mission.name = "another";
  r.file_mission(kMissionHoldOff_s + 1.0);
  r.file_vehicle(1.0 + kMissionHoldOff_s, kMissionHoldOff_s + 1.0);
  r.rig.handoffs.replan_requested.store(true);
  // The belief is still the old mission's until the estimator has run.
  EXPECT_EQ(r.cycle(kMissionHoldOff_s + 1.1), Step::waiting);
  r.estimator.cycle(kMissionHoldOff_s + 1.1);
  ASSERT_EQ(r.cycle(kMissionHoldOff_s + 1.2), Step::planned);
  EXPECT_EQ(r.beats, 2);  // a roadmap for the new mission
  EXPECT_EQ(r.rig.handoffs.plans.get()->generation, 2u);
  const std::vector<plan_t> sent = r.plans();
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].sequence, 2);  // the numbering goes on
}

TEST(PlannerLoop, ComputeAwarePlansWhenAskedOrOnceThePlanIsHalfwayToStale) {
  PlannerRig r(AloftConfig{});
  ASSERT_TRUE(r.rig.config.planner.compute_aware);
  const double unasked_s = 0.5 * r.rig.config.daemon.plan_stale_s;
  ASSERT_GT(unasked_s, r.rig.config.planner.replan_period_s);
  r.file_mission(0.0);
  r.estimator.cycle(0.0);
  r.file_vehicle(1.0, 0.5);
  ASSERT_EQ(r.cycle(0.5), Step::planned);
  const double made_s = r.rig.handoffs.plans.get()->made_s;
  // T_r is the executor's to judge: unasked, it waits until half of plan_stale_s.
  EXPECT_EQ(r.cycle(made_s + r.rig.config.planner.replan_period_s), Step::waiting);
  EXPECT_EQ(r.cycle(made_s + 0.99 * unasked_s), Step::waiting);
  ASSERT_EQ(r.cycle(made_s + unasked_s), Step::planned);
  const std::vector<plan_t> sent = r.plans();
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[1].sequence, 2);
  EXPECT_NE(sent[1].growth_stop, plan_t::GROWTH_FIXED);  // the compute-aware planner's
}

}  // namespace
}  // namespace aloft::daemon
