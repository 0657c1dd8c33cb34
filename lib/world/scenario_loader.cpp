// The YAML side of the scenario loader (docs/model.md §11): types, keys and references, with lines.
// The semantic checks (ranges, geometry, containment) are validate_scenario's; this file runs them
// on what it parsed and puts the lines back on their key paths.
#include "aloft/world/scenario_loader.hpp"

#include "aloft/core/yaml_reading.hpp"
#include "aloft/world/limits.hpp"
#include "aloft/world/random_world.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <set>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>

namespace aloft {
namespace {

using yaml_reading::line_of;

// A scenario is a few kilobytes; the vertex limits (docs/limits.md, checked here before the
// vertices are read, and again by validate_scenario) and read_capped_file's keep a hostile file
// from costing minutes.
using limits::kMaxPolygonVertices;
using limits::kMaxTotalVertices;

using Keys = std::span<const std::string_view>;

template <typename... Names>
constexpr std::array<std::string_view, sizeof...(Names)> key_list(Names... names) {
  return {std::string_view(names)...};
}

constexpr auto kTopKeys =
    key_list("aloft_scenario", "name", "seed", "duration_s", "world", "agent", "costs", "sensor",
             "obstacles", "finish_areas", "roads", "agents");
constexpr auto kTopRequired = key_list("aloft_scenario", "name", "world", "agent");
constexpr auto kBoxKeys = key_list("min", "max");
constexpr auto kVehicleKeys = key_list("start", "speed", "camera_range", "camera_fov_deg");
constexpr auto kVehicleRequired = key_list("start");
constexpr auto kCostKeys = key_list("time_per_s");
constexpr auto kSensorKeys = key_list("rate_hz", "p_max", "alpha", "epsilon", "beta", "gamma");
constexpr auto kObstacleKeys = key_list("polygon", "no_fly", "blocks_sight");
constexpr auto kObstacleRequired = key_list("polygon");
constexpr auto kFinishKeys = key_list("min", "max", "reward");
constexpr auto kRoadKeys = key_list("nodes", "links");
constexpr auto kDangerOnlyKeys = key_list("c_max", "cost_radius");
constexpr auto kTargetOnlyKeys = key_list("reward", "classification_radius", "lambda_max");
constexpr auto kAgentKeys =
    key_list("id", "kind", "motion", "max_speed", "accel_sigma", "c_max", "cost_radius", "reward",
             "classification_radius", "lambda_max", "prior", "truth");
constexpr auto kAgentRequired = key_list("id", "kind", "motion", "prior", "truth");
constexpr auto kPriorKeys = key_list("mean", "sigma");
constexpr auto kPriorRequired = key_list("mean");
constexpr auto kTruthKeys = key_list("position", "velocity");
constexpr auto kTruthRequired = key_list("position");

std::string child(const std::string& path, std::string_view key) {
  return yaml_reading::child_path(path, key);
}

std::string indexed(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string unknown_key_reason(const std::string& key, Keys known) {
  std::string reason = "unknown key '" + key + "'";
  if (const auto best = yaml_reading::nearest_key(key, known))
    reason += " (did you mean '" + *best + "'?)";
  return reason;
}

bool contains_key(Keys keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// Valid UTF-8 (a key named in Greek, say) is kept in messages; control bytes and broken
// sequences are escaped.
std::string printable(std::string_view text) {
  return yaml_reading::printable(text, yaml_reading::NonAscii::keep_utf8);
}

// What a node is, for "expected X, got Y" messages; a long scalar is cut to 40 characters.
std::string describe(const YAML::Node& node) {
  return yaml_reading::describe(node, yaml_reading::Excerpt::fits_40);
}

// YAML 1.2 core-schema floats, plus ints; out-of-range values become ±inf (or ±0 for a negative
// exponent) so that validate_scenario's finiteness check reports them.
std::optional<double> parse_number(std::string_view text) {
  const auto number = yaml_reading::parse_real(text, yaml_reading::SignRule::plus_then_minus);
  if (!number) return std::nullopt;
  return number->value;
}

// Where a value sits in the file: its node, its key path, and the line to name (the value's,
// or its key's when the value is empty and so has no position of its own).
struct Entry {
  YAML::Node value;
  std::string path;
  int key_line = 0;
  int line() const {
    const int value_line = value.IsNull() ? 0 : line_of(value);
    return value_line > 0 ? value_line : key_line;
  }
};

// The known keys of one map, by name.
using Fields = std::map<std::string, Entry, std::less<>>;

class YamlScenarioReader {
 public:
  explicit YamlScenarioReader(std::string file_name) : file_(std::move(file_name)) {}

  ScenarioLoadResult read(const std::string& text) {
    try {
      read_document(text);
    } catch (const std::exception& exception) {
      // yaml-cpp throws only while parsing, which read_document catches; this is the net under
      // bad_alloc and anything unforeseen, so a bad file never takes the caller down.
      error(0, "", std::string("internal error while reading: ") + exception.what());
    }
    ScenarioLoadResult result;
    std::stable_sort(
        errors_.begin(), errors_.end(),
        [](const ScenarioError& a, const ScenarioError& b) { return a.line < b.line; });
    result.errors = std::move(errors_);
    if (result.errors.empty()) result.scenario = std::move(scenario_);
    return result;
  }

 private:
  void error(int line, const std::string& path, const std::string& reason) {
    errors_.push_back({file_, line, printable(path), printable(reason)});
  }

  void remember(const std::string& path, int line) { lines_.emplace(path, line); }

  void read_document(const std::string& text) {
    YAML::Node root;
    try {
      if (!single_document(text)) return;
      root = YAML::Load(text);
    } catch (const YAML::DeepRecursion& exception) {
      // yaml-cpp's own message for this one is "bad file".
      error(line_of(exception.mark), "",
            "invalid YAML: nested " + std::to_string(exception.depth()) + " levels deep");
      return;
    } catch (const YAML::Exception& exception) {
      error(line_of(exception.mark), "", "invalid YAML: " + exception.msg);
      return;
    }
    if (root.IsNull()) {
      error(1, "",
            "the file is empty: a scenario needs at least aloft_scenario, name, world and agent");
      return;
    }
    if (!root.IsMap()) {
      error(line_of(root), "", "the top level must be a map of keys, got " + describe(root));
      return;
    }
    read_top_level({root, "", line_of(root)});
    add_semantic_errors();
  }

  // Whether the text holds at most one YAML document; reports it when not. yaml-cpp 0.7 meets a
  // stray ',' outside [ ] or { } by starting new documents at the same place for ever (its issue
  // 1040), and YAML::LoadAll then grows without bound, so documents are counted here, a few at
  // most, and a document that starts where the previous one did is reported as that bug's cause.
  bool single_document(const std::string& text) {
    constexpr std::size_t kMaxDocumentsSeen = 3;
    const yaml_reading::DocumentScan documents =
        yaml_reading::scan_documents(text, kMaxDocumentsSeen);
    if (const int line = documents.restart_line()) {
      error(line, "",
            "invalid YAML: the parser cannot read past this line (a ',' outside [ ] or { }?)");
      return false;
    }
    if (const int line = documents.second_line()) {
      error(line, "", "a scenario file holds one YAML document, found a second here");
      return false;
    }
    return true;
  }

  // ---- maps and scalars ----

  // The known keys of the map at `where`; reports non-maps, unknown, duplicate and missing keys.
  std::optional<Fields> fields(const Entry& where, Keys known, Keys required = {}) {
    remember(where.path, where.key_line);
    if (!where.value.IsMap()) {
      fail(where, "expected a map of keys, got " + describe(where.value));
      return std::nullopt;
    }
    Fields found;
    for (auto it = where.value.begin(); it != where.value.end(); ++it) {
      const YAML::Node key = it->first;
      const int key_line = line_of(key) > 0 ? line_of(key) : where.line();
      if (!key.IsScalar()) {
        error(key_line, where.path, "a key must be a plain name, got " + describe(key));
        continue;
      }
      const std::string name = key.Scalar();
      const std::string path = child(where.path, name);
      if (auto first = found.find(name); first != found.end()) {
        error(key_line, path,
              "duplicate key '" + name + "' (first at line " +
                  std::to_string(first->second.key_line) + ")");
        continue;
      }
      if (!contains_key(known, name)) {
        error(key_line, path, unknown_key_reason(name, known));
        continue;
      }
      found.emplace(name, Entry{it->second, path, key_line});
      remember(path, key_line);
    }
    for (std::string_view name : required) {
      if (found.find(name) == found.end())
        error(where.line(), child(where.path, name),
              "missing required key '" + std::string(name) + "'");
    }
    return found;
  }

  void fail(const Entry& entry, std::string reason) {
    error(entry.line(), entry.path, std::move(reason));
  }

  static const Entry* find(const Fields& fields, std::string_view key) {
    const auto it = fields.find(key);
    return it == fields.end() ? nullptr : &it->second;
  }

  // A plain (unquoted) scalar's text; quoted ones are strings, never numbers or booleans.
  std::optional<std::string> plain_scalar(const Entry& entry, std::string_view expected) {
    if (!entry.value.IsScalar() || yaml_reading::is_quoted(entry.value)) {
      fail(entry, "expected " + std::string(expected) + ", got " +
                      (entry.value.IsScalar() ? "the string " : "") + describe(entry.value));
      return std::nullopt;
    }
    return entry.value.Scalar();
  }

  bool read_number(const Entry& entry, double& out) {
    const auto text = plain_scalar(entry, "a number");
    if (!text) return false;
    const auto value = parse_number(*text);
    if (!value) {
      fail(entry, "expected a number, got " + describe(entry.value));
      return false;
    }
    out = *value;
    return true;
  }

  void read_number(const Fields& fields, std::string_view key, double& out) {
    if (const Entry* entry = find(fields, key)) read_number(*entry, out);
  }

  bool read_bool(const Entry& entry, bool& out) {
    const auto text = plain_scalar(entry, "true or false");
    if (!text) return false;
    if (*text == "true" || *text == "True" || *text == "TRUE")
      out = true;
    else if (*text == "false" || *text == "False" || *text == "FALSE")
      out = false;
    else {
      fail(entry, "expected true or false, got " + describe(entry.value));
      return false;
    }
    return true;
  }

  bool read_string(const Entry& entry, std::string& out) {
    if (!entry.value.IsScalar()) {
      fail(entry, "expected a string, got " + describe(entry.value));
      return false;
    }
    out = entry.value.Scalar();
    return true;
  }

  template <typename Integer>
  bool read_integer(const Entry& entry, Integer& out) {
    const auto text = plain_scalar(entry, "an integer");
    if (!text) return false;
    // No '+': "+7" is not a seed.
    const auto value =
        yaml_reading::parse_integer<Integer>(*text, yaml_reading::SignRule::minus_only);
    if (!value) {
      fail(entry, std::string("expected an integer") + (std::is_signed_v<Integer> ? "" : " >= 0") +
                      ", got " + describe(entry.value));
      return false;
    }
    out = *value;
    return true;
  }

  // A list of exactly two numbers; the element paths are path[0] and path[1].
  bool read_point(const Entry& entry, Vec2& out) {
    remember(entry.path, entry.key_line);
    if (!entry.value.IsSequence() || entry.value.size() != 2) {
      fail(entry, "expected a point [x, y] of 2 numbers, got " +
                      (entry.value.IsSequence() ? "a list of " + std::to_string(entry.value.size())
                                                : describe(entry.value)));
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < 2; ++i) {
      const YAML::Node element = entry.value[i];
      ok = read_number(item(entry, i, element), out[static_cast<Eigen::Index>(i)]) && ok;
    }
    return ok;
  }

  void read_point(const Fields& fields, std::string_view key, Vec2& out) {
    if (const Entry* entry = find(fields, key)) read_point(*entry, out);
  }

  Entry item(const Entry& list, std::size_t index, const YAML::Node& node) {
    const int line = line_of(node) > 0 ? line_of(node) : list.line();
    Entry entry{node, indexed(list.path, index), line};
    remember(entry.path, line);
    return entry;
  }

  // The items of a list, as entries.
  std::optional<std::vector<Entry>> items(const Entry& list) {
    if (!list.value.IsSequence()) {
      fail(list, "expected a list, got " + describe(list.value));
      return std::nullopt;
    }
    std::vector<Entry> entries;
    std::size_t index = 0;
    for (const YAML::Node& node : list.value) entries.push_back(item(list, index++, node));
    return entries;
  }

  // ---- the scenario's parts ----

  void read_top_level(const Entry& root) {
    const auto top = fields(root, kTopKeys, kTopRequired);
    if (!top) return;
    Mission& mission = scenario_.mission;
    if (const Entry* version = find(*top, "aloft_scenario")) read_version(*version);
    if (const Entry* name = find(*top, "name")) read_string(*name, mission.name);
    if (const Entry* seed = find(*top, "seed")) read_integer(*seed, scenario_.seed);
    read_number(*top, "duration_s", mission.duration_s);
    if (const Entry* world = find(*top, "world")) read_world(*world);
    if (const Entry* agent = find(*top, "agent")) read_vehicle(*agent);
    if (const Entry* costs = find(*top, "costs")) {
      if (const auto f = fields(*costs, kCostKeys))
        read_number(*f, "time_per_s", mission.time_cost_per_s);
    }
    if (const Entry* sensor = find(*top, "sensor")) read_sensor(*sensor);
    if (const Entry* obstacles = find(*top, "obstacles")) read_obstacles(*obstacles);
    if (const Entry* finish = find(*top, "finish_areas")) read_finish_areas(*finish);
    if (const Entry* roads = find(*top, "roads")) read_roads(*roads);
    if (const Entry* agents = find(*top, "agents")) read_agents(*agents);
  }

  void read_version(const Entry& entry) {
    int version = 0;
    if (!read_integer(entry, version)) return;
    if (version != kScenarioFormatVersion)
      fail(entry, "unsupported format version " + std::to_string(version) +
                      " (this build reads version " + std::to_string(kScenarioFormatVersion) + ")");
  }

  bool read_box(const Entry& entry, Box& box, Keys keys) {
    const std::size_t errors_before = errors_.size();
    if (const auto f = fields(entry, keys, kBoxKeys)) {
      read_point(*f, "min", box.min);
      read_point(*f, "max", box.max);
    }
    return errors_.size() == errors_before;
  }

  void read_world(const Entry& entry) {
    if (!read_box(entry, scenario_.mission.bounds, kBoxKeys)) {
      // Its error is reported; a NaN world tells validate_scenario not to test every point
      // against a world the file did not mean.
      scenario_.mission.bounds.min.setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }

  void read_vehicle(const Entry& entry) {
    const auto f = fields(entry, kVehicleKeys, kVehicleRequired);
    if (!f) return;
    VehicleSpec& vehicle = scenario_.mission.vehicle;
    read_point(*f, "start", vehicle.start);
    read_number(*f, "speed", vehicle.speed_mps);
    read_number(*f, "camera_range", vehicle.camera_range_m);
    double fov_deg = vehicle.camera_fov_rad * 180.0 / std::numbers::pi;
    read_number(*f, "camera_fov_deg", fov_deg);
    vehicle.camera_fov_rad = fov_deg * std::numbers::pi / 180.0;
  }

  void read_sensor(const Entry& entry) {
    const auto f = fields(entry, kSensorKeys);
    if (!f) return;
    SensorSpec& sensor = scenario_.mission.sensor;
    read_number(*f, "rate_hz", sensor.rate_hz);
    read_number(*f, "p_max", sensor.p_max);
    read_number(*f, "alpha", sensor.alpha_per_m);
    read_number(*f, "epsilon", sensor.epsilon);
    read_number(*f, "beta", sensor.beta);
    read_number(*f, "gamma", sensor.gamma);
  }

  void read_obstacles(const Entry& entry) {
    const auto list = items(entry);
    if (!list) return;
    for (const Entry& obstacle_entry : *list) {
      Obstacle obstacle;
      if (const auto f = fields(obstacle_entry, kObstacleKeys, kObstacleRequired)) {
        if (const Entry* polygon = find(*f, "polygon")) obstacle.polygon = read_polygon(*polygon);
        if (const Entry* no_fly = find(*f, "no_fly")) read_bool(*no_fly, obstacle.no_fly);
        if (const Entry* blocks = find(*f, "blocks_sight"))
          read_bool(*blocks, obstacle.blocks_sight);
      }
      scenario_.mission.obstacles.push_back(std::move(obstacle));
    }
  }

  Polygon read_polygon(const Entry& entry) {
    // The limits come before the vertices are read: reading them is what costs.
    const std::size_t size = entry.value.IsSequence() ? entry.value.size() : 0;
    if (size > kMaxPolygonVertices) {
      fail(entry, "a polygon may have at most " + std::to_string(kMaxPolygonVertices) +
                      " vertices, got " + std::to_string(size));
      return {};
    }
    total_vertices_ += size;
    if (total_vertices_ > kMaxTotalVertices) {
      // Said once; later polygons are skipped without a message each.
      if (total_vertices_ - size <= kMaxTotalVertices)
        fail(entry, "the obstacles have more than " + std::to_string(kMaxTotalVertices) +
                        " vertices in all; the polygons from here on are not read");
      skipped_paths_.insert(entry.path);
      return {};
    }
    const auto list = items(entry);
    if (!list) return {};
    std::vector<Vec2> vertices(list->size(), Vec2::Zero());
    bool ok = true;
    for (std::size_t i = 0; i < list->size(); ++i) ok = read_point((*list)[i], vertices[i]) && ok;
    return ok ? Polygon(std::move(vertices)) : Polygon();
  }

  void read_finish_areas(const Entry& entry) {
    const auto list = items(entry);
    if (!list) return;
    for (const Entry& finish_entry : *list) {
      FinishArea finish;
      if (const auto f = fields(finish_entry, kFinishKeys, kFinishKeys)) {
        read_point(*f, "min", finish.area.min);
        read_point(*f, "max", finish.area.max);
        read_number(*f, "reward", finish.reward);
      }
      scenario_.mission.finish_areas.push_back(finish);
    }
  }

  void read_roads(const Entry& entry) {
    const auto f = fields(entry, kRoadKeys);
    if (!f) return;
    std::vector<std::string> names;
    std::vector<Vec2> positions;
    std::map<std::string, int, std::less<>> index_of;
    if (const Entry* nodes = find(*f, "nodes")) read_road_nodes(*nodes, names, positions, index_of);
    std::vector<std::pair<int, int>> links;
    if (const Entry* link_list = find(*f, "links")) read_road_links(*link_list, index_of, links);
    scenario_.mission.roads = RoadNetwork(std::move(names), std::move(positions), std::move(links));
  }

  void read_road_nodes(const Entry& entry, std::vector<std::string>& names,
                       std::vector<Vec2>& positions,
                       std::map<std::string, int, std::less<>>& index_of) {
    remember(entry.path, entry.key_line);
    if (!entry.value.IsMap()) {
      fail(entry, "expected a map of node names to points, got " + describe(entry.value));
      return;
    }
    for (auto it = entry.value.begin(); it != entry.value.end(); ++it) {
      const int key_line = line_of(it->first) > 0 ? line_of(it->first) : entry.line();
      if (!it->first.IsScalar() || it->first.Scalar().empty()) {
        error(key_line, entry.path,
              "a road node name must be a non-empty name, got " + describe(it->first));
        continue;
      }
      const std::string name = it->first.Scalar();
      const Entry node{it->second, child(entry.path, name), key_line};
      if (const auto first = index_of.find(name); first != index_of.end()) {
        error(key_line, node.path, "duplicate road node name '" + name + "'");
        continue;
      }
      Vec2 position = Vec2::Zero();
      // A node whose point is broken keeps its name, so links to it are not also reported.
      if (!read_point(node, position))
        position.setConstant(std::numeric_limits<double>::quiet_NaN());
      index_of.emplace(name, static_cast<int>(names.size()));
      names.push_back(name);
      positions.push_back(position);
    }
  }

  void read_road_links(const Entry& entry, const std::map<std::string, int, std::less<>>& index_of,
                       std::vector<std::pair<int, int>>& links) {
    const auto list = items(entry);
    if (!list) return;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const Entry& link = (*list)[i];
      if (!link.value.IsSequence() || link.value.size() != 2) {
        fail(link, "expected a link [node, node], got " +
                       (link.value.IsSequence() ? "a list of " + std::to_string(link.value.size())
                                                : describe(link.value)));
        continue;
      }
      int ends[2] = {-1, -1};
      for (std::size_t j = 0; j < 2; ++j) {
        const Entry end = item(link, j, link.value[j]);
        std::string name;
        if (!end.value.IsScalar()) {
          fail(end, "expected a road node name, got " + describe(end.value));
          continue;
        }
        name = end.value.Scalar();
        if (const auto found = index_of.find(name); found != index_of.end())
          ends[j] = found->second;
        else
          fail(end, "unknown road node '" + name + "'");
      }
      if (ends[0] < 0 || ends[1] < 0) continue;
      link_file_index_.push_back(i);
      links.emplace_back(ends[0], ends[1]);
    }
  }

  void read_agents(const Entry& entry) {
    const auto list = items(entry);
    if (!list) return;
    for (const Entry& agent_entry : *list) {
      AgentSpec agent;
      AgentTruth truth;
      read_agent(agent_entry, agent, truth);
      scenario_.mission.agents.push_back(std::move(agent));
      scenario_.truth.push_back(truth);
    }
  }

  void read_agent(const Entry& entry, AgentSpec& agent, AgentTruth& truth) {
    const auto f = fields(entry, kAgentKeys, kAgentRequired);
    if (!f) return;
    if (const Entry* id = find(*f, "id")) read_string(*id, agent.id);
    std::optional<AgentKind> kind;
    if (const Entry* kind_entry = find(*f, "kind")) kind = read_kind(*kind_entry);
    if (kind) agent.kind = *kind;
    if (const Entry* motion = find(*f, "motion")) read_motion(*motion, agent.motion);
    if (agent.kind == AgentKind::target) agent.max_speed_mps = 2.0;  // docs/model.md §2
    read_number(*f, "max_speed", agent.max_speed_mps);
    read_number(*f, "accel_sigma", agent.accel_sigma);
    read_number(*f, "c_max", agent.c_max_per_s);
    read_number(*f, "cost_radius", agent.cost_radius_m);
    read_number(*f, "reward", agent.reward);
    read_number(*f, "classification_radius", agent.classification_radius_m);
    read_number(*f, "lambda_max", agent.lambda_max_per_s);
    if (kind) reject_other_kinds_keys(*f, entry.path, *kind);
    if (const Entry* prior = find(*f, "prior")) {
      if (const auto p = fields(*prior, kPriorKeys, kPriorRequired)) {
        read_point(*p, "mean", agent.prior.mean);
        read_number(*p, "sigma", agent.prior.sigma_m);
      }
    }
    if (const Entry* truth_entry = find(*f, "truth")) {
      if (const auto t = fields(*truth_entry, kTruthKeys, kTruthRequired)) {
        read_point(*t, "position", truth.position);
        read_point(*t, "velocity", truth.velocity);
      }
    }
  }

  std::optional<AgentKind> read_kind(const Entry& entry) {
    std::string text;
    if (!read_string(entry, text)) return std::nullopt;
    if (text == "danger") return AgentKind::danger;
    if (text == "target") return AgentKind::target;
    fail(entry, "expected 'danger' or 'target', got " + describe(entry.value));
    return std::nullopt;
  }

  void read_motion(const Entry& entry, MotionKind& motion) {
    std::string text;
    if (!read_string(entry, text)) return;
    if (text == "free")
      motion = MotionKind::free;
    else if (text == "road")
      motion = MotionKind::road;
    else
      fail(entry, "expected 'free' or 'road', got " + describe(entry.value));
  }

  void reject_other_kinds_keys(const Fields& f, const std::string& path, AgentKind kind) {
    const Keys forbidden =
        kind == AgentKind::danger ? Keys(kTargetOnlyKeys) : Keys(kDangerOnlyKeys);
    const char* own = kind == AgentKind::danger ? "a danger" : "a target";
    const char* other = kind == AgentKind::danger ? "targets" : "dangers";
    for (std::string_view key : forbidden) {
      if (const Entry* entry = find(f, key))
        error(
            entry->key_line, entry->path,
            "'" + std::string(key) + "' applies to " + other + " only, and " + path + " is " + own);
    }
  }

  // ---- semantic checks, with lines ----

  // validate_scenario numbers the links it saw; a link dropped for an unknown node shifts them.
  std::string file_path_of(std::string path) const {
    static constexpr std::string_view kLinks = "roads.links[";
    if (path.compare(0, kLinks.size(), kLinks) != 0) return path;
    const std::size_t close = path.find(']', kLinks.size());
    std::size_t index = 0;
    const auto [end, status] =
        std::from_chars(path.data() + kLinks.size(), path.data() + close, index);
    if (status != std::errc() || index >= link_file_index_.size()) return path;
    return std::string(kLinks) + std::to_string(link_file_index_[index]) + path.substr(close);
  }

  // The line of a key path, or of its nearest recorded parent.
  int line_of_path(std::string path) const {
    while (!path.empty()) {
      if (const auto it = lines_.find(path); it != lines_.end()) return it->second;
      const std::size_t cut = path.find_last_of(".[");
      path = cut == std::string::npos ? "" : path.substr(0, cut);
    }
    return 1;
  }

  // Whether `path`, one of its parents or one of its children is in `paths`: a semantic error on
  // a value whose reading already failed would report one mistake twice. Logarithmic, since a
  // hostile file may have tens of thousands of both.
  static bool overlaps(const std::set<std::string, std::less<>>& paths, const std::string& path) {
    for (std::size_t end = 0; end <= path.size(); ++end) {
      const bool boundary = end == path.size() || path[end] == '.' || path[end] == '[';
      if (boundary && paths.count(std::string_view(path).substr(0, end)) > 0) return true;
    }
    for (const char separator : {'.', '['}) {
      const std::string prefix = path + separator;
      const auto it = paths.lower_bound(prefix);
      if (it != paths.end() && it->compare(0, prefix.size(), prefix) == 0) return true;
    }
    return false;
  }

  void add_semantic_errors() {
    std::set<std::string, std::less<>> failed = skipped_paths_;
    for (const ScenarioError& e : errors_) {
      if (!e.key_path.empty()) failed.insert(e.key_path);
    }
    std::vector<ScenarioError> semantic = validate_scenario(scenario_);
    std::vector<ScenarioError> located;
    for (ScenarioError& problem : semantic) {
      problem.key_path = printable(file_path_of(std::move(problem.key_path)));
      problem.reason = printable(problem.reason);
      if (overlaps(failed, problem.key_path)) continue;
      problem.file = file_;
      problem.line = line_of_path(problem.key_path);
      located.push_back(std::move(problem));
    }
    errors_.insert(errors_.end(), located.begin(), located.end());
  }

  std::string file_;
  Scenario scenario_;
  std::vector<ScenarioError> errors_;
  std::map<std::string, int, std::less<>> lines_;
  std::vector<std::size_t> link_file_index_;
  std::size_t total_vertices_ = 0;
  std::set<std::string, std::less<>> skipped_paths_;  // values not read, to keep quiet about
};

}  // namespace

ScenarioLoadResult parse_scenario(const std::string& yaml_text, const std::string& file_name) {
  return YamlScenarioReader(file_name).read(yaml_text);
}

ScenarioLoadResult load_scenario_source(const std::string& source) {
  const std::string prefix = "random:";
  if (source.rfind(prefix, 0) != 0) return load_scenario_file(source);
  const std::string digits = source.substr(prefix.size());
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), seed);
  ScenarioLoadResult result;
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    result.errors.push_back({source, 0, "", "expected random:SEED with SEED a number"});
    return result;
  }
  result.scenario = make_random_world(seed);
  return result;
}

ScenarioLoadResult load_scenario_file(const std::string& path) {
  yaml_reading::FileText file = yaml_reading::read_capped_file(path, "a scenario");
  if (!file.problem.empty()) {
    ScenarioLoadResult result;
    result.errors.push_back({path, 0, "", std::move(file.problem)});
    return result;
  }
  return parse_scenario(file.text, path);
}

}  // namespace aloft
