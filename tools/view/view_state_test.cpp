// ViewState: what decoded messages become in the page's JSON, and that garbage is counted and
// changes nothing.
#include "view_state.hpp"

#include "lcm_codec.hpp"

#include "aloft/core/random.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace aloft::view {
namespace {

template <typename T>
std::vector<std::uint8_t> encoded(const T& message) {
  return bus::encode(message);
}

template <typename T>
bool apply(ViewState& state, const std::string& channel, const T& message, std::int64_t utime) {
  const std::vector<std::uint8_t> bytes = encoded(message);
  return state.apply(channel, bytes.data(), bytes.size(), utime);
}

mission_t small_mission(const std::string& name) {
  mission_t m{};
  m.utime = 1;
  m.name = name;
  m.duration_s = 300.0;
  m.bounds_min_x_m = 0.0;
  m.bounds_min_y_m = 0.0;
  m.bounds_max_x_m = 200.0;
  m.bounds_max_y_m = 100.0;
  m.vehicle.start_x_m = 10.0;
  m.vehicle.start_y_m = 20.0;
  obstacle_t building;
  building.num_vertices = 3;
  building.x_m = {50.0, 60.0, 55.0};
  building.y_m = {50.0, 50.0, 60.0};
  building.no_fly = true;
  building.blocks_sight = true;
  m.obstacles = {building};
  m.num_obstacles = 1;
  finish_area_t area{};
  area.min_x_m = 180.0;
  area.min_y_m = 80.0;
  area.max_x_m = 200.0;
  area.max_y_m = 100.0;
  area.reward = 150.0;
  m.finish_areas = {area};
  m.num_finish_areas = 1;
  m.roads.num_nodes = 0;
  m.roads.num_links = 0;
  agent_spec_t agent{};
  agent.id = "boat";
  agent.kind = agent_spec_t::KIND_DANGER;
  agent.motion = agent_spec_t::MOTION_FREE;
  m.agents = {agent};
  m.num_agents = 1;
  return m;
}

vehicle_state_t vehicle_at(double t, double x, double y) {
  vehicle_state_t v{};
  v.sim_time_s = t;
  v.x_m = x;
  v.y_m = y;
  v.mode = vehicle_state_t::MODE_FLYING;
  return v;
}

TEST(ViewState, AMissionAndAVehicleBecomeTheStatesFields) {
  ViewState state{ChannelNames{}};
  ASSERT_TRUE(apply(state, "ALOFT_MISSION", small_mission("harbour"), 10));
  ASSERT_TRUE(apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(1.5, 12.25, 20.5), 20));
  const nlohmann::json s = state.state(30);
  EXPECT_EQ(s["mission"]["name"], "harbour");
  EXPECT_DOUBLE_EQ(s["mission"]["bounds"]["max"][0].get<double>(), 200.0);
  EXPECT_EQ(s["mission"]["obstacles"][0]["polygon"].size(), 3u);
  EXPECT_EQ(s["mission"]["finish_areas"][0]["reward"], 150.0);
  EXPECT_EQ(s["mission"]["agents"][0]["kind"], "danger");
  EXPECT_DOUBLE_EQ(s["vehicle"]["position"][0].get<double>(), 12.25);
  EXPECT_EQ(s["vehicle"]["mode"], "flying");
  EXPECT_EQ(s["track"].size(), 1u);
  EXPECT_EQ(s["health"]["channels"]["ALOFT_VEHICLE_STATE"]["messages"], 1);
  EXPECT_NEAR(s["health"]["channels"]["ALOFT_VEHICLE_STATE"]["age_s"].get<double>(), 1e-5, 1e-12);
  EXPECT_EQ(state.sequence(), 2u);
  EXPECT_FALSE(state.update(30).contains("mission"));
}

