#include "bridge/mission_message.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <cmath>
#include <exception>
#include <new>
#include <utility>

namespace aloft::bridge {
namespace {

// The core's enumerations are numbered as the message's constants (lcmtypes/README.md).
static_assert(agent_spec_t::KIND_DANGER == static_cast<int>(AgentKind::danger));
static_assert(agent_spec_t::KIND_TARGET == static_cast<int>(AgentKind::target));
static_assert(agent_spec_t::MOTION_FREE == static_cast<int>(MotionKind::free));
static_assert(agent_spec_t::MOTION_ROAD == static_cast<int>(MotionKind::road));

std::string indexed(const char* base, std::size_t index) {
  return std::string(base) + "[" + std::to_string(index) + "]";
}

// Collects the structural problems of a message, the ones a Mission cannot even hold.
class Structure {
 public:
  // A count that must lie in [0, limit] and match its array's length.
  template <typename Array>
  bool count(const std::string& path, std::int32_t n, const Array& array, int limit) {
    if (n < 0 || n > limit) {
      fail(path, "count " + std::to_string(n) + " outside 0.." + std::to_string(limit));
      return false;
    }
    if (static_cast<std::size_t>(n) != array.size()) {
      fail(path,
           "count " + std::to_string(n) + " but " + std::to_string(array.size()) + " entries");
      return false;
    }
    return true;
  }

  bool name(const std::string& path, const std::string& text) {
    if (text.size() <= kMaxNameLength) return true;
    fail(path, "longer than " + std::to_string(kMaxNameLength) + " characters");
    return false;
  }

  void fail(const std::string& path, const std::string& reason) {
    errors.push_back(path + ": " + reason);
  }

