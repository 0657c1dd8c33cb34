// Size budgets and the count walk of ALOFT_MISSION (daemon/bridge/message_budget.*): each budget
// is exactly the encoded size of the largest message the count limits let through, the walk reads
// every shipped mission to its last byte, and a count over its limit is named before anything is
// decoded.
#include "bridge/message_budget.hpp"

#include "aloft/core/random.hpp"
#include "bridge/sim_messages.hpp"

#include "support/lcm_wire.hpp"
#include "support/shipped_scenario.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

using test::bytes_of;

const std::string kLongest(kMaxNameLength, 'n');

TEST(MessageBudget, TheWalkReadsEveryShippedMissionToItsEnd) {
  for (const char* name :
       {"default", "crossroads", "harbour", "large-industrial", "large-port", "large-town"}) {
    const std::vector<std::uint8_t> bytes =
        bytes_of(to_message(test::shipped_scenario(name).mission, 7));
    EXPECT_EQ(check_mission_counts(bytes.data(), bytes.size()).problem, "") << name;
    EXPECT_LE(bytes.size(), kMissionBudget_bytes) << name;
  }
}

// Every array at its limit, every name at its longest: the message the budget is made for.
mission_t largest_mission() {
  mission_t m{};
  m.name = kLongest;
  const int vertices_each = kMaxVertices / kMaxObstacles;
  int vertices_left = kMaxVertices;
  for (int i = 0; i < kMaxObstacles; ++i) {
    obstacle_t o{};
    o.num_vertices = i + 1 == kMaxObstacles ? vertices_left : vertices_each;
    vertices_left -= o.num_vertices;
    o.x_m.assign(static_cast<std::size_t>(o.num_vertices), 1.0);
    o.y_m = o.x_m;
    m.obstacles.push_back(std::move(o));
  }
  m.num_obstacles = kMaxObstacles;
  m.finish_areas.assign(kMaxFinishAreas, finish_area_t{});
  m.num_finish_areas = kMaxFinishAreas;
  m.roads.node_names.assign(kMaxRoadNodes, kLongest);
  m.roads.node_x_m.assign(kMaxRoadNodes, 0.0);
  m.roads.node_y_m.assign(kMaxRoadNodes, 0.0);
  m.roads.num_nodes = kMaxRoadNodes;
  m.roads.links.assign(kMaxRoadLinks, road_link_t{});
  m.roads.num_links = kMaxRoadLinks;
  agent_spec_t agent{};
  agent.id = kLongest;
  m.agents.assign(kMaxAgents, agent);
  m.num_agents = kMaxAgents;
  return m;
}

TEST(MessageBudget, EachBudgetIsTheLargestMessageTheLimitsLetThrough) {
  const mission_t mission = largest_mission();
  const std::vector<std::uint8_t> bytes = bytes_of(mission);
  EXPECT_EQ(bytes.size(), kMissionBudget_bytes);
  EXPECT_EQ(check_mission_counts(bytes.data(), bytes.size()).problem, "");

  EXPECT_EQ(static_cast<std::size_t>(vehicle_state_t{}.getEncodedSize()),
            kVehicleStateBudget_bytes);
  detections_t detections{};
  detections.detections.assign(kMaxAgents, detection_t{kLongest, 0.0, 0.0});
  detections.num_detections = kMaxAgents;
  EXPECT_EQ(static_cast<std::size_t>(detections.getEncodedSize()), kDetectionsBudget_bytes);
  classification_t classification{};
  classification.target_id = kLongest;
  EXPECT_EQ(static_cast<std::size_t>(classification.getEncodedSize()), kClassificationBudget_bytes);
  command_t command{};
  command.waypoints.assign(kMaxWaypoints, waypoint_t{});
  command.num_waypoints = kMaxWaypoints;
  command.target_id = kLongest;
  EXPECT_EQ(static_cast<std::size_t>(command.getEncodedSize()), kCommandBudget_bytes);
}

