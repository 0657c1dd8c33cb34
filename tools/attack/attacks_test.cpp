// aloft-attack's messages are the attacks docs/reliability.md describes: the valid ones pass
// aloftd's own mission checks (so what refuses them is a defence, not a malformed message), the
// big one is the size asked for, and the vehicle state says FINISHED at t = 0.
#include "attacks.hpp"

#include "aloft/world/limits.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bridge/mission_message.hpp"

#include <gtest/gtest.h>

namespace aloft::attack {
namespace {

mission_t shipped_mission(const std::string& name) {
  const ScenarioLoadResult loaded =
      load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(loaded.scenario.has_value());
  return bridge::to_message(loaded.scenario->mission, 1);
}

vehicle_state_t at_start(const mission_t& mission) {
  vehicle_state_t state{};
  state.x_m = mission.vehicle.start_x_m;
  state.y_m = mission.vehicle.start_y_m;
  state.sim_time_s = 12.5;
  state.mode = vehicle_state_t::MODE_FLYING;
  return state;
}

TEST(Attacks, EveryNameNamesItsAttack) {
  for (const std::string& name : attack_names()) {
    const std::optional<Attack> attack = attack_from_name(name);
    ASSERT_TRUE(attack.has_value()) << name;
    EXPECT_EQ(attack_names()[static_cast<std::size_t>(*attack)], name);
  }
  EXPECT_FALSE(attack_from_name("frobnicate").has_value());
}

TEST(Attacks, ACrowdedMissionAtTheObstacleBoundIsValidOneMoreIsNot) {
  for (const std::string name : {"default", "harbour"}) {
    const mission_t mission = shipped_mission(name);
    const auto bound = static_cast<int>(limits::kMaxObstacles);
    const mission_t crowded = with_many_obstacles(mission, at_start(mission), bound, 10.0, 2);
    EXPECT_EQ(crowded.num_obstacles, bound) << name;
    const bridge::MissionDecodeResult taken = bridge::from_message(crowded);
    EXPECT_TRUE(taken.errors.empty()) << name << ": " << taken.errors.front();
    const mission_t over = with_many_obstacles(mission, at_start(mission), bound + 1, 10.0, 2);
    EXPECT_FALSE(bridge::from_message(over).errors.empty()) << name;
  }
}

TEST(Attacks, APaddedMissionHasTheSizeAskedFor) {
  const mission_t mission = shipped_mission("default");
  constexpr std::int64_t kSize_bytes = 1 << 20;
  const mission_t big = padded_mission(mission, kSize_bytes, 3);
  // Within one empty obstacle (6 bytes) of the size.
  EXPECT_LE(big.getEncodedSize(), kSize_bytes);
  EXPECT_GT(big.getEncodedSize(), kSize_bytes - 6);
  EXPECT_EQ(big.num_obstacles, static_cast<std::int32_t>(big.obstacles.size()));
}

TEST(Attacks, TheForgedStateSaysFinishedAtTimeZeroWhereTheVehicleIs) {
  const mission_t mission = shipped_mission("default");
  const vehicle_state_t state = finished_at_start(at_start(mission), 77);
  EXPECT_EQ(state.mode, vehicle_state_t::MODE_FINISHED);
  EXPECT_EQ(state.sim_time_s, 0.0);
  EXPECT_EQ(state.utime, 77);
  EXPECT_EQ(state.x_m, mission.vehicle.start_x_m);
}

TEST(Attacks, GarbageIsReproducibleFromItsSeed) {
  const std::vector<std::vector<std::uint8_t>> heard = {{1, 2, 3, 4, 5, 6, 7, 8}};
  std::mt19937_64 first(9), second(9);
  for (int k = 0; k < 50; ++k) {
    const std::vector<std::uint8_t> a = garbage(heard, 512, first);
    EXPECT_LE(a.size(), 512u);
    EXPECT_EQ(a, garbage(heard, 512, second));
  }
}

}  // namespace
}  // namespace aloft::attack
