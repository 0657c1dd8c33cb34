// The semantic checks of a scenario (docs/model.md §1–3, §11), shared by validate_scenario
// (scenarios built in code) and the YAML loader (which adds the lines). Key paths are those of the
// file format, so an error reads the same whichever way the scenario was made.
#include "aloft/world/scenario_loader.hpp"

#include "aloft/core/yaml_reading.hpp"
#include "aloft/world/limits.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

namespace aloft {

std::string ScenarioError::to_string() const {
  return yaml_reading::located_message(file, line, key_path, reason,
                                       yaml_reading::EmptyReason::left_out);
}

namespace {

std::string indexed(const std::string& base, std::size_t index) {
  return base + "[" + std::to_string(index) + "]";
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string format_point(const Vec2& p) {
  std::ostringstream out;
  out << '[' << p.x() << ", " << p.y() << ']';
  return out.str();
}

bool is_finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Collects the problems of one mission and, when given, its truth; each check appends and
// carries on.
class Checker {
 public:
  Checker(const Mission& mission, const std::vector<AgentTruth>* truth)
      : mission_(mission), truth_(truth) {}

  std::vector<ScenarioError> run() {
    // The counts first: past them the per-item checks (a polygon's are quadratic in its
    // vertices) are skipped, so a hostile mission costs no more to refuse than a valid one.
    const bool counts_ok = check_counts();
    check_top_level();
    check_world();
    check_vehicle(counts_ok);
    check_sensor();
    if (counts_ok) {
      check_obstacles();
      check_finish_areas();
      check_roads();
      check_agents();
    }
    return std::move(errors_);
  }

 private:
  void fail(std::string key_path, std::string reason) {
    errors_.push_back({"", 0, std::move(key_path), std::move(reason)});
  }

  // A number that must be finite and strictly positive.
  bool positive(const std::string& key_path, double value) {
    if (!std::isfinite(value)) {
      fail(key_path, "must be a finite number, got " + format_number(value));
      return false;
    }
    if (value <= 0.0) {
      fail(key_path, "must be > 0, got " + format_number(value));
      return false;
    }
    return true;
  }

  // A finite number in (0, high]: positive's checks, then the bound of docs/limits.md.
  bool positive_at_most(const std::string& key_path, double value, double high) {
    if (!positive(key_path, value)) return false;
    if (value > high) {
      fail(key_path, format_number(value) + " is outside (0, " + format_number(high) + "]");
      return false;
    }
    return true;
  }

  // A count no larger than its bound.
  bool count_at_most(const std::string& key_path, std::size_t count, std::size_t high,
                     const char* what) {
    if (count <= high) return true;
    fail(key_path,
         std::to_string(count) + " " + what + " is more than the limit of " + std::to_string(high));
    return false;
  }

  bool name_length(const std::string& key_path, const std::string& name) {
    if (name.size() > limits::kMaxNameLength) {
      fail(key_path, "longer than " + std::to_string(limits::kMaxNameLength) + " characters (" +
                         std::to_string(name.size()) + ")");
      return false;
    }
    // LCM sends a string up to its first NUL: a name holding one would not cross the bus as it is
    // (found by tests/fuzz's mission target).
    if (name.find('\0') != std::string::npos) {
      fail(key_path, "contains a NUL character");
      return false;
    }
    return true;
  }

  // A probability strictly between 0 and 1 (or up to 1 inclusive when `one_allowed`).
  bool probability(const std::string& key_path, double value, bool one_allowed) {
    const bool upper_ok = one_allowed ? value <= 1.0 : value < 1.0;
    if (std::isfinite(value) && value > 0.0 && upper_ok) return true;
    fail(key_path, std::string("must be a probability in (0, 1") + (one_allowed ? "]" : ")") +
                       ", got " + format_number(value));
    return false;
  }

  // A finite point inside the world; the containment check is skipped when the world itself is
  // broken, since every point would then be reported for one mistake.
  bool inside_world(const std::string& key_path, const Vec2& p) {
    if (!is_finite(p)) {
      fail(key_path, "must be a finite point, got " + format_point(p));
      return false;
    }
    if (world_valid_ && !mission_.bounds.contains(p)) {
      fail(key_path, "point " + format_point(p) + " is outside the world " +
                         format_point(mission_.bounds.min) + "–" +
                         format_point(mission_.bounds.max));
      return false;
    }
    return true;
  }

  // A box whose min is below its max on both axes.
  bool ordered_box(const std::string& key_path, const Box& box) {
    if (!is_finite(box.min) || !is_finite(box.max)) {
      fail(key_path, "min and max must be finite points");
      return false;
    }
    if (!(box.min.x() < box.max.x() && box.min.y() < box.max.y())) {
      fail(key_path, "min " + format_point(box.min) + " must be below max " +
                         format_point(box.max) + " on both axes");
      return false;
    }
    return true;
  }

  bool check_counts() {
    bool ok =
        count_at_most("obstacles", mission_.obstacles.size(), limits::kMaxObstacles, "obstacles");
    std::size_t total_vertices = 0;
    for (std::size_t i = 0; i < mission_.obstacles.size(); ++i) {
      const std::size_t size = mission_.obstacles[i].polygon.size();
      total_vertices += size;
      ok = count_at_most(indexed("obstacles", i) + ".polygon", size, limits::kMaxPolygonVertices,
                         "vertices") &&
           ok;
    }
    ok = count_at_most("obstacles", total_vertices, limits::kMaxTotalVertices,
                       "vertices in all the obstacles") &&
         ok;
    ok = count_at_most("finish_areas", mission_.finish_areas.size(), limits::kMaxFinishAreas,
                       "finish areas") &&
         ok;
    ok = count_at_most("roads.nodes", mission_.roads.node_count(), limits::kMaxRoadNodes,
                       "road nodes") &&
         ok;
    ok = count_at_most("roads.links", mission_.roads.link_count(), limits::kMaxRoadLinks,
                       "road links") &&
         ok;
    ok = count_at_most("agents", mission_.agents.size(), limits::kMaxAgents, "agents") && ok;
    return ok;
  }

  void check_top_level() {
    if (mission_.name.empty()) fail("name", "must not be empty");
    name_length("name", mission_.name);
    positive_at_most("duration_s", mission_.duration_s, limits::kMaxDuration_s);
    const double cost = mission_.time_cost_per_s;
    if (!std::isfinite(cost) || cost < 0.0)
      fail("costs.time_per_s", "must be a finite number >= 0, got " + format_number(cost));
    else if (cost > limits::kMaxTimeCost_per_s)
      fail("costs.time_per_s", format_number(cost) + " is outside [0, " +
                                   format_number(limits::kMaxTimeCost_per_s) + "]");
  }

  // Ordered, within ±kMaxCoordinate_m, and no wider or taller than kMaxWorldSpan_m.
  void check_world() {
    const Box& world = mission_.bounds;
    world_valid_ = ordered_box("world", world);
    if (!world_valid_) return;
    for (const Vec2* corner : {&world.min, &world.max}) {
      if (std::abs(corner->x()) > limits::kMaxCoordinate_m ||
          std::abs(corner->y()) > limits::kMaxCoordinate_m) {
        fail(corner == &world.min ? "world.min" : "world.max",
             format_point(*corner) + " is outside ±" + format_number(limits::kMaxCoordinate_m) +
                 " m on an axis");
        world_valid_ = false;
      }
    }
    const Vec2 span = world.max - world.min;
    if (span.x() > limits::kMaxWorldSpan_m || span.y() > limits::kMaxWorldSpan_m) {
      fail("world", "the world is " + format_number(span.x()) + " m × " + format_number(span.y()) +
                        " m, more than the limit of " + format_number(limits::kMaxWorldSpan_m) +
                        " m on a side");
      world_valid_ = false;
    }
  }

  // A point in no valid no-fly obstacle (an invalid one is reported by check_obstacles).
  void outside_no_fly(const std::string& key_path, const Vec2& p, const char* what = "the point") {
    for (const std::size_t i : valid_no_fly()) {
      if (mission_.obstacles[i].polygon.contains(p))
        fail(key_path, std::string(what) + " " + format_point(p) +
                           " is inside the no-fly obstacle " + indexed("obstacles", i));
    }
  }

  // The indices of the no-fly obstacles whose polygons are valid, found once: Polygon::validate
  // is quadratic in the vertices, and every free agent's truth is tested against them.
  const std::vector<std::size_t>& valid_no_fly() {
    if (!valid_no_fly_) {
      valid_no_fly_.emplace();
      for (std::size_t i = 0; i < mission_.obstacles.size(); ++i) {
        const Obstacle& obstacle = mission_.obstacles[i];
        if (obstacle.no_fly && !Polygon::validate(obstacle.polygon.vertices()))
          valid_no_fly_->push_back(i);
      }
    }
    return *valid_no_fly_;
  }

  void check_vehicle(bool counts_ok) {
    const VehicleSpec& vehicle = mission_.vehicle;
    if (inside_world("agent.start", vehicle.start) && counts_ok)
      outside_no_fly("agent.start", vehicle.start, "the start");
    positive_at_most("agent.speed", vehicle.speed_mps, limits::kMaxSpeed_mps);
    positive_at_most("agent.camera_range", vehicle.camera_range_m, limits::kMaxCameraRange_m);
    const double fov_deg = vehicle.camera_fov_rad * 180.0 / std::numbers::pi;
    if (!std::isfinite(fov_deg) || fov_deg <= 0.0 || fov_deg > 360.0)
      fail("agent.camera_fov_deg", "must be in (0, 360] degrees, got " + format_number(fov_deg));
  }

  void check_sensor() {
    const SensorSpec& sensor = mission_.sensor;
    positive_at_most("sensor.rate_hz", sensor.rate_hz, limits::kMaxSensorRate_hz);
    probability("sensor.p_max", sensor.p_max, true);
    positive_at_most("sensor.alpha", sensor.alpha_per_m, limits::kMaxAlpha_per_m);
    probability("sensor.epsilon", sensor.epsilon, false);
    const bool beta_ok = probability("sensor.beta", sensor.beta, false);
    const bool gamma_ok = probability("sensor.gamma", sensor.gamma, false);
    // γ > β: an empty frame must be more likely where the agent is not seen (docs/model.md §3).
    if (beta_ok && gamma_ok && sensor.gamma <= sensor.beta)
      fail("sensor.gamma", "must be greater than beta (" + format_number(sensor.beta) + "), got " +
                               format_number(sensor.gamma));
  }

  void check_obstacles() {
    for (std::size_t i = 0; i < mission_.obstacles.size(); ++i) {
      const std::string path = indexed("obstacles", i) + ".polygon";
      const auto& vertices = mission_.obstacles[i].polygon.vertices();
      if (auto problem = Polygon::validate(vertices)) {
        fail(path, *problem);
        continue;
      }
      for (std::size_t v = 0; v < vertices.size(); ++v) inside_world(indexed(path, v), vertices[v]);
    }
  }

  void check_finish_areas() {
    for (std::size_t i = 0; i < mission_.finish_areas.size(); ++i) {
      const std::string path = indexed("finish_areas", i);
      const FinishArea& finish = mission_.finish_areas[i];
      if (ordered_box(path, finish.area)) {
        inside_world(path + ".min", finish.area.min);
        inside_world(path + ".max", finish.area.max);
      }
      positive_at_most(path + ".reward", finish.reward, limits::kMaxReward);
    }
  }

  void check_roads() {
    const RoadNetwork& roads = mission_.roads;
    std::set<std::string> names;
    for (std::size_t n = 0; n < roads.node_count(); ++n) {
      const std::string& name = roads.node_name(static_cast<int>(n));
      const std::string path = "roads.nodes." + name;
      if (name.empty())
        fail(indexed("roads.nodes", n), "a road node name must not be empty");
      else if (!name_length(indexed("roads.nodes", n), name))
        continue;
      if (!names.insert(name).second) fail(path, "duplicate road node name '" + name + "'");
      inside_world(path, roads.node_position(static_cast<int>(n)));
    }
    std::set<std::pair<int, int>> links;
    const int node_count = static_cast<int>(roads.node_count());
    for (std::size_t l = 0; l < roads.link_count(); ++l) {
      const RoadLink& link = roads.link(static_cast<int>(l));
      const std::string path = indexed("roads.links", l);
      if (link.from < 0 || link.from >= node_count || link.to < 0 || link.to >= node_count) {
        fail(path, "refers to a node index outside 0.." + std::to_string(node_count - 1));
        continue;
      }
      if (link.from == link.to) {
        fail(path, "links node '" + roads.node_name(link.from) + "' to itself");
        continue;
      }
      const auto key = std::minmax(link.from, link.to);
      if (!links.insert(key).second)
        fail(path, "duplicate link between '" + roads.node_name(link.from) + "' and '" +
                       roads.node_name(link.to) + "'");
    }
  }

  void check_agents() {
    std::set<std::string> ids;
    for (std::size_t i = 0; i < mission_.agents.size(); ++i) {
      const AgentSpec& agent = mission_.agents[i];
      const std::string path = indexed("agents", i);
      if (agent.id.empty())
        fail(path + ".id", "must not be empty");
      else if (name_length(path + ".id", agent.id) && !ids.insert(agent.id).second)
        fail(path + ".id", "duplicate agent id '" + agent.id + "'");
      if (agent.motion == MotionKind::road && mission_.roads.empty())
        fail(path + ".motion", "a road agent needs a world with roads (roads.links is empty)");
      positive_at_most(path + ".max_speed", agent.max_speed_mps, limits::kMaxSpeed_mps);
      positive_at_most(path + ".accel_sigma", agent.accel_sigma, limits::kMaxAccelSigma_mps2);
      if (agent.kind == AgentKind::danger)
        check_danger(path, agent);
      else
        check_target(path, agent);
      inside_world(path + ".prior.mean", agent.prior.mean);
      positive_at_most(path + ".prior.sigma", agent.prior.sigma_m, limits::kMaxSigma_m);
    }
    if (truth_ != nullptr) check_truth();
  }

  void check_danger(const std::string& path, const AgentSpec& agent) {
    // A negative C_max is a target to be followed; zero would make the danger inert.
    if (!std::isfinite(agent.c_max_per_s) || agent.c_max_per_s == 0.0)
      fail(path + ".c_max",
           "must be a finite non-zero number, got " + format_number(agent.c_max_per_s));
    else if (std::abs(agent.c_max_per_s) > limits::kMaxRate_per_s)
      fail(path + ".c_max", format_number(agent.c_max_per_s) + " is outside [-" +
                                format_number(limits::kMaxRate_per_s) + ", " +
                                format_number(limits::kMaxRate_per_s) + "]");
    positive_at_most(path + ".cost_radius", agent.cost_radius_m, limits::kMaxRadius_m);
  }

  void check_target(const std::string& path, const AgentSpec& agent) {
    positive_at_most(path + ".reward", agent.reward, limits::kMaxReward);
    positive_at_most(path + ".classification_radius", agent.classification_radius_m,
                     limits::kMaxRadius_m);
    positive_at_most(path + ".lambda_max", agent.lambda_max_per_s, limits::kMaxRate_per_s);
  }

  void check_truth() {
    const std::vector<AgentTruth>& truth = *truth_;
    if (truth.size() != mission_.agents.size()) {
      fail("agents", "the truth has " + std::to_string(truth.size()) + " entries for " +
                         std::to_string(mission_.agents.size()) + " agents");
      return;
    }
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const std::string path = indexed("agents", i) + ".truth";
      // A free agent never enters a no-fly obstacle (FreeMotion), so it cannot start in one; a
      // road agent starts where its position projects onto the roads.
      if (inside_world(path + ".position", truth[i].position) &&
          mission_.agents[i].motion == MotionKind::free)
        outside_no_fly(path + ".position", truth[i].position);
      if (!is_finite(truth[i].velocity))
        fail(path + ".velocity", "must be a finite vector, got " + format_point(truth[i].velocity));
      else if (truth[i].velocity.norm() > limits::kMaxSpeed_mps)
        fail(path + ".velocity", "speed " + format_number(truth[i].velocity.norm()) +
                                     " m/s is outside [0, " + format_number(limits::kMaxSpeed_mps) +
                                     "]");
    }
  }

  const Mission& mission_;
  const std::vector<AgentTruth>* truth_;  // null: a mission alone
  bool world_valid_ = true;
  std::optional<std::vector<std::size_t>> valid_no_fly_;  // valid_no_fly's, once asked for
  std::vector<ScenarioError> errors_;
};

}  // namespace

std::vector<ScenarioError> validate_scenario(const Scenario& scenario) {
  return Checker(scenario.mission, &scenario.truth).run();
}

std::vector<ScenarioError> validate_mission(const Mission& mission) {
  return Checker(mission, nullptr).run();
}

}  // namespace aloft
