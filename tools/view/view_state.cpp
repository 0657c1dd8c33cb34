#include "view_state.hpp"

#include "aloft/belief_t.hpp"
#include "aloft/classification_t.hpp"
#include "aloft/command_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "lcm_codec.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <initializer_list>
#include <optional>
#include <utility>

namespace aloft::view {
namespace {

using nlohmann::json;

// Decodes `data` as exactly one T (bus/lcm_codec.hpp); false on any failure.
template <typename T>
bool decode_as(const void* data, std::size_t size, T& message) {
  bus::DecodeResult<T> decoded = bus::decode<T>(data, size);
  if (!decoded) return false;
  message = std::move(*decoded.message);
  return true;
}

bool finite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

bool all_finite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

// Centimetres are plenty for a map; fewer digits make the updates smaller.
double rounded(double value) { return std::round(value * 100.0) / 100.0; }

json points(const std::vector<double>& x, const std::vector<double>& y) {
  json out = json::array();
  for (std::size_t i = 0; i < x.size() && i < y.size(); ++i) {
    out.push_back({rounded(x[i]), rounded(y[i])});
  }
  return out;
}

const char* agent_kind_name(std::int8_t kind) {
  return kind == agent_spec_t::KIND_TARGET ? "target" : "danger";
}

const char* vehicle_mode_name(std::int8_t mode) {
  switch (mode) {
    case vehicle_state_t::MODE_IDLE: return "idle";
    case vehicle_state_t::MODE_FLYING: return "flying";
    case vehicle_state_t::MODE_HOVERING: return "hovering";
    case vehicle_state_t::MODE_CLASSIFYING: return "classifying";
    case vehicle_state_t::MODE_FINISHED: return "finished";
    default: return "unknown";
  }
}

const char* action_kind_name(std::int8_t kind) {
  switch (kind) {
    case plan_action_t::KIND_FLY: return "fly";
    case plan_action_t::KIND_CLASSIFY: return "classify";
    case plan_action_t::KIND_FINISH: return "finish";
    default: return "none";
  }
}

const char* command_action_name(std::int8_t action) {
  switch (action) {
    case command_t::ACTION_FLY: return "fly";
    case command_t::ACTION_HOVER: return "hover";
    case command_t::ACTION_CLASSIFY: return "classify";
    case command_t::ACTION_FINISH: return "finish";
    default: return "unknown";
  }
}

const char* growth_stop_name(std::int32_t stop) {
  switch (stop) {
    case plan_t::GROWTH_FIXED: return "fixed";
    case plan_t::GROWTH_VALUE: return "value";
    case plan_t::GROWTH_BUDGET: return "budget";
    case plan_t::GROWTH_LIMITS: return "limits";
    case plan_t::GROWTH_DEADLINE: return "deadline";
    default: return "unknown";
  }
}

std::optional<json> mission_json(const mission_t& m) {
  // Every number it shows must be finite: a NaN would also make each copy of the same mission
  // look new (NaN != NaN) and start the view over at every message.
  if (!finite({m.duration_s, m.bounds_min_x_m, m.bounds_min_y_m, m.bounds_max_x_m, m.bounds_max_y_m,
               m.vehicle.start_x_m, m.vehicle.start_y_m, m.vehicle.speed_mps,
               m.vehicle.camera_range_m, m.vehicle.camera_fov_rad, m.time_cost_per_s}) ||
      !(m.bounds_max_x_m > m.bounds_min_x_m) || !(m.bounds_max_y_m > m.bounds_min_y_m)) {
    return std::nullopt;
  }
  json obstacles = json::array();
  for (const obstacle_t& o : m.obstacles) {
    if (!all_finite(o.x_m) || !all_finite(o.y_m)) return std::nullopt;
    obstacles.push_back({{"polygon", points(o.x_m, o.y_m)},
                         {"no_fly", o.no_fly != 0},
                         {"blocks_sight", o.blocks_sight != 0}});
  }
  json areas = json::array();
  for (const finish_area_t& a : m.finish_areas) {
    if (!finite({a.min_x_m, a.min_y_m, a.max_x_m, a.max_y_m, a.reward})) return std::nullopt;
    areas.push_back(
        {{"min", {a.min_x_m, a.min_y_m}}, {"max", {a.max_x_m, a.max_y_m}}, {"reward", a.reward}});
  }
  const road_network_t& roads = m.roads;
  if (!all_finite(roads.node_x_m) || !all_finite(roads.node_y_m)) return std::nullopt;
  json links = json::array();
  for (const road_link_t& link : roads.links) {
    if (link.from_node < 0 || link.to_node < 0 || link.from_node >= roads.num_nodes ||
        link.to_node >= roads.num_nodes) {
      return std::nullopt;
    }
    links.push_back({link.from_node, link.to_node});
  }
  json agents = json::array();
  for (const agent_spec_t& a : m.agents) {
    if (!finite({a.cost_radius_m, a.classification_radius_m, a.prior_mean_x_m, a.prior_mean_y_m,
                 a.prior_sigma_m})) {
      return std::nullopt;
    }
    agents.push_back({{"id", a.id},
                      {"kind", agent_kind_name(a.kind)},
                      {"motion", a.motion == agent_spec_t::MOTION_ROAD ? "road" : "free"},
                      {"cost_radius_m", a.cost_radius_m},
                      {"classification_radius_m", a.classification_radius_m},
                      {"prior_mean", {a.prior_mean_x_m, a.prior_mean_y_m}},
                      {"prior_sigma_m", a.prior_sigma_m}});
  }
  return json{{"name", m.name},
              {"duration_s", m.duration_s},
              {"bounds",
               {{"min", {m.bounds_min_x_m, m.bounds_min_y_m}},
                {"max", {m.bounds_max_x_m, m.bounds_max_y_m}}}},
              {"start", {m.vehicle.start_x_m, m.vehicle.start_y_m}},
              {"speed_mps", m.vehicle.speed_mps},
              {"camera_range_m", m.vehicle.camera_range_m},
              {"camera_fov_rad", m.vehicle.camera_fov_rad},
              {"time_cost_per_s", m.time_cost_per_s},
              {"obstacles", obstacles},
              {"finish_areas", areas},
              {"roads", {{"nodes", points(roads.node_x_m, roads.node_y_m)}, {"links", links}}},
              {"agents", agents}};
}

json action_json(const plan_action_t& a) {
  return {{"kind", action_kind_name(a.kind)}, {"node", a.target_node}, {"target", a.target_id}};
}

std::optional<json> plan_json(const plan_t& p) {
  if (!all_finite(p.node_x_m) || !all_finite(p.node_y_m)) return std::nullopt;
  json edges = json::array();
  for (const plan_edge_t& e : p.edges) {
    if (!all_finite(e.x_m) || !all_finite(e.y_m)) return std::nullopt;
    edges.push_back({{"from", e.from_node}, {"to", e.to_node}, {"path", points(e.x_m, e.y_m)}});
  }
  json sequence = json::array();
  for (const plan_action_t& a : p.action_sequence) sequence.push_back(action_json(a));
  return json{{"sequence_id", p.sequence},
              {"sim_time_s", p.sim_time_s},
              {"nodes", points(p.node_x_m, p.node_y_m)},
              {"edges", edges},
              {"chosen", action_json(p.chosen_action)},
              {"actions", sequence},
              {"depth_reached", p.depth_reached},
              {"n_obs", p.n_obs},
              {"n_points", p.n_points},
              {"n_search_particles", p.n_search_particles},
              {"plan_time_ms", p.plan_time_ms},
              {"deadline_ms", p.deadline_ms},
              {"expected_value", p.expected_value},
              {"growth_stop", growth_stop_name(p.growth_stop)},
              {"kept", p.kept != 0}};
}

std::optional<json> belief_json(const belief_t& b, const json& mission) {
  json agents = json::array();
  for (const agent_belief_t& a : b.agents) {
    if (!all_finite(a.x_m) || !all_finite(a.y_m) || !all_finite(a.weight)) return std::nullopt;
    std::string kind = "unknown";
    if (mission.is_object()) {
      for (const json& spec : mission["agents"]) {
        if (spec["id"] == a.agent_id) kind = spec["kind"];
      }
    }
    json samples = json::array();
    for (std::size_t i = 0; i < a.x_m.size(); ++i) {
      samples.push_back({rounded(a.x_m[i]), rounded(a.y_m[i]), a.weight[i]});
    }
    agents.push_back({{"id", a.agent_id},
                      {"kind", kind},
                      {"classified", a.classified != 0},
                      {"particle_count", a.particle_count},
                      {"effective_sample_size", a.effective_sample_size},
                      {"mean", {a.mean_x_m, a.mean_y_m}},
                      {"covariance", {a.covariance_xx_m2, a.covariance_xy_m2, a.covariance_yy_m2}},
                      {"samples", samples}});
  }
  return json{{"sim_time_s", b.sim_time_s}, {"agents", agents}};
}

json status_json(const status_t& s) {
  json threads = json::array();
  for (const thread_status_t& t : s.threads) {
    threads.push_back({{"name", t.name},
                       {"rate_hz", t.rate_hz},
                       {"jitter_p50_ms", t.jitter_p50_ms},
                       {"jitter_p99_ms", t.jitter_p99_ms},
                       {"jitter_max_ms", t.jitter_max_ms},
                       {"overruns", t.overruns}});
  }
  return {{"failsafe_code", s.failsafe_code},
          {"failsafe", s.failsafe_state},
          {"uptime_s", s.uptime_s},
          {"threads", threads},
          {"planner_deadline_ms", s.planner_deadline_ms},
          {"planner_time_used_ms", s.planner_time_used_ms},
          {"planner_depth_reached", s.planner_depth_reached},
          {"planner_replans_skipped", s.planner_replans_skipped},
          {"inbox_drops", s.inbox_drops},
          {"invalid_messages", s.invalid_messages}};
}

// Messages per second over the arrival times kept, 0 with fewer than two.
double rate_hz(const std::vector<std::int64_t>& utimes) {
  if (utimes.size() < 2) return 0.0;
  const double span_s = static_cast<double>(utimes.back() - utimes.front()) * 1e-6;
  return span_s > 0.0 ? static_cast<double>(utimes.size() - 1) / span_s : 0.0;
}

void remember(std::vector<std::int64_t>& utimes, std::int64_t utime, std::size_t keep) {
  utimes.push_back(utime);
  if (utimes.size() > keep) utimes.erase(utimes.begin());
}

}  // namespace

ViewState::ViewState(const ChannelNames& channels) : channels_(channels) {
  for (const std::string& name : channel_names()) health_[name];
}

std::vector<std::string> ViewState::channel_names() const {
  return {channels_.mission,        channels_.vehicle_state, channels_.detections,
          channels_.classification, channels_.command,       channels_.belief,
          channels_.plan,           channels_.status,        channels_.score};
}

bool ViewState::apply(const std::string& channel, const void* data, std::size_t size,
                      std::int64_t utime) {
  const auto found = health_.find(channel);
  if (found == health_.end()) return false;
  ChannelHealth& health = found->second;
  bool decoded = false;
  try {
    decoded = decode(channel, data, size);
  } catch (const std::exception&) {
    // Out of memory decoding a huge message, say: that message is dropped, not the page.
    decoded = false;
  }
  if (!decoded) {
    ++health.invalid;
    ++invalid_total_;
    return false;
  }
  ++health.messages;
  health.last_utime = utime;
  remember(health.recent_utimes, utime, kRateWindow);
  if (channel == channels_.plan) {
    ++plans_;
    remember(plan_utimes_, utime, kRateWindow);
  }
  ++sequence_;
  return true;
}

bool ViewState::decode(const std::string& channel, const void* data, std::size_t size) {
  if (channel == channels_.mission) {
    mission_t m;
    if (!decode_as(data, size, m)) return false;
    std::optional<json> mission = mission_json(m);
    if (!mission) return false;
    // The ground station sends its mission again and again (a daemon started late hears it);
    // only a mission that differs in content is a new one.
    if (*mission != mission_) {
      ++mission_id_;
      track_.clear();
      classified_ = json::array();
      plan_ = json();
      belief_ = json();
      score_ = json();
      last_sim_time_s_ = -1.0;
    }
    mission_ = std::move(*mission);
    return true;
  }
  if (channel == channels_.vehicle_state) {
    vehicle_state_t v;
    if (!decode_as(data, size, v) ||
        !finite({v.sim_time_s, v.x_m, v.y_m, v.vx_mps, v.vy_mps, v.camera_heading_rad})) {
      return false;
    }
    if (v.sim_time_s < last_sim_time_s_) {  // the simulator started over
      track_.clear();
      classified_ = json::array();
    }
    last_sim_time_s_ = v.sim_time_s;
    add_track_point(v.x_m, v.y_m);
    vehicle_ = {{"sim_time_s", v.sim_time_s},        {"position", {v.x_m, v.y_m}},
                {"velocity", {v.vx_mps, v.vy_mps}},  {"camera_heading_rad", v.camera_heading_rad},
                {"mode", vehicle_mode_name(v.mode)}, {"episode_over", v.episode_over != 0}};
    return true;
  }
  if (channel == channels_.detections) {
    detections_t d;
    if (!decode_as(data, size, d) || !finite({d.camera_x_m, d.camera_y_m, d.camera_heading_rad,
                                              d.camera_fov_rad, d.camera_range_m})) {
      return false;
    }
    json seen = json::array();
    for (const detection_t& detection : d.detections) {
      if (!finite({detection.x_m, detection.y_m})) return false;
      seen.push_back({{"id", detection.agent_id}, {"position", {detection.x_m, detection.y_m}}});
    }
    camera_ = {{"sim_time_s", d.sim_time_s},          {"position", {d.camera_x_m, d.camera_y_m}},
               {"heading_rad", d.camera_heading_rad}, {"fov_rad", d.camera_fov_rad},
               {"range_m", d.camera_range_m},         {"detections", seen}};
    return true;
  }
  if (channel == channels_.classification) {
    classification_t c;
    if (!decode_as(data, size, c)) return false;
    if (std::find(classified_.begin(), classified_.end(), c.target_id) == classified_.end()) {
      classified_.push_back(c.target_id);
    }
    return true;
  }
  if (channel == channels_.command) {
    command_t c;
    if (!decode_as(data, size, c)) return false;
    json waypoints = json::array();
    for (const waypoint_t& w : c.waypoints) {
      if (!finite({w.x_m, w.y_m})) return false;
      waypoints.push_back({rounded(w.x_m), rounded(w.y_m)});
    }
    command_ = {{"sequence_id", c.sequence},
                {"action", command_action_name(c.action)},
                {"waypoints", waypoints},
                {"camera_heading_rad", c.camera_heading_rad},
                {"target", c.target_id}};
    return true;
  }
  if (channel == channels_.belief) {
    belief_t b;
    if (!decode_as(data, size, b)) return false;
    std::optional<json> belief = belief_json(b, mission_);
    if (!belief) return false;
    belief_ = std::move(*belief);
    return true;
  }
  if (channel == channels_.plan) {
    plan_t p;
    if (!decode_as(data, size, p)) return false;
    std::optional<json> plan = plan_json(p);
    if (!plan) return false;
    plan_ = std::move(*plan);
    return true;
  }
  if (channel == channels_.status) {
    status_t s;
    if (!decode_as(data, size, s)) return false;
    status_ = status_json(s);
    return true;
  }
  if (channel == channels_.score) {
    score_t s;
    if (!decode_as(data, size, s) ||
        !finite({s.value, s.time_cost, s.danger_cost, s.classification_reward, s.finish_reward})) {
      return false;
    }
    score_ = {{"sim_time_s", s.sim_time_s},
              {"value", s.value},
              {"time_cost", s.time_cost},
              {"danger_cost", s.danger_cost},
              {"classification_reward", s.classification_reward},
              {"finish_reward", s.finish_reward},
              {"classified_targets", s.classified_targets},
              {"finished", s.finished != 0},
              {"refused_commands", s.refused_commands}};
    return true;
  }
  return false;
}

void ViewState::add_track_point(double x, double y) {
  if (!track_.empty()) {
    const auto& last = track_.back();
    if (std::hypot(x - last[0], y - last[1]) < 0.5) return;  // hovering adds nothing to see
  }
  track_.push_back({rounded(x), rounded(y)});
  if (track_.size() > kTrackPoints) {
    // Thin the older half to every second point: the shape stays, the size stays bounded.
    std::vector<std::array<double, 2>> thinned;
    const std::size_t half = track_.size() / 2;
    for (std::size_t i = 0; i < half; i += 2) thinned.push_back(track_[i]);
    thinned.insert(thinned.end(), track_.begin() + static_cast<std::ptrdiff_t>(half), track_.end());
    track_ = std::move(thinned);
  }
}

void ViewState::clear() { *this = ViewState(channels_); }

json ViewState::health(std::int64_t now_utime) const {
  json channels = json::object();
  for (const auto& [name, h] : health_) {
    channels[name] = {
        {"messages", h.messages},
        {"invalid", h.invalid},
        {"rate_hz", rate_hz(h.recent_utimes)},
        {"age_s",
         h.last_utime < 0 ? json() : json(static_cast<double>(now_utime - h.last_utime) * 1e-6)}};
  }
  return {{"channels", channels},
          {"invalid_messages", invalid_total_},
          {"plans", plans_},
          {"plans_per_s", rate_hz(plan_utimes_)}};
}

json ViewState::update(std::int64_t now_utime) const {
  json track = json::array();
  for (const auto& p : track_) track.push_back({p[0], p[1]});
  return {{"sequence", sequence_}, {"mission_id", mission_id_}, {"vehicle", vehicle_},
          {"track", track},        {"camera", camera_},         {"belief", belief_},
          {"plan", plan_},         {"command", command_},       {"status", status_},
          {"score", score_},       {"classified", classified_}, {"health", health(now_utime)}};
}

json ViewState::state(std::int64_t now_utime) const {
  json out = update(now_utime);
  out["mission"] = mission_;
  return out;
}

std::string serialised(const nlohmann::json& document) {
  return document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace aloft::view
