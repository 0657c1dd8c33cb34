#include "attacks.hpp"

#include <algorithm>
#include <cmath>

namespace aloft::attack {

const std::vector<std::string>& attack_names() {
  static const std::vector<std::string> names = {
      "finished-state",  "command-flood", "spoof-classification",
      "mission-churn",   "big-mission",   "many-obstacles",
      "largest-mission", "replay",        "garbage"};
  return names;
}

std::optional<Attack> attack_from_name(const std::string& name) {
  const auto& names = attack_names();
  const auto found = std::find(names.begin(), names.end(), name);
  if (found == names.end()) return std::nullopt;
  return static_cast<Attack>(found - names.begin());
}

vehicle_state_t finished_at_start(const vehicle_state_t& latest, std::int64_t utime) {
  vehicle_state_t state = latest;
  state.utime = utime;
  state.sim_time_s = 0.0;
  state.mode = vehicle_state_t::MODE_FINISHED;
  state.episode_over = false;
  return state;
}

command_t hover_command(const vehicle_state_t& latest, std::int64_t sequence, std::int64_t utime) {
  command_t command;
  command.utime = utime;
  command.sequence = sequence;
  command.action = command_t::ACTION_HOVER;
  command.num_waypoints = 0;
  command.camera_heading_rad = latest.camera_heading_rad;
  return command;
}

std::vector<classification_t> classify_every_target(const mission_t& mission,
                                                    const vehicle_state_t& latest,
                                                    std::int64_t utime) {
  std::vector<classification_t> out;
  for (const agent_spec_t& agent : mission.agents) {
    if (agent.kind != agent_spec_t::KIND_TARGET) continue;
    classification_t message;
    message.utime = utime;
    message.target_id = agent.id;
    message.sim_time_s = latest.sim_time_s;
    out.push_back(message);
  }
  return out;
}

mission_t renamed(const mission_t& mission, std::int64_t serial, std::int64_t utime) {
  mission_t copy = mission;
  copy.utime = utime;
  copy.name = mission.name + "-" + std::to_string(serial);
  return copy;
}

mission_t padded_mission(const mission_t& mission, std::int64_t size_bytes, std::int64_t utime) {
  mission_t big = mission;
  big.utime = utime;
  // An obstacle without vertices: its count (4 bytes) and two booleans.
  constexpr std::int64_t kEmptyObstacle_bytes = 6;
  const std::int64_t room = std::max<std::int64_t>(0, size_bytes - mission.getEncodedSize());
  const std::int64_t count = std::min<std::int64_t>(room / kEmptyObstacle_bytes, INT32_MAX);
  big.obstacles.resize(mission.obstacles.size() + static_cast<std::size_t>(count));
  for (std::size_t i = mission.obstacles.size(); i < big.obstacles.size(); ++i) {
    big.obstacles[i].num_vertices = 0;
    big.obstacles[i].no_fly = 0;
    big.obstacles[i].blocks_sight = 1;
  }
  big.num_obstacles = static_cast<std::int32_t>(big.obstacles.size());
  return big;
}

namespace {

bool near_box(double x, double y, double min_x, double min_y, double max_x, double max_y,
              double clearance_m) {
  return x >= min_x - clearance_m && x <= max_x + clearance_m && y >= min_y - clearance_m &&
         y <= max_y + clearance_m;
}

// Whether a cell centred at (x, y) must stay clear: the vehicle's start, an agent's prior (three
// σ), a finish area, or an obstacle of the mission's own.
bool keep_clear(const mission_t& mission, const vehicle_state_t& start, double x, double y,
                double clearance_m) {
  if (std::hypot(x - start.x_m, y - start.y_m) < clearance_m) return true;
  if (std::hypot(x - mission.vehicle.start_x_m, y - mission.vehicle.start_y_m) < clearance_m)
    return true;
  for (const agent_spec_t& agent : mission.agents) {
    const double radius = clearance_m + 3.0 * agent.prior_sigma_m;
    if (std::hypot(x - agent.prior_mean_x_m, y - agent.prior_mean_y_m) < radius) return true;
  }
  for (const finish_area_t& area : mission.finish_areas) {
    if (near_box(x, y, area.min_x_m, area.min_y_m, area.max_x_m, area.max_y_m, clearance_m))
      return true;
  }
  for (const obstacle_t& obstacle : mission.obstacles) {
    if (obstacle.x_m.empty()) continue;
    const auto [min_x, max_x] = std::minmax_element(obstacle.x_m.begin(), obstacle.x_m.end());
    const auto [min_y, max_y] = std::minmax_element(obstacle.y_m.begin(), obstacle.y_m.end());
    if (near_box(x, y, *min_x, *min_y, *max_x, *max_y, clearance_m)) return true;
  }
  return false;
}

}  // namespace

mission_t with_many_obstacles(const mission_t& mission, const vehicle_state_t& start, int count,
                              double clearance_m, std::int64_t utime) {
  mission_t crowded = mission;
  crowded.utime = utime;
  crowded.name = mission.name + "-crowded";
  const double width = mission.bounds_max_x_m - mission.bounds_min_x_m;
  const double height = mission.bounds_max_y_m - mission.bounds_min_y_m;
  // Cells for four times the count, so that the cleared ones leave enough.
  const double cell_m = std::sqrt(width * height / (4.0 * std::max(count, 1)));
  constexpr double kSide_m = 2.0;
  int added = static_cast<int>(mission.obstacles.size());
  for (double y = mission.bounds_min_y_m + cell_m / 2;
       y + kSide_m < mission.bounds_max_y_m && added < count; y += cell_m) {
    for (double x = mission.bounds_min_x_m + cell_m / 2;
         x + kSide_m < mission.bounds_max_x_m && added < count; x += cell_m) {
      if (keep_clear(mission, start, x, y, clearance_m)) continue;
      obstacle_t triangle;
      triangle.num_vertices = 3;
      triangle.x_m = {x, x + kSide_m, x};
      triangle.y_m = {y, y, y + kSide_m};
      triangle.no_fly = 1;
      triangle.blocks_sight = 1;
      crowded.obstacles.push_back(triangle);
      ++added;
    }
  }
  crowded.num_obstacles = static_cast<std::int32_t>(crowded.obstacles.size());
  return crowded;
}

std::vector<std::uint8_t> garbage(const std::vector<std::vector<std::uint8_t>>& heard,
                                  std::size_t max_size, std::mt19937_64& engine) {
  std::uniform_int_distribution<int> byte(0, 255);
  if (!heard.empty() && std::bernoulli_distribution(0.5)(engine)) {
    std::vector<std::uint8_t> bytes =
        heard[std::uniform_int_distribution<std::size_t>(0, heard.size() - 1)(engine)];
    if (bytes.empty()) return bytes;
    const int changes = std::uniform_int_distribution<int>(1, 8)(engine);
    std::uniform_int_distribution<std::size_t> where(0, bytes.size() - 1);
    for (int k = 0; k < changes; ++k)
      bytes[where(engine)] = static_cast<std::uint8_t>(byte(engine));
    return bytes;
  }
  std::vector<std::uint8_t> bytes(std::uniform_int_distribution<std::size_t>(0, max_size)(engine));
  for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(byte(engine));
  return bytes;
}

}  // namespace aloft::attack
