// The world model of docs/model.md §1–3 and §11 as plain data: a Mission (what the daemon is told)
// and a Scenario (the mission plus the truth only the simulator may read). Defaults are
// docs/model.md's. Values are owned by value; once loaded, a mission is shared read-only.
#pragma once

#include "aloft/geometry/polygon.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/world/road_network.hpp"

#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace aloft {

inline constexpr int kScenarioFormatVersion = 1;

struct Obstacle {
  Polygon polygon;
  bool no_fly = true;
  bool blocks_sight = true;
};

struct FinishArea {
  Box area;
  double reward = 0.0;  // R_fa
};

// The UAV: a point flying polylines at constant speed, with a camera that points instantly.
struct VehicleSpec {
  Vec2 start{0.0, 0.0};
  double speed_mps = 8.0;                                   // v
  double camera_range_m = 60.0;                             // V_max
  double camera_fov_rad = 90.0 * std::numbers::pi / 180.0;  // fov
};

// The observation model of docs/model.md §3, shared by the simulator (to draw) and the filters
// (to weigh).
struct SensorSpec {
  double rate_hz = 10.0;
  double p_max = 1.0;        // P_max
  double alpha_per_m = 0.1;  // α
  double epsilon = 0.01;     // ε: likelihood of a detection of an invisible state
  double beta = 0.1;         // β: likelihood of no detection of a visible state
  double gamma = 0.9;        // γ: likelihood of no detection of an invisible state (γ > β)
};

enum class AgentKind { danger, target };
enum class MotionKind { free, road };

struct GaussianPrior {
  Vec2 mean{0.0, 0.0};
  double sigma_m = 15.0;
};

// An external agent as the mission describes it (no truth here).
struct AgentSpec {
  std::string id;
  AgentKind kind = AgentKind::danger;
  MotionKind motion = MotionKind::free;
  double max_speed_mps = 3.0;  // v_max: dangers 3, targets 2 by default
  double accel_sigma = 0.5;    // σ_a, m/s²
  // Dangers.
  double c_max_per_s = 5.0;     // C_max; negative: a target to be followed
  double cost_radius_m = 40.0;  // C_R
  // Observation targets.
  double reward = 50.0;                   // R_cl
  double classification_radius_m = 50.0;  // Cl_R
  double lambda_max_per_s = 0.5;          // λ_max
  GaussianPrior prior;
};

struct Mission {
  std::string name;
  double duration_s = 300.0;
  Box bounds{{0.0, 0.0}, {200.0, 200.0}};
  VehicleSpec vehicle;
  double time_cost_per_s = 0.2;  // c_t
  SensorSpec sensor;
  std::vector<Obstacle> obstacles;
  std::vector<FinishArea> finish_areas;
  RoadNetwork roads;
  std::vector<AgentSpec> agents;
};

// What only the simulator knows of an agent at the start.
struct AgentTruth {
  Vec2 position{0.0, 0.0};
  // Free agents: the initial velocity (default at rest). Road agents: its norm is the initial
  // speed, and the direction along the link is the one closer to it.
  Vec2 velocity{0.0, 0.0};
};

struct Scenario {
  Mission mission;
  std::uint64_t seed = 0;         // drives the simulator's noise
  std::vector<AgentTruth> truth;  // parallel to mission.agents
};

// The polygons of the mission's obstacles that forbid flight, and those that block line of sight
// (a building is both, a restricted zone only no_fly), in the mission's order.
std::vector<Polygon> no_fly_polygons(const Mission& mission);
std::vector<Polygon> sight_blocking_polygons(const Mission& mission);

}  // namespace aloft
