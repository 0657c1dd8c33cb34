#include "aloft/world/limits.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace aloft::limits {
namespace {

// A star about `centre`: vertices alternately at radius_m and radius_m / 10, counter-clockwise.
// Star-shaped about its centre, so simple; every outer vertex is a sharp convex corner, which
// the roadmap rounds with up to 8 nodes (path_planner.hpp), so this is the shape with the most
// roadmap nodes for its vertices.
Polygon star_polygon(const Vec2& centre, double radius_m, std::size_t vertices) {
  std::vector<Vec2> points;
  points.reserve(vertices);
  for (std::size_t k = 0; k < vertices; ++k) {
    const double angle =
        2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(vertices);
    const double r = k % 2 == 0 ? radius_m : radius_m / 10.0;
    points.emplace_back(centre.x() + r * std::cos(angle), centre.y() + r * std::sin(angle));
  }
  return Polygon(std::move(points));
}

}  // namespace

Mission largest_valid_mission() {
  constexpr double kSize_m = kMaxWorldSpan_m / 10.0;
  Mission mission;
  mission.name = std::string(kMaxNameLength, 'L');
  mission.duration_s = kMaxDuration_s;
  mission.bounds = Box{{0.0, 0.0}, {kSize_m, kSize_m}};
  mission.vehicle.start = Vec2(10.0, 10.0);

  // Obstacles on a grid of cells, 8 a row: the first has the most vertices a polygon may have, the
  // others share what is left of the total, so both vertex bounds are reached.
  constexpr std::size_t kColumns = 8;
  const std::size_t rows = (kMaxObstacles + kColumns - 1) / kColumns;
  const double cell_x_m = kSize_m / kColumns;
  const double cell_y_m = kSize_m / static_cast<double>(rows);
  const std::size_t others = kMaxObstacles - 1;
  const std::size_t shared = kMaxTotalVertices - kMaxPolygonVertices;
  for (std::size_t i = 0; i < kMaxObstacles; ++i) {
    const Vec2 centre((static_cast<double>(i % kColumns) + 0.5) * cell_x_m,
                      (static_cast<double>(i / kColumns) + 0.5) * cell_y_m);
    const std::size_t vertices =
        i == 0 ? kMaxPolygonVertices : shared / others + (i - 1 < shared % others ? 1 : 0);
    mission.obstacles.push_back({star_polygon(centre, i == 0 ? 150.0 : 40.0, vertices)});
  }

  // Finish areas in a row along the top edge, clear of the obstacles.
  for (std::size_t i = 0; i < kMaxFinishAreas; ++i) {
    const double x = (static_cast<double>(i) + 0.25) * kSize_m / kMaxFinishAreas;
    mission.finish_areas.push_back({Box{{x, kSize_m - 30.0}, {x + 20.0, kSize_m - 10.0}}, 100.0});
  }

  // Roads: a grid of nodes joined to their right and upper neighbours, then diagonals until the
  // link bound is reached.
  constexpr std::size_t kRoadColumns = 40;
  const std::size_t road_rows = kMaxRoadNodes / kRoadColumns;
  std::vector<std::string> names;
  std::vector<Vec2> positions;
  for (std::size_t n = 0; n < kMaxRoadNodes; ++n) {
    // Appended rather than "n" + to_string(n): GCC 12 warns falsely on that (-Wrestrict, PR105651).
    names.push_back(std::string("n").append(std::to_string(n)));
    positions.emplace_back((static_cast<double>(n % kRoadColumns) + 0.5) * kSize_m / kRoadColumns,
                           (static_cast<double>(n / kRoadColumns) + 0.5) * kSize_m /
                               static_cast<double>(road_rows + 1));
  }
  std::vector<std::pair<int, int>> links;
  const auto node = [](std::size_t column, std::size_t row) {
    return static_cast<int>(row * kRoadColumns + column);
  };
  for (std::size_t row = 0; row < road_rows; ++row) {
    for (std::size_t column = 0; column < kRoadColumns; ++column) {
      if (column + 1 < kRoadColumns) links.emplace_back(node(column, row), node(column + 1, row));
      if (row + 1 < road_rows) links.emplace_back(node(column, row), node(column, row + 1));
    }
  }
  for (std::size_t row = 0; row + 1 < road_rows && links.size() < kMaxRoadLinks; ++row) {
    for (std::size_t column = 0; column + 1 < kRoadColumns && links.size() < kMaxRoadLinks;
         ++column)
      links.emplace_back(node(column, row), node(column + 1, row + 1));
  }
  mission.roads = RoadNetwork(std::move(names), std::move(positions), std::move(links));

  // Agents: dangers and targets in turn, every other pair on the roads, spread across the world.
  for (std::size_t i = 0; i < kMaxAgents; ++i) {
    AgentSpec agent;
    agent.id = "agent" + std::to_string(i);
    agent.kind = i % 2 == 0 ? AgentKind::danger : AgentKind::target;
    agent.motion = i % 4 < 2 ? MotionKind::free : MotionKind::road;
    if (agent.kind == AgentKind::target) agent.max_speed_mps = 2.0;
    agent.prior.mean = Vec2((static_cast<double>(i) + 0.5) * kSize_m / kMaxAgents, kSize_m / 2.0);
    agent.prior.sigma_m = 50.0;
    mission.agents.push_back(std::move(agent));
  }
  return mission;
}

}  // namespace aloft::limits
