// Tests of tools/mavlink/mission_intake.hpp: a mission installed, the same one again (another
// utime) changing nothing, another replacing it, and refusals counted: garbage, a truncation, a
// mission that does not check, an oversized message.
#include "mission_intake.hpp"

#include "bridge/message_budget.hpp"
#include "bridge/mission_message.hpp"
#include "lcm_codec.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

namespace aloft::mavlink_bridge {
namespace {

std::vector<std::uint8_t> encoded(const Mission& mission, std::int64_t utime) {
  return bus::encode(bridge::to_message(mission, utime));
}

MissionIntake::Filed file(MissionIntake& intake, const std::vector<std::uint8_t>& bytes) {
  return intake.file(bytes.data(), static_cast<int>(bytes.size()));
}

TEST(MissionIntake, InstallsThenIgnoresTheSameMissionThenTakesAnother) {
  MissionIntake intake;
  EXPECT_EQ(intake.mission(), nullptr);
  const Mission mission = test::shipped_scenario("default").mission;
  EXPECT_EQ(file(intake, encoded(mission, 1)), MissionIntake::Filed::installed);
  ASSERT_NE(intake.mission(), nullptr);
  EXPECT_EQ(intake.mission()->name, mission.name);
  EXPECT_EQ(intake.mission()->vehicle.start, mission.vehicle.start);
  const std::shared_ptr<const Mission> first = intake.mission();
  EXPECT_EQ(file(intake, encoded(mission, 2)), MissionIntake::Filed::same);
  EXPECT_EQ(intake.mission(), first);
  Mission moved = mission;
  moved.vehicle.start = {20.0, 30.0};
  EXPECT_EQ(file(intake, encoded(moved, 3)), MissionIntake::Filed::installed);
  EXPECT_EQ(intake.mission()->vehicle.start, Vec2(20.0, 30.0));
  EXPECT_EQ(first->vehicle.start, mission.vehicle.start);  // a holder keeps its mission
  EXPECT_EQ(intake.refused(), 0);
}

TEST(MissionIntake, RefusesWhatDoesNotDecodeOrCheckAndKeepsTheMissionInForce) {
  MissionIntake intake;
  const Mission mission = test::shipped_scenario("default").mission;
  const std::vector<std::uint8_t> good = encoded(mission, 1);
  ASSERT_EQ(file(intake, good), MissionIntake::Filed::installed);

  const std::vector<std::uint8_t> garbage(64, 0xA5);
  EXPECT_EQ(file(intake, garbage), MissionIntake::Filed::refused);
  std::vector<std::uint8_t> truncated(good.begin(), good.end() - 3);
  EXPECT_EQ(file(intake, truncated), MissionIntake::Filed::refused);
  Mission outside = mission;
  outside.vehicle.start = {-500.0, 10.0};  // outside the world's bounds
  EXPECT_EQ(file(intake, encoded(outside, 2)), MissionIntake::Filed::refused);
  EXPECT_NE(intake.last_refusal().find("start"), std::string::npos) << intake.last_refusal();
  const std::vector<std::uint8_t> huge(bridge::kMissionBudget_bytes + 1, 0);
  EXPECT_EQ(file(intake, huge), MissionIntake::Filed::refused);
  EXPECT_NE(intake.last_refusal().find("budget"), std::string::npos) << intake.last_refusal();
  EXPECT_EQ(intake.file(nullptr, 10), MissionIntake::Filed::refused);
  EXPECT_EQ(intake.file(good.data(), -1), MissionIntake::Filed::refused);
  EXPECT_EQ(intake.refused(), 6);
  EXPECT_EQ(intake.mission()->name, mission.name);
}

}  // namespace
}  // namespace aloft::mavlink_bridge
