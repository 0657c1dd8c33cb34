// The semantic checks of a scenario (docs/model.md §1–3, §11), shared by validate_scenario
// (scenarios built in code) and the YAML loader (which adds the lines). Key paths are those of the
// file format, so an error reads the same whichever way the scenario was made.
#include "aloft/world/scenario_loader.hpp"

#include "aloft/config/yaml_reading.hpp"

#include <cmath>
#include <initializer_list>
#include <numbers>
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
    check_top_level();
    check_world();
    check_vehicle();
    check_sensor();
    check_obstacles();
    check_finish_areas();
    check_roads();
    check_agents();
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

  void check_top_level() {
    if (mission_.name.empty()) fail("name", "must not be empty");
    positive("duration_s", mission_.duration_s);
    if (!std::isfinite(mission_.time_cost_per_s) || mission_.time_cost_per_s < 0.0)
      fail("costs.time_per_s", "must be a finite number >= 0, got " +
                                   format_number(mission_.time_cost_per_s));
  }

  void check_world() { world_valid_ = ordered_box("world", mission_.bounds); }

  void check_vehicle() {
    const VehicleSpec& vehicle = mission_.vehicle;
    if (inside_world("agent.start", vehicle.start)) {
      for (std::size_t i = 0; i < mission_.obstacles.size(); ++i) {
        const Obstacle& obstacle = mission_.obstacles[i];
        if (!obstacle.no_fly || Polygon::validate(obstacle.polygon.vertices())) continue;
        if (obstacle.polygon.contains(vehicle.start))
          fail("agent.start", "the start " + format_point(vehicle.start) +
                                  " is inside the no-fly obstacle " + indexed("obstacles", i));
      }
    }
    positive("agent.speed", vehicle.speed_mps);
    positive("agent.camera_range", vehicle.camera_range_m);
    const double fov_deg = vehicle.camera_fov_rad * 180.0 / std::numbers::pi;
    if (!std::isfinite(fov_deg) || fov_deg <= 0.0 || fov_deg > 360.0)
      fail("agent.camera_fov_deg", "must be in (0, 360] degrees, got " + format_number(fov_deg));
  }

  void check_sensor() {
    const SensorSpec& sensor = mission_.sensor;
    positive("sensor.rate_hz", sensor.rate_hz);
    probability("sensor.p_max", sensor.p_max, true);
    positive("sensor.alpha", sensor.alpha_per_m);
    probability("sensor.epsilon", sensor.epsilon, false);
    const bool beta_ok = probability("sensor.beta", sensor.beta, false);
    const bool gamma_ok = probability("sensor.gamma", sensor.gamma, false);
    // γ > β: an empty frame must be more likely where the agent is not seen (docs/model.md §3).
    if (beta_ok && gamma_ok && sensor.gamma <= sensor.beta)
      fail("sensor.gamma", "must be greater than beta (" + format_number(sensor.beta) +
                               "), got " + format_number(sensor.gamma));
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
      positive(path + ".reward", finish.reward);
    }
  }

  void check_roads() {
    const RoadNetwork& roads = mission_.roads;
    std::set<std::string> names;
    for (std::size_t n = 0; n < roads.node_count(); ++n) {
      const std::string& name = roads.node_name(static_cast<int>(n));
      const std::string path = "roads.nodes." + name;
      if (name.empty()) fail(indexed("roads.nodes", n), "a road node name must not be empty");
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
      if (agent.id.empty()) fail(path + ".id", "must not be empty");
      else if (!ids.insert(agent.id).second) fail(path + ".id", "duplicate agent id '" + agent.id + "'");
      if (agent.motion == MotionKind::road && mission_.roads.empty())
        fail(path + ".motion", "a road agent needs a world with roads (roads.links is empty)");
      positive(path + ".max_speed", agent.max_speed_mps);
      positive(path + ".accel_sigma", agent.accel_sigma);
      if (agent.kind == AgentKind::danger) check_danger(path, agent);
      else check_target(path, agent);
      inside_world(path + ".prior.mean", agent.prior.mean);
      positive(path + ".prior.sigma", agent.prior.sigma_m);
    }
    if (truth_ != nullptr) check_truth();
  }

  void check_danger(const std::string& path, const AgentSpec& agent) {
    // A negative C_max is a target to be followed; zero would make the danger inert.
    if (!std::isfinite(agent.c_max_per_s) || agent.c_max_per_s == 0.0)
      fail(path + ".c_max", "must be a finite non-zero number, got " +
                                format_number(agent.c_max_per_s));
    positive(path + ".cost_radius", agent.cost_radius_m);
  }

  void check_target(const std::string& path, const AgentSpec& agent) {
    positive(path + ".reward", agent.reward);
    positive(path + ".classification_radius", agent.classification_radius_m);
    positive(path + ".lambda_max", agent.lambda_max_per_s);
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
      inside_world(path + ".position", truth[i].position);
      if (!is_finite(truth[i].velocity))
        fail(path + ".velocity", "must be a finite vector, got " + format_point(truth[i].velocity));
    }
  }

  const Mission& mission_;
  const std::vector<AgentTruth>* truth_;  // null: a mission alone
  bool world_valid_ = true;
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
