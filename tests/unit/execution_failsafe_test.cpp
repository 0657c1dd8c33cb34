// The failsafe state machine (lib/execution/failsafe.*), in the manner of PX4's failsafe_test:
// timelines of what the daemon knows, tick by tick, against the state, the action and the words
// expected — every trigger, every resume, the priorities between them, and bad input.
#include "aloft/execution/failsafe.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft {
namespace {

// A mission loaded at t = 0 with fresh vehicle states every 0.05 s and plans every 2 s up to
// `now_s`, unless a test says otherwise.
FailsafeInputs flying(double now_s) {
  FailsafeInputs in;
  in.now_s = now_s;
  in.mission_loaded = true;
  in.mission_loaded_s = 0.0;
  in.last_vehicle_state_s = std::floor(now_s / 0.05) * 0.05;
  in.last_plan_s = std::floor(now_s / 2.0) * 2.0;
  return in;
}

TEST(Failsafe, IdleWithoutAMissionThenNominalOnceOneIsLoaded) {
  Failsafe failsafe;
  FailsafeInputs in;
  in.now_s = 1.0;
  FailsafeReport r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::no_mission);
  EXPECT_EQ(r.action, FailsafeAction::idle);
  EXPECT_EQ(r.reason, "no mission loaded");
  EXPECT_FALSE(r.changed);

  r = failsafe.update(flying(1.05));
  EXPECT_EQ(r.state, FailsafeState::nominal);
  EXPECT_EQ(r.action, FailsafeAction::follow_plan);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(r.since_s, 1.05);
  EXPECT_EQ(r.reason, "");
  EXPECT_FALSE(failsafe.update(flying(1.10)).changed);
}

TEST(Failsafe, StaleVehicleStateHoversAndResumesWhenAFreshOneArrives) {
  Failsafe failsafe({0.5, 5.0});
  failsafe.update(flying(10.0));
  FailsafeInputs in = flying(10.49);
  in.last_vehicle_state_s = 10.0;                                // the vehicle's last word
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::nominal);  // 0.49 s: not yet
  in.now_s = 10.5;
  FailsafeReport r = failsafe.update(in);  // 0.5 s exactly: stale
  EXPECT_EQ(r.state, FailsafeState::vehicle_stale);
  EXPECT_EQ(r.action, FailsafeAction::hover);
  EXPECT_EQ(r.reason, "vehicle state 0.5 s old");
  in.now_s = 11.3;
  r = failsafe.update(in);
  EXPECT_FALSE(r.changed);
  EXPECT_EQ(r.reason, "vehicle state 1.3 s old");
  EXPECT_EQ(r.since_s, 10.5);
  in.last_vehicle_state_s = 11.35;  // the vehicle is back
  in.now_s = 11.35;
  r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::nominal);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(failsafe.entries(FailsafeState::vehicle_stale), 1);
}

TEST(Failsafe, NoVehicleStateAtAllIsStale) {
  Failsafe failsafe;
  FailsafeInputs in = flying(0.2);
  in.last_vehicle_state_s.reset();
  const FailsafeReport r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::vehicle_stale);
  EXPECT_EQ(r.reason, "no vehicle state yet");
}

TEST(Failsafe, StalePlanHoversAndResumesOnlyWithAPlanMadeSince) {
  Failsafe failsafe({0.5, 5.0});
  failsafe.update(flying(3.0));
  FailsafeInputs in = flying(6.99);
  in.last_plan_s = 2.0;  // the planner went quiet after its plan at 2 s
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::nominal);  // 4.99 s: not yet
  in = flying(7.0);
  in.last_plan_s = 2.0;
  FailsafeReport r = failsafe.update(in);  // 5 s exactly: stale
  EXPECT_EQ(r.state, FailsafeState::plan_stale);
  EXPECT_EQ(r.action, FailsafeAction::hover);
  EXPECT_EQ(r.reason, "no plan for 5.0 s");
  const double entered = r.since_s;
  in.now_s = 9.0;
  in.last_vehicle_state_s = 9.0;
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::plan_stale);
  in.last_plan_s = 9.0;  // a plan at last
  r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::nominal);
  EXPECT_GT(r.since_s, entered);
}