TEST(MessageBudget, ACountOverItsLimitIsNamedBeforeDecoding) {
  const Mission base = test::shipped_scenario("default").mission;
  {
    mission_t m = to_message(base, 1);
    m.obstacles.resize(static_cast<std::size_t>(kMaxObstacles) + 1);
    for (obstacle_t& o : m.obstacles) o.num_vertices = 0;
    m.num_obstacles = kMaxObstacles + 1;
    const std::vector<std::uint8_t> bytes = bytes_of(m);
    EXPECT_TRUE(check_mission_counts(bytes.data(), bytes.size()).over_limit);
    EXPECT_EQ(check_mission_counts(bytes.data(), bytes.size()).problem,
              "obstacles: count " + std::to_string(kMaxObstacles + 1) + " outside 0.." +
                  std::to_string(kMaxObstacles));
  }
  {
    // Few obstacles, too many vertices in all: each polygon within its own limit.
    mission_t m = to_message(base, 1);
    m.obstacles.assign(kMaxVertices / kMaxPolygonVertices + 1, obstacle_t{});
    for (obstacle_t& o : m.obstacles) {
      o.num_vertices = kMaxPolygonVertices;
      o.x_m.assign(kMaxPolygonVertices, 0.0);
      o.y_m = o.x_m;
    }
    m.num_obstacles = static_cast<std::int32_t>(m.obstacles.size());
    const std::vector<std::uint8_t> bytes = bytes_of(m);
    EXPECT_EQ(check_mission_counts(bytes.data(), bytes.size()).problem,
              "obstacles: more than " + std::to_string(kMaxVertices) + " vertices in all");
  }
  {
    mission_t m = to_message(base, 1);
    m.roads.node_names.assign(kMaxRoadNodes + 1, "n");
    m.roads.node_x_m.assign(kMaxRoadNodes + 1, 0.0);
    m.roads.node_y_m = m.roads.node_x_m;
    m.roads.num_nodes = kMaxRoadNodes + 1;
    const std::vector<std::uint8_t> bytes = bytes_of(m);
    EXPECT_NE(check_mission_counts(bytes.data(), bytes.size()).problem.find("roads.nodes: count"),
              std::string::npos);
  }
  {
    mission_t m = to_message(base, 1);
    m.agents.front().id = kLongest + "x";
    const std::vector<std::uint8_t> bytes = bytes_of(m);
    EXPECT_EQ(check_mission_counts(bytes.data(), bytes.size()).problem,
              "agents[0].id: a string of " + std::to_string(kMaxNameLength + 2) + " bytes");
  }
  // Cut short, or with bytes after its end.
  std::vector<std::uint8_t> bytes = bytes_of(to_message(base, 1));
  EXPECT_NE(check_mission_counts(bytes.data(), bytes.size() - 1).problem.find("ends early"),
            std::string::npos);
  EXPECT_FALSE(check_mission_counts(bytes.data(), bytes.size() - 1).over_limit);
  bytes.push_back(0);
  EXPECT_NE(check_mission_counts(bytes.data(), bytes.size()).problem.find("runs on"),
            std::string::npos);
  EXPECT_NE(check_mission_counts(bytes.data(), 3).problem.find("ends early"), std::string::npos);
}

TEST(MessageBudget, OverBudgetNamesTheSizeAndTheBudget) {
  EXPECT_EQ(over_budget(10, 10), "");
  EXPECT_EQ(over_budget(11, 10), "11 bytes, over its budget of 10 bytes");
}

// The walk reads hostile bytes before the decoder does: on mutated encodings it must agree with
// the decoder wherever the decoder takes the message whole (ASan checks that it reads nothing past
// the buffer).
TEST(MessageBudget, TheWalkAgreesWithTheDecoderOnMutatedMissions) {
  const std::vector<std::uint8_t> valid =
      bytes_of(to_message(test::shipped_scenario("crossroads").mission, 7));
  Rng rng(15);
  int decoded_whole = 0;
  for (int k = 0; k < 3000; ++k) {
    std::vector<std::uint8_t> bytes = valid;
    const int flips = 1 + static_cast<int>(rng.uniform() * 4);
    for (int f = 0; f < flips; ++f) {
      // Past the fingerprint, which the decoder checks first: otherwise nothing would decode.
      const double span = static_cast<double>(bytes.size() - 8);
      const auto at = 8 + static_cast<std::size_t>(rng.uniform() * span);
      bytes[at] = static_cast<std::uint8_t>(rng.uniform() * 256);
    }
    if (k % 5 == 0) bytes.resize(static_cast<std::size_t>(rng.uniform() * bytes.size()));
    const CountCheck check = check_mission_counts(bytes.data(), bytes.size());
    if (bus::decode<mission_t>(bytes)) {
      ++decoded_whole;
      // Whole and within the bounds, or a count or name over them: never "malformed".
      EXPECT_TRUE(check.problem.empty() || check.over_limit) << k << ": " << check.problem;
    }
  }
  EXPECT_GT(decoded_whole, 1000);
}

}  // namespace
}  // namespace aloft::bridge