TEST(ViewState, GarbageIsCountedAndChangesNothing) {
  ViewState state{ChannelNames{}};
  ASSERT_TRUE(apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(1.0, 5.0, 6.0), 1));
  const std::vector<std::uint8_t> garbage{0xde, 0xad, 0xbe, 0xef, 0x00, 0x01};
  EXPECT_FALSE(state.apply("ALOFT_VEHICLE_STATE", garbage.data(), garbage.size(), 2));
  // One encoding and a byte more is not one encoding (bus/lcm_codec.hpp's exact size).
  std::vector<std::uint8_t> longer = encoded(vehicle_at(7.0, 8.0, 9.0));
  longer.push_back(0);
  EXPECT_FALSE(state.apply("ALOFT_VEHICLE_STATE", longer.data(), longer.size(), 2));
  // A score that decodes but carries a NaN is refused too.
  score_t bad{};
  bad.value = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(apply(state, "ALOFT_SCORE", bad, 3));
  // A message of one channel's type on another's fails its fingerprint.
  EXPECT_FALSE(apply(state, "ALOFT_PLAN", vehicle_at(2.0, 1.0, 1.0), 4));
  // A channel the view does not listen to.
  EXPECT_FALSE(apply(state, "SOMETHING_ELSE", vehicle_at(2.0, 1.0, 1.0), 5));
  const nlohmann::json s = state.state(6);
  EXPECT_EQ(s["health"]["invalid_messages"], 4);
  EXPECT_EQ(s["health"]["channels"]["ALOFT_VEHICLE_STATE"]["invalid"], 2);
  EXPECT_EQ(s["health"]["channels"]["ALOFT_SCORE"]["invalid"], 1);
  EXPECT_DOUBLE_EQ(s["vehicle"]["position"][0].get<double>(), 5.0);
  EXPECT_TRUE(s["score"].is_null());
  EXPECT_EQ(state.sequence(), 1u);
}

TEST(ViewState, ASimulatorThatStartsOverStartsANewTrack) {
  ViewState state{ChannelNames{}};
  for (int i = 0; i < 5; ++i) apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(i, 10.0 * i, 0.0), i);
  EXPECT_EQ(state.state(5)["track"].size(), 5u);
  apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(0.0, 0.0, 0.0), 6);
  EXPECT_EQ(state.state(6)["track"].size(), 1u);
  // A hover adds no point.
  apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(0.5, 0.1, 0.0), 7);
  EXPECT_EQ(state.state(7)["track"].size(), 1u);
}

TEST(ViewState, ANewMissionStartsOverAndBumpsItsId) {
  ViewState state{ChannelNames{}};
  apply(state, "ALOFT_MISSION", small_mission("a"), 1);
  apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(1.0, 1.0, 1.0), 2);
  const auto first = state.update(2)["mission_id"].get<std::uint64_t>();
  mission_t again = small_mission("a");
  again.utime = 99;  // the ground station's clock moved on: the same mission, sent again
  apply(state, "ALOFT_MISSION", again, 3);
  EXPECT_EQ(state.update(3)["mission_id"].get<std::uint64_t>(), first);
  EXPECT_EQ(state.update(3)["track"].size(), 1u);
  apply(state, "ALOFT_MISSION", small_mission("b"), 4);
  EXPECT_EQ(state.update(4)["mission_id"].get<std::uint64_t>(), first + 1);
  EXPECT_EQ(state.update(4)["track"].size(), 0u);
}

TEST(ViewState, APlanKeepsItsGraphAndChosenAction) {
  ViewState state{ChannelNames{}};
  plan_t p{};
  p.sequence = 7;
  p.num_nodes = 2;
  p.node_x_m = {0.0, 30.0};
  p.node_y_m = {0.0, 40.0};
  plan_edge_t edge;
  edge.from_node = 0;
  edge.to_node = 1;
  edge.length_m = 50.0;
  edge.num_vertices = 2;
  edge.x_m = {0.0, 30.0};
  edge.y_m = {0.0, 40.0};
  p.edges = {edge};
  p.num_edges = 1;
  p.chosen_action.kind = plan_action_t::KIND_FLY;
  p.chosen_action.target_node = 1;
  p.num_actions = 0;
  p.depth_reached = 3;
  p.n_obs = 2;
  p.growth_stop = plan_t::GROWTH_BUDGET;
  p.kept = true;
  ASSERT_TRUE(apply(state, "ALOFT_PLAN", p, 1'000'000));
  ASSERT_TRUE(apply(state, "ALOFT_PLAN", p, 1'500'000));
  const nlohmann::json s = state.state(1'500'000);
  EXPECT_EQ(s["plan"]["chosen"]["kind"], "fly");
  EXPECT_EQ(s["plan"]["chosen"]["node"], 1);
  EXPECT_EQ(s["plan"]["edges"][0]["path"][1][1], 40.0);
  EXPECT_EQ(s["plan"]["depth_reached"], 3);
  EXPECT_EQ(s["plan"]["growth_stop"], "budget");
  EXPECT_EQ(s["plan"]["kept"], true);
  EXPECT_EQ(s["health"]["plans"], 2);
  EXPECT_DOUBLE_EQ(s["health"]["plans_per_s"].get<double>(), 2.0);  // two plans 0.5 s apart
}