TEST(Failsafe, BeforeTheFirstPlanThePlansAgeCountsFromTheMissionsLoading) {
  Failsafe failsafe({0.5, 5.0});
  FailsafeInputs in = flying(104.0);
  in.mission_loaded_s = 100.0;
  in.last_plan_s.reset();
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::nominal);
  in.now_s = in.last_vehicle_state_s.emplace(105.0);
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::plan_stale);
  // A plan of an earlier mission does not count for this one either.
  Failsafe other({0.5, 5.0});
  in.last_plan_s = 99.0;
  const FailsafeReport r = other.update(in);
  EXPECT_EQ(r.state, FailsafeState::plan_stale);
  EXPECT_EQ(r.reason, "no plan for 5.0 s");
}

TEST(Failsafe, AStaleVehicleOutranksAStalePlanAndOneUpdateSettles) {
  Failsafe failsafe({0.5, 5.0});
  failsafe.update(flying(1.0));
  FailsafeInputs in = flying(8.0);
  in.last_plan_s = 1.0;
  in.last_vehicle_state_s = 7.0;  // both stale at once
  FailsafeReport r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::vehicle_stale);
  // A stale plan while the vehicle is away is not reported on top of it.
  EXPECT_EQ(failsafe.entries(FailsafeState::plan_stale), 0);
  // The vehicle comes back while the plan is still stale: straight on to plan_stale, in one update.
  in.now_s = 8.5;
  in.last_vehicle_state_s = 8.5;
  r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::plan_stale);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(failsafe.entries(FailsafeState::nominal), 2);  // passed through on the way
  // And from plan_stale the vehicle going stale again takes over.
  in.now_s = 9.5;
  r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::vehicle_stale);
}

TEST(Failsafe, FinishedIsIdleUntilANewMissionAndLosingTheMissionOutranksAll) {
  Failsafe failsafe;
  failsafe.update(flying(1.0));
  FailsafeInputs in = flying(30.0);
  in.mission_finished = true;
  in.last_vehicle_state_s = 1.0;  // even with the vehicle silent
  FailsafeReport r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::finished);
  EXPECT_EQ(r.action, FailsafeAction::idle);
  EXPECT_EQ(r.reason, "mission finished");
  in.now_s = 40.0;
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::finished);  // terminal while it is so
  in = flying(50.0);
  in.mission_loaded_s = 50.0;  // a new mission
  EXPECT_EQ(failsafe.update(in).state, FailsafeState::nominal);
  in.mission_loaded = false;
  in.now_s = 51.0;
  r = failsafe.update(in);
  EXPECT_EQ(r.state, FailsafeState::no_mission);
  EXPECT_EQ(failsafe.entries(FailsafeState::no_mission), 2);
}

TEST(Failsafe, RefusesBadThresholdsAndTimes) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const FailsafeThresholds bad :
       {FailsafeThresholds{0.0, 5.0}, FailsafeThresholds{0.5, -1.0}, FailsafeThresholds{nan, 5.0},
        FailsafeThresholds{0.5, HUGE_VAL}}) {
    EXPECT_THROW(Failsafe{bad}, std::invalid_argument);
  }
  try {
    Failsafe{FailsafeThresholds{0.5, 0.0}};
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("plan_stale_s"), std::string::npos) << error.what();
  }
  Failsafe failsafe;
  failsafe.update(flying(5.0));
  EXPECT_THROW(failsafe.update(flying(4.0)), std::invalid_argument);  // time ran backwards
  FailsafeInputs in = flying(6.0);
  in.now_s = nan;
  EXPECT_THROW(failsafe.update(in), std::invalid_argument);
  EXPECT_EQ(failsafe.state(), FailsafeState::nominal);  // refused updates change nothing
}

TEST(Failsafe, NamesEveryStateAndAction) {
  EXPECT_STREQ(to_string(FailsafeState::no_mission), "no_mission");
  EXPECT_STREQ(to_string(FailsafeState::finished), "finished");
  EXPECT_STREQ(to_string(FailsafeState::vehicle_stale), "vehicle_stale");
  EXPECT_STREQ(to_string(FailsafeState::plan_stale), "plan_stale");
  EXPECT_STREQ(to_string(FailsafeState::nominal), "nominal");
  EXPECT_STREQ(to_string(FailsafeAction::idle), "idle");
  EXPECT_STREQ(to_string(FailsafeAction::hover), "hover");
  EXPECT_STREQ(to_string(FailsafeAction::follow_plan), "follow_plan");
}

}  // namespace
}  // namespace aloft