  std::vector<std::string> errors;
};

Vec2 point(double x, double y) { return Vec2(x, y); }

std::optional<RoadNetwork> decode_roads(const road_network_t& roads, Structure& check) {
  const bool nodes_ok =
      check.count("roads.nodes", roads.num_nodes, roads.node_names, kMaxRoadNodes) &&
      check.count("roads.nodes", roads.num_nodes, roads.node_x_m, kMaxRoadNodes) &&
      check.count("roads.nodes", roads.num_nodes, roads.node_y_m, kMaxRoadNodes);
  const bool links_ok = check.count("roads.links", roads.num_links, roads.links, kMaxRoadLinks);
  if (!nodes_ok || !links_ok) return std::nullopt;
  std::vector<Vec2> positions;
  positions.reserve(roads.node_x_m.size());
  for (std::size_t i = 0; i < roads.node_x_m.size(); ++i) {
    if (!check.name(indexed("roads.nodes", i), roads.node_names[i])) return std::nullopt;
    positions.push_back(point(roads.node_x_m[i], roads.node_y_m[i]));
  }
  std::vector<std::pair<int, int>> links;
  links.reserve(roads.links.size());
  for (const road_link_t& link : roads.links) links.emplace_back(link.from_node, link.to_node);
  try {
    return RoadNetwork(roads.node_names, std::move(positions), std::move(links));
  } catch (const std::bad_alloc&) {
    throw;  // not the message's fault: the caller drops it as a failure to file
  } catch (const std::exception& error) {
    check.fail("roads.links", error.what());
    return std::nullopt;
  }
}

std::optional<AgentSpec> decode_agent(const agent_spec_t& in, std::size_t i, Structure& check) {
  const std::string path = indexed("agents", i);
  if (!check.name(path + ".id", in.id)) return std::nullopt;
  if (in.kind != agent_spec_t::KIND_DANGER && in.kind != agent_spec_t::KIND_TARGET) {
    check.fail(path + ".kind", "unknown kind " + std::to_string(in.kind));
    return std::nullopt;
  }
  if (in.motion != agent_spec_t::MOTION_FREE && in.motion != agent_spec_t::MOTION_ROAD) {
    check.fail(path + ".motion", "unknown motion " + std::to_string(in.motion));
    return std::nullopt;
  }
  AgentSpec agent;
  agent.id = in.id;
  agent.kind = static_cast<AgentKind>(in.kind);
  agent.motion = static_cast<MotionKind>(in.motion);
  agent.max_speed_mps = in.max_speed_mps;
  agent.accel_sigma = in.accel_sigma_mps2;
  agent.c_max_per_s = in.c_max_per_s;
  agent.cost_radius_m = in.cost_radius_m;
  agent.reward = in.reward;
  agent.classification_radius_m = in.classification_radius_m;
  agent.lambda_max_per_s = in.lambda_max_per_s;
  agent.prior.mean = point(in.prior_mean_x_m, in.prior_mean_y_m);
  agent.prior.sigma_m = in.prior_sigma_m;
  return agent;
}

}  // namespace

mission_t to_message(const Mission& mission, std::int64_t utime) {
  mission_t out;
  out.utime = utime;
  out.format_version = kScenarioFormatVersion;
  out.name = mission.name;
  out.duration_s = mission.duration_s;
  out.bounds_min_x_m = mission.bounds.min.x();
  out.bounds_min_y_m = mission.bounds.min.y();
  out.bounds_max_x_m = mission.bounds.max.x();
  out.bounds_max_y_m = mission.bounds.max.y();
  out.vehicle.start_x_m = mission.vehicle.start.x();
  out.vehicle.start_y_m = mission.vehicle.start.y();
  out.vehicle.speed_mps = mission.vehicle.speed_mps;
  out.vehicle.camera_range_m = mission.vehicle.camera_range_m;
  out.vehicle.camera_fov_rad = mission.vehicle.camera_fov_rad;
  out.time_cost_per_s = mission.time_cost_per_s;
  out.sensor.rate_hz = mission.sensor.rate_hz;
  out.sensor.p_max = mission.sensor.p_max;
  out.sensor.alpha_per_m = mission.sensor.alpha_per_m;
  out.sensor.epsilon = mission.sensor.epsilon;
  out.sensor.beta = mission.sensor.beta;
  out.sensor.gamma = mission.sensor.gamma;
  for (const Obstacle& obstacle : mission.obstacles) {
    obstacle_t o;
    for (const Vec2& v : obstacle.polygon.vertices()) {
      o.x_m.push_back(v.x());
      o.y_m.push_back(v.y());
    }
    o.num_vertices = static_cast<std::int32_t>(o.x_m.size());
    o.no_fly = obstacle.no_fly;
    o.blocks_sight = obstacle.blocks_sight;
    out.obstacles.push_back(std::move(o));
  }
  out.num_obstacles = static_cast<std::int32_t>(out.obstacles.size());
  for (const FinishArea& area : mission.finish_areas) {
    out.finish_areas.push_back(
        {area.area.min.x(), area.area.min.y(), area.area.max.x(), area.area.max.y(), area.reward});
  }
  out.num_finish_areas = static_cast<std::int32_t>(out.finish_areas.size());
  const RoadNetwork& roads = mission.roads;
  for (std::size_t i = 0; i < roads.node_count(); ++i) {
    out.roads.node_names.push_back(roads.node_name(static_cast<int>(i)));
    out.roads.node_x_m.push_back(roads.node_position(static_cast<int>(i)).x());
    out.roads.node_y_m.push_back(roads.node_position(static_cast<int>(i)).y());
  }
  out.roads.num_nodes = static_cast<std::int32_t>(roads.node_count());
  for (const RoadLink& link : roads.links()) out.roads.links.push_back({link.from, link.to});
  out.roads.num_links = static_cast<std::int32_t>(out.roads.links.size());
  for (const AgentSpec& agent : mission.agents) {
    agent_spec_t a;
    a.id = agent.id;
    a.kind = static_cast<std::int8_t>(agent.kind);
    a.motion = static_cast<std::int8_t>(agent.motion);
    a.max_speed_mps = agent.max_speed_mps;
    a.accel_sigma_mps2 = agent.accel_sigma;
    a.c_max_per_s = agent.c_max_per_s;
    a.cost_radius_m = agent.cost_radius_m;
    a.reward = agent.reward;
    a.classification_radius_m = agent.classification_radius_m;
    a.lambda_max_per_s = agent.lambda_max_per_s;
    a.prior_mean_x_m = agent.prior.mean.x();
    a.prior_mean_y_m = agent.prior.mean.y();
    a.prior_sigma_m = agent.prior.sigma_m;
    out.agents.push_back(std::move(a));
  }
  out.num_agents = static_cast<std::int32_t>(out.agents.size());
  return out;
}

MissionDecodeResult from_message(const mission_t& message) {
  MissionDecodeResult result;
  Structure check;
  if (message.format_version != kScenarioFormatVersion) {
    check.fail("aloft_scenario", "format version " + std::to_string(message.format_version) +
                                     ", this aloftd reads " +
                                     std::to_string(kScenarioFormatVersion));
  }
  check.name("name", message.name);
  Mission mission;
  mission.name = message.name;
  mission.duration_s = message.duration_s;
  mission.bounds = Box{point(message.bounds_min_x_m, message.bounds_min_y_m),
                       point(message.bounds_max_x_m, message.bounds_max_y_m)};
  mission.vehicle.start = point(message.vehicle.start_x_m, message.vehicle.start_y_m);
  mission.vehicle.speed_mps = message.vehicle.speed_mps;
  mission.vehicle.camera_range_m = message.vehicle.camera_range_m;
  mission.vehicle.camera_fov_rad = message.vehicle.camera_fov_rad;
  mission.time_cost_per_s = message.time_cost_per_s;
  mission.sensor = {message.sensor.rate_hz, message.sensor.p_max, message.sensor.alpha_per_m,
                    message.sensor.epsilon, message.sensor.beta,  message.sensor.gamma};
  if (check.count("obstacles", message.num_obstacles, message.obstacles, kMaxObstacles)) {
    std::size_t vertices_in_all = 0;
    for (const obstacle_t& o : message.obstacles) vertices_in_all += o.x_m.size();
    if (vertices_in_all > static_cast<std::size_t>(kMaxVertices)) {
      check.fail("obstacles", std::to_string(vertices_in_all) + " vertices in all, more than " +
                                  std::to_string(kMaxVertices));
    }
    for (std::size_t i = 0; i < message.obstacles.size(); ++i) {
      const obstacle_t& o = message.obstacles[i];
      const std::string path = indexed("obstacles", i) + ".polygon";
      if (!check.count(path, o.num_vertices, o.x_m, kMaxPolygonVertices) ||
          !check.count(path, o.num_vertices, o.y_m, kMaxPolygonVertices)) {
        continue;
      }
      std::vector<Vec2> vertices;
      vertices.reserve(o.x_m.size());
      for (std::size_t k = 0; k < o.x_m.size(); ++k) vertices.push_back(point(o.x_m[k], o.y_m[k]));
      mission.obstacles.push_back(
          {Polygon(std::move(vertices)), o.no_fly != 0, o.blocks_sight != 0});
    }
  }
  if (check.count("finish_areas", message.num_finish_areas, message.finish_areas,
                  kMaxFinishAreas)) {
    for (const finish_area_t& a : message.finish_areas) {
      mission.finish_areas.push_back(
          {Box{point(a.min_x_m, a.min_y_m), point(a.max_x_m, a.max_y_m)}, a.reward});
    }
  }
  if (std::optional<RoadNetwork> roads = decode_roads(message.roads, check)) {
    mission.roads = std::move(*roads);
  }
  if (check.count("agents", message.num_agents, message.agents, kMaxAgents)) {
    for (std::size_t i = 0; i < message.agents.size(); ++i) {
      if (std::optional<AgentSpec> agent = decode_agent(message.agents[i], i, check)) {
        mission.agents.push_back(std::move(*agent));
      }
    }
  }
  result.errors = std::move(check.errors);
  // What the structure let through is checked as a scenario's mission would be; a structural
  // problem already dooms the message, and its half-built mission would only echo it.
  if (result.errors.empty()) {
    for (const ScenarioError& error : validate_mission(mission)) {
      result.errors.push_back(error.key_path.empty() ? error.reason
                                                     : error.key_path + ": " + error.reason);
    }
  }
  if (result.errors.empty()) result.mission = std::move(mission);
  return result;
}

}  // namespace aloft::bridge