TEST(ViewState, AStatusCarriesTheFailsafeAndTheThreads) {
  ViewState state{ChannelNames{}};
  status_t s{};
  s.failsafe_code = status_t::FAILSAFE_VEHICLE_STALE;
  s.failsafe_state = "vehicle state stale";
  thread_status_t estimator;
  estimator.name = "estimator";
  estimator.rate_hz = 10.0;
  estimator.jitter_p99_ms = 0.4;
  s.threads = {estimator};
  s.num_threads = 1;
  ASSERT_TRUE(apply(state, "ALOFT_STATUS", s, 1));
  const nlohmann::json j = state.state(1);
  EXPECT_EQ(j["status"]["failsafe_code"], status_t::FAILSAFE_VEHICLE_STALE);
  EXPECT_EQ(j["status"]["failsafe"], "vehicle state stale");
  EXPECT_EQ(j["status"]["threads"][0]["name"], "estimator");
}

TEST(ViewState, RenamedChannelsAreTheOnesListenedTo) {
  ChannelNames names;
  names.vehicle_state = "UAV2_STATE";
  ViewState state{names};
  EXPECT_FALSE(apply(state, "ALOFT_VEHICLE_STATE", vehicle_at(1.0, 1.0, 1.0), 1));
  EXPECT_TRUE(apply(state, "UAV2_STATE", vehicle_at(1.0, 1.0, 1.0), 1));
}

// Mutated and truncated copies of valid messages (a fixed seed): each is refused or shown, never
// a crash, and what is refused is counted. Under AddressSanitizer (tools/aloft test --asan) this
// also checks that no decode reads or writes out of bounds.
TEST(ViewState, MutatedMessagesAreRefusedOrShownNeverACrash) {
  ViewState state{ChannelNames{}};
  plan_t plan{};
  plan.num_nodes = 1;
  plan.node_x_m = {1.0};
  plan.node_y_m = {2.0};
  const std::vector<std::pair<std::string, std::vector<std::uint8_t>>> originals{
      {"ALOFT_MISSION", encoded(small_mission("m"))},
      {"ALOFT_VEHICLE_STATE", encoded(vehicle_at(1.0, 2.0, 3.0))},
      {"ALOFT_PLAN", encoded(plan)},
      {"ALOFT_SCORE", encoded(score_t{})},
  };
  Rng rng(20261217);
  std::uint64_t refused = 0, truncated = 0, truncated_refused = 0;
  for (int round = 0; round < 4000; ++round) {
    const auto& [channel, original] = originals[rng.below(originals.size())];
    std::vector<std::uint8_t> bytes = original;
    const std::uint64_t flips = 1 + rng.below(8);
    for (std::uint64_t f = 0; f < flips; ++f) {
      bytes[rng.below(bytes.size())] = static_cast<std::uint8_t>(rng.below(256));
    }
    const bool cut = rng.below(4) == 0;
    if (cut) bytes.resize(rng.below(bytes.size()));
    const bool shown = state.apply(channel, bytes.data(), bytes.size(), round);
    refused += shown ? 0 : 1;
    truncated += cut ? 1 : 0;
    truncated_refused += cut && !shown ? 1 : 0;
  }
  EXPECT_EQ(truncated_refused, truncated);  // a message cut short never decodes
  EXPECT_GT(refused, truncated);            // and flips in fingerprints and counts break others
  EXPECT_EQ(state.state(4000)["health"]["invalid_messages"].get<std::uint64_t>(), refused);
  EXPECT_NO_THROW(static_cast<void>(state.state(4000).dump()));
}

}  // namespace
}  // namespace aloft::view
