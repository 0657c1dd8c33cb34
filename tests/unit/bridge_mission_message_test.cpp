// ALOFT_MISSION's encoding and checked decoding (daemon/bridge/mission_message.*): every shipped
// scenario's mission survives the round trip through the wire format field for field, and each
// kind of bad message is refused with the key path of what is wrong.
#include "bridge/mission_message.hpp"

#include "aloft/world/random_world.hpp"
#include "aloft/world/scenario_loader.hpp"

#include "support/lcm_wire.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;
using test::over_the_wire;

void expect_same_mission(const Mission& a, const Mission& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.bounds.min, b.bounds.min);
  EXPECT_EQ(a.bounds.max, b.bounds.max);
  EXPECT_EQ(a.vehicle.start, b.vehicle.start);
  EXPECT_EQ(a.vehicle.speed_mps, b.vehicle.speed_mps);
  EXPECT_EQ(a.vehicle.camera_range_m, b.vehicle.camera_range_m);
  EXPECT_EQ(a.vehicle.camera_fov_rad, b.vehicle.camera_fov_rad);
  EXPECT_EQ(a.time_cost_per_s, b.time_cost_per_s);
  EXPECT_EQ(a.sensor.rate_hz, b.sensor.rate_hz);
  EXPECT_EQ(a.sensor.p_max, b.sensor.p_max);
  EXPECT_EQ(a.sensor.alpha_per_m, b.sensor.alpha_per_m);
  EXPECT_EQ(a.sensor.epsilon, b.sensor.epsilon);
  EXPECT_EQ(a.sensor.beta, b.sensor.beta);
  EXPECT_EQ(a.sensor.gamma, b.sensor.gamma);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    EXPECT_EQ(a.obstacles[i].polygon.vertices(), b.obstacles[i].polygon.vertices()) << i;
    EXPECT_EQ(a.obstacles[i].no_fly, b.obstacles[i].no_fly) << i;
    EXPECT_EQ(a.obstacles[i].blocks_sight, b.obstacles[i].blocks_sight) << i;
  }
  ASSERT_EQ(a.finish_areas.size(), b.finish_areas.size());
  for (std::size_t i = 0; i < a.finish_areas.size(); ++i) {
    EXPECT_EQ(a.finish_areas[i].area.min, b.finish_areas[i].area.min) << i;
    EXPECT_EQ(a.finish_areas[i].area.max, b.finish_areas[i].area.max) << i;
    EXPECT_EQ(a.finish_areas[i].reward, b.finish_areas[i].reward) << i;
  }
  ASSERT_EQ(a.roads.node_count(), b.roads.node_count());
  for (int i = 0; i < static_cast<int>(a.roads.node_count()); ++i) {
    EXPECT_EQ(a.roads.node_name(i), b.roads.node_name(i));
    EXPECT_EQ(a.roads.node_position(i), b.roads.node_position(i));
  }
  ASSERT_EQ(a.roads.link_count(), b.roads.link_count());
  for (std::size_t i = 0; i < a.roads.link_count(); ++i) {
    EXPECT_EQ(a.roads.links()[i].from, b.roads.links()[i].from);
    EXPECT_EQ(a.roads.links()[i].to, b.roads.links()[i].to);
    EXPECT_EQ(a.roads.links()[i].length_m, b.roads.links()[i].length_m);
  }
  ASSERT_EQ(a.agents.size(), b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    const AgentSpec& x = a.agents[i];
    const AgentSpec& y = b.agents[i];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.kind, y.kind);
    EXPECT_EQ(x.motion, y.motion);
    EXPECT_EQ(x.max_speed_mps, y.max_speed_mps);
    EXPECT_EQ(x.accel_sigma, y.accel_sigma);
    EXPECT_EQ(x.c_max_per_s, y.c_max_per_s);
    EXPECT_EQ(x.cost_radius_m, y.cost_radius_m);
    EXPECT_EQ(x.reward, y.reward);
    EXPECT_EQ(x.classification_radius_m, y.classification_radius_m);
    EXPECT_EQ(x.lambda_max_per_s, y.lambda_max_per_s);
    EXPECT_EQ(x.prior.mean, y.prior.mean);
    EXPECT_EQ(x.prior.sigma_m, y.prior.sigma_m);
  }
}

bool has_error(const MissionDecodeResult& result, const std::string& start) {
  return std::any_of(result.errors.begin(), result.errors.end(),
                     [&](const std::string& e) { return e.rfind(start, 0) == 0; });
}

std::string all(const MissionDecodeResult& result) {
  std::string text;
  for (const std::string& e : result.errors) text += e + "\n";
  return text;
}

TEST(BridgeMissionMessage, EveryShippedScenarioAndARandomWorldSurviveTheRoundTrip) {
  std::vector<Mission> missions;
  for (const char* name : {"crossroads", "default", "harbour"}) {
    const ScenarioLoadResult loaded =
        load_scenario_file(std::string(ALOFT_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
    ASSERT_TRUE(loaded.scenario) << name;
    missions.push_back(loaded.scenario->mission);
  }
  missions.push_back(make_random_world(17).mission);
  for (const Mission& mission : missions) {
    const mission_t message = to_message(mission, 123456);
    EXPECT_EQ(message.utime, 123456);
    EXPECT_EQ(message.format_version, kScenarioFormatVersion);
    const MissionDecodeResult back = from_message(over_the_wire(message));
    ASSERT_TRUE(back.mission) << mission.name << ":\n" << all(back);
    expect_same_mission(mission, *back.mission);
  }
}

mission_t valid_message() { return to_message(make_random_world(3).mission, 1); }

TEST(BridgeMissionMessage, RefusesWhatTheMissionCannotHoldWithItsPath) {
  mission_t m = valid_message();
  m.format_version = 2;
  EXPECT_TRUE(has_error(from_message(m), "aloft_scenario: format version 2"));

  m = valid_message();
  m.num_obstacles = 1 << 30;  // a corrupted count: refused before anything is allocated
  EXPECT_TRUE(has_error(from_message(m),
                        "obstacles: count 1073741824 outside 0.." + std::to_string(kMaxObstacles)));

  m = valid_message();
  ASSERT_FALSE(m.obstacles.empty());
  m.obstacles[0].num_vertices += 1;  // a hand-built message whose count and array disagree
  EXPECT_TRUE(has_error(from_message(m), "obstacles[0].polygon: count"));

  m = valid_message();
  ASSERT_FALSE(m.agents.empty());
  m.agents[0].kind = 7;
  m.agents[1 % m.agents.size()].motion = -1;
  const MissionDecodeResult bad_enums = from_message(m);
  EXPECT_TRUE(has_error(bad_enums, "agents[0].kind: unknown kind 7")) << all(bad_enums);
  EXPECT_FALSE(bad_enums.mission);

  m = valid_message();
  m.name = std::string(300, 'x');
  EXPECT_TRUE(has_error(from_message(m), "name: longer than 256 characters"));

  m = valid_message();
  m.roads.num_nodes = 2;
  m.roads.node_names = {"a", "b"};
  m.roads.node_x_m = {0, 10};
  m.roads.node_y_m = {0, 0};
  m.roads.links = {{0, 5}};
  m.roads.num_links = 1;
  EXPECT_TRUE(
      has_error(from_message(m), "roads.links: RoadNetwork: link 0 joins node 0 to node 5"));
}

TEST(BridgeMissionMessage, RefusesAWellFormedButInvalidMissionAsTheScenarioCheckWould) {
  mission_t m = valid_message();
  m.duration_s = std::numeric_limits<double>::quiet_NaN();
  m.sensor.gamma = 0.01;  // below beta
  ASSERT_GE(m.agents.size(), 2u);
  m.agents[1].id = m.agents[0].id;
  m.agents[0].prior_mean_x_m = 1e9;  // far outside the world
  const MissionDecodeResult result = from_message(m);
  EXPECT_FALSE(result.mission);
  EXPECT_TRUE(has_error(result, "duration_s: ")) << all(result);
  EXPECT_TRUE(has_error(result, "sensor.gamma: ")) << all(result);
  EXPECT_TRUE(has_error(result, "agents[1].id: duplicate agent id")) << all(result);
  EXPECT_TRUE(has_error(result, "agents[0].prior.mean: ")) << all(result);
}

TEST(BridgeMissionMessage, GarbageBytesDoNotDecode) {
  const mission_t message = valid_message();
  std::vector<std::uint8_t> bytes = bus::encode(message);
  // Truncated, and with a wrong fingerprint: the codec refuses both and says which.
  const bus::DecodeResult<mission_t> half = bus::decode<mission_t>(bytes.data(), bytes.size() / 2);
  EXPECT_FALSE(half);
  EXPECT_EQ(half.problem.kind, bus::DecodeProblem::Kind::malformed) << half.reason();
  bytes[0] ^= 0xFF;
  const bus::DecodeResult<mission_t> other = bus::decode<mission_t>(bytes);
  EXPECT_FALSE(other);
  EXPECT_EQ(other.problem.kind, bus::DecodeProblem::Kind::wrong_fingerprint) << other.reason();
}

}  // namespace
}  // namespace aloft::bridge
