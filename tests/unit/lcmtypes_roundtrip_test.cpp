// Round trips and hostile input for every generated LCM type (lcmtypes/*.lcm): every field survives
// encode/decode, and truncated, garbage, wrong-fingerprint and forged-count buffers fail cleanly
// (decode < 0, no exception, no out-of-bounds access under ASan).
#include "aloft/agent_belief_t.hpp"
#include "aloft/agent_spec_t.hpp"
#include "aloft/belief_t.hpp"
#include "aloft/classification_t.hpp"
#include "aloft/command_t.hpp"
#include "aloft/core/random.hpp"
#include "aloft/detection_t.hpp"
#include "aloft/detections_t.hpp"
#include "aloft/finish_area_t.hpp"
#include "aloft/mavlink_status_t.hpp"
#include "aloft/mission_t.hpp"
#include "aloft/obstacle_t.hpp"
#include "aloft/plan_action_t.hpp"
#include "aloft/plan_edge_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/planning/plan.hpp"
#include "aloft/road_link_t.hpp"
#include "aloft/road_network_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/sensor_spec_t.hpp"
#include "aloft/sim/command.hpp"
#include "aloft/status_t.hpp"
#include "aloft/thread_status_t.hpp"
#include "aloft/vehicle_spec_t.hpp"
#include "aloft/vehicle_state_t.hpp"
#include "aloft/waypoint_t.hpp"
#include "aloft/world/scenario.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace aloft {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Hands out values that are all different from each other and from a default-constructed field,
// so a field that is dropped, swapped with another or left at zero shows up in the comparison.
class Distinct {
 public:
  double real() {
    ++count_;
    return (count_ % 2 == 0 ? 1.0 : -1.0) * (0.375 + 1.75 * count_);
  }
  std::int32_t int32() { return 1000 + ++count_; }
  std::int64_t int64() { return 0x100000000LL + ++count_; }  // needs more than 32 bits
  std::string text(const std::string& stem) { return stem + "-" + std::to_string(++count_); }

 private:
  int count_ = 0;
};

// --- samples: every field set, every variable array with more than one element ---------------

std::vector<double> reals(Distinct& d, int n) {
  std::vector<double> values;
  for (int i = 0; i < n; ++i) values.push_back(d.real());
  return values;
}

vehicle_spec_t sample_vehicle_spec(Distinct& d) {
  vehicle_spec_t m;
  m.start_x_m = d.real();
  m.start_y_m = d.real();
  m.speed_mps = d.real();
  m.camera_range_m = d.real();
  m.camera_fov_rad = d.real();
  return m;
}

sensor_spec_t sample_sensor_spec(Distinct& d) {
  sensor_spec_t m;
  m.rate_hz = d.real();
  m.p_max = d.real();
  m.alpha_per_m = d.real();
  m.epsilon = d.real();
  m.beta = d.real();
  m.gamma = d.real();
  return m;
}

obstacle_t sample_obstacle(Distinct& d, bool no_fly) {
  obstacle_t m;
  m.num_vertices = 4;
  m.x_m = reals(d, 4);
  m.y_m = reals(d, 4);
  m.no_fly = no_fly;
  m.blocks_sight = !no_fly;
  return m;
}

finish_area_t sample_finish_area(Distinct& d) {
  finish_area_t m;
  m.min_x_m = d.real();
  m.min_y_m = d.real();
  m.max_x_m = d.real();
  m.max_y_m = d.real();
  m.reward = d.real();
  return m;
}

road_link_t sample_road_link(Distinct& d) {
  road_link_t m;
  m.from_node = d.int32();
  m.to_node = d.int32();
  return m;
}

road_network_t sample_road_network(Distinct& d) {
  road_network_t m;
  m.num_nodes = 3;
  m.node_names = {d.text("node"), d.text("node"), d.text("node")};
  m.node_x_m = reals(d, 3);
  m.node_y_m = reals(d, 3);
  m.num_links = 2;
  m.links = {sample_road_link(d), sample_road_link(d)};
  return m;
}

agent_spec_t sample_agent_spec(Distinct& d, bool target) {
  agent_spec_t m;
  m.id = d.text("agent");
  m.kind = target ? agent_spec_t::KIND_TARGET : agent_spec_t::KIND_DANGER;
  m.motion = target ? agent_spec_t::MOTION_FREE : agent_spec_t::MOTION_ROAD;
  m.max_speed_mps = d.real();
  m.accel_sigma_mps2 = d.real();
  m.c_max_per_s = d.real();
  m.cost_radius_m = d.real();
  m.reward = d.real();
  m.classification_radius_m = d.real();
  m.lambda_max_per_s = d.real();
  m.prior_mean_x_m = d.real();
  m.prior_mean_y_m = d.real();
  m.prior_sigma_m = d.real();
  return m;
}

mission_t sample_mission(Distinct& d) {
  mission_t m;
  m.utime = d.int64();
  m.format_version = d.int32();
  m.name = "harbour-patrol \xc3\xa9";  // UTF-8 passes through as bytes
  m.duration_s = d.real();
  m.bounds_min_x_m = d.real();
  m.bounds_min_y_m = d.real();
  m.bounds_max_x_m = d.real();
  m.bounds_max_y_m = d.real();
  m.vehicle = sample_vehicle_spec(d);
  m.time_cost_per_s = d.real();
  m.sensor = sample_sensor_spec(d);
  m.num_obstacles = 2;
  m.obstacles = {sample_obstacle(d, true), sample_obstacle(d, false)};
  m.num_finish_areas = 2;
  m.finish_areas = {sample_finish_area(d), sample_finish_area(d)};
  m.roads = sample_road_network(d);
  m.num_agents = 2;
  m.agents = {sample_agent_spec(d, false), sample_agent_spec(d, true)};
  return m;
}

vehicle_state_t sample_vehicle_state(Distinct& d) {
  vehicle_state_t m;
  m.utime = d.int64();
  m.sim_time_s = d.real();
  m.x_m = d.real();
  m.y_m = d.real();
  m.vx_mps = d.real();
  m.vy_mps = d.real();
  m.camera_heading_rad = d.real();
  m.mode = vehicle_state_t::MODE_CLASSIFYING;
  m.episode_over = true;
  return m;
}

detection_t sample_detection(Distinct& d) {
  detection_t m;
  m.agent_id = d.text("agent");
  m.x_m = d.real();
  m.y_m = d.real();
  return m;
}

detections_t sample_detections(Distinct& d) {
  detections_t m;
  m.utime = d.int64();
  m.sim_time_s = d.real();
  m.camera_x_m = d.real();
  m.camera_y_m = d.real();
  m.camera_heading_rad = d.real();
  m.camera_fov_rad = d.real();
  m.camera_range_m = d.real();
  m.num_detections = 2;
  m.detections = {sample_detection(d), sample_detection(d)};
  return m;
}

classification_t sample_classification(Distinct& d) {
  classification_t m;
  m.utime = d.int64();
  m.target_id = d.text("target");
  m.sim_time_s = d.real();
  return m;
}

waypoint_t sample_waypoint(Distinct& d) {
  waypoint_t m;
  m.x_m = d.real();
  m.y_m = d.real();
  return m;
}

command_t sample_command(Distinct& d) {
  command_t m;
  m.utime = d.int64();
  m.sequence = d.int64();
  m.action = command_t::ACTION_CLASSIFY;
  m.num_waypoints = 3;
  m.waypoints = {sample_waypoint(d), sample_waypoint(d), sample_waypoint(d)};
  m.camera_heading_rad = d.real();
  m.target_id = d.text("target");
  return m;
}

agent_belief_t sample_agent_belief(Distinct& d, bool classified) {
  agent_belief_t m;
  m.agent_id = d.text("agent");
  m.particle_count = d.int32();
  m.effective_sample_size = d.real();
  m.classified = classified;
  m.num_samples = 3;
  m.x_m = reals(d, 3);
  m.y_m = reals(d, 3);
  m.weight = reals(d, 3);
  m.mean_x_m = d.real();
  m.mean_y_m = d.real();
  m.covariance_xx_m2 = d.real();
  m.covariance_xy_m2 = d.real();
  m.covariance_yy_m2 = d.real();
  return m;
}

belief_t sample_belief(Distinct& d) {
  belief_t m;
  m.utime = d.int64();
  m.sim_time_s = d.real();
  m.num_agents = 2;
  m.agents = {sample_agent_belief(d, true), sample_agent_belief(d, false)};
  return m;
}

plan_action_t sample_plan_action(Distinct& d, std::int8_t kind) {
  plan_action_t m;
  m.kind = kind;
  m.target_node = d.int32();
  m.target_id = d.text("target");
  return m;
}

plan_edge_t sample_plan_edge(Distinct& d) {
  plan_edge_t m;
  m.from_node = d.int32();
  m.to_node = d.int32();
  m.length_m = d.real();
  m.num_vertices = 3;
  m.x_m = reals(d, 3);
  m.y_m = reals(d, 3);
  return m;
}

plan_t sample_plan(Distinct& d) {
  plan_t m;
  m.utime = d.int64();
  m.sequence = d.int64();
  m.sim_time_s = d.real();
  m.num_nodes = 3;
  m.node_x_m = reals(d, 3);
  m.node_y_m = reals(d, 3);
  m.num_edges = 2;
  m.edges = {sample_plan_edge(d), sample_plan_edge(d)};
  m.chosen_action = sample_plan_action(d, plan_action_t::KIND_FLY);
  m.num_actions = 2;
  m.action_sequence = {sample_plan_action(d, plan_action_t::KIND_CLASSIFY),
                       sample_plan_action(d, plan_action_t::KIND_FINISH)};
  m.depth_reached = d.int32();
  m.nodes_expanded = d.int64();
  m.point_utility_evaluations = d.int64();
  m.simulation_steps = d.int64();
  m.plan_time_ms = d.real();
  m.deadline_ms = d.real();
  m.expected_value = d.real();
  m.n_points = d.int32();
  m.n_obs = d.int32();
  m.n_search_particles = d.int32();
  m.n_selection_particles = d.int32();
  m.iterations = d.int32();
  m.growth_stop = plan_t::GROWTH_DEADLINE;
  m.price_per_s = d.real();
  m.declined_gain = d.real();
  m.declined_cost_ms = d.real();
  m.has_continuation = true;
  m.continue_value = d.real();
  m.kept = true;
  return m;
}

thread_status_t sample_thread_status(Distinct& d) {
  thread_status_t m;
  m.name = d.text("thread");
  m.rate_hz = d.real();
  m.jitter_p50_ms = d.real();
  m.jitter_p99_ms = d.real();
  m.jitter_max_ms = d.real();
  m.overruns = d.int64();
  return m;
}

status_t sample_status(Distinct& d) {
  status_t m;
  m.utime = d.int64();
  m.num_threads = 3;
  m.threads = {sample_thread_status(d), sample_thread_status(d), sample_thread_status(d)};
  m.planner_deadline_ms = d.real();
  m.planner_time_used_ms = d.real();
  m.planner_depth_reached = d.int32();
  m.inbox_drops = d.int64();
  m.invalid_messages = d.int64();
  m.failsafe_code = status_t::FAILSAFE_VEHICLE_STALE;
  m.failsafe_state = d.text("vehicle state stale");
  m.uptime_s = d.real();
  m.planner_n_obs = d.int32();
  m.planner_n_search_particles = d.int32();
  m.planner_n_points = d.int32();
  m.planner_plan_kept = true;
  m.planner_growth_stop = plan_t::GROWTH_BUDGET;
  m.planner_replans_skipped = d.int64();
  m.oversized_messages = d.int64();
  m.input_failures = d.int64();
  m.implausible_vehicle_states = d.int64();
  m.missions_held_off = d.int64();
  m.missions_installed = d.int64();
  return m;
}

score_t sample_score(Distinct& d) {
  score_t m;
  m.utime = d.int64();
  m.sim_time_s = d.real();
  m.value = d.real();
  m.time_cost = d.real();
  m.danger_cost = d.real();
  m.classification_reward = d.real();
  m.finish_reward = d.real();
  m.classified_targets = d.int32();
  m.finished = true;
  m.refused_commands = d.int64();
  return m;
}

mavlink_status_t sample_mavlink_status(Distinct& d) {
  mavlink_status_t m;
  m.utime = d.int64();
  m.link = d.text("udp:0.0.0.0:14540, peer 127.0.0.1");
  m.vehicle_heard = true;
  m.autopilot = d.text("px4");
  m.armed = true;
  m.offboard = true;
  m.vehicle_mode = d.text("OFFBOARD");
  m.bridge_state = d.text("following");
  m.setpoint_rate_hz = d.real();
  m.telemetry_age_s = d.real();
  m.command_age_s = d.real();
  m.frames_received = d.int64();
  m.frames_sent = d.int64();
  m.garbage_bytes = d.int64();
  m.truncated_bytes = d.int64();
  m.bad_checksum = d.int64();
  m.unknown_id = d.int64();
  m.unhandled_message = d.int64();
  m.mavlink1 = d.int64();
  m.unsupported_flags = d.int64();
  m.unsigned_refused = d.int64();
  m.bad_signature = d.int64();
  m.replayed = d.int64();
  m.commands_refused = d.int64();
  m.setpoints_sent = d.int64();
  m.telemetry_refused = d.int64();
  return m;
}

// One sample per type, for the typed tests below.
template <typename Message>
Message sample();
#define ALOFT_SAMPLE(type, ...) \
  template <>                   \
  type sample<type>() {         \
    Distinct d;                 \
    return __VA_ARGS__;         \
  }
ALOFT_SAMPLE(vehicle_spec_t, sample_vehicle_spec(d))
ALOFT_SAMPLE(sensor_spec_t, sample_sensor_spec(d))
ALOFT_SAMPLE(obstacle_t, sample_obstacle(d, true))
ALOFT_SAMPLE(finish_area_t, sample_finish_area(d))
ALOFT_SAMPLE(road_link_t, sample_road_link(d))
ALOFT_SAMPLE(road_network_t, sample_road_network(d))
ALOFT_SAMPLE(agent_spec_t, sample_agent_spec(d, true))
ALOFT_SAMPLE(mission_t, sample_mission(d))
ALOFT_SAMPLE(vehicle_state_t, sample_vehicle_state(d))
ALOFT_SAMPLE(detection_t, sample_detection(d))
ALOFT_SAMPLE(detections_t, sample_detections(d))
ALOFT_SAMPLE(classification_t, sample_classification(d))
ALOFT_SAMPLE(waypoint_t, sample_waypoint(d))
ALOFT_SAMPLE(command_t, sample_command(d))
ALOFT_SAMPLE(agent_belief_t, sample_agent_belief(d, true))
ALOFT_SAMPLE(belief_t, sample_belief(d))
ALOFT_SAMPLE(plan_action_t, sample_plan_action(d, plan_action_t::KIND_CLASSIFY))
ALOFT_SAMPLE(plan_edge_t, sample_plan_edge(d))
ALOFT_SAMPLE(plan_t, sample_plan(d))
ALOFT_SAMPLE(thread_status_t, sample_thread_status(d))
ALOFT_SAMPLE(status_t, sample_status(d))
ALOFT_SAMPLE(score_t, sample_score(d))
ALOFT_SAMPLE(mavlink_status_t, sample_mavlink_status(d))
#undef ALOFT_SAMPLE

// --- field-by-field comparison ---------------------------------------------------------------

#define ALOFT_EXPECT_FIELD(field) EXPECT_EQ(expected.field, actual.field) << #field

template <typename Message>
void expect_same_array(const std::vector<Message>& expected, const std::vector<Message>& actual);

void expect_same(const vehicle_spec_t& expected, const vehicle_spec_t& actual) {
  ALOFT_EXPECT_FIELD(start_x_m);
  ALOFT_EXPECT_FIELD(start_y_m);
  ALOFT_EXPECT_FIELD(speed_mps);
  ALOFT_EXPECT_FIELD(camera_range_m);
  ALOFT_EXPECT_FIELD(camera_fov_rad);
}

void expect_same(const sensor_spec_t& expected, const sensor_spec_t& actual) {
  ALOFT_EXPECT_FIELD(rate_hz);
  ALOFT_EXPECT_FIELD(p_max);
  ALOFT_EXPECT_FIELD(alpha_per_m);
  ALOFT_EXPECT_FIELD(epsilon);
  ALOFT_EXPECT_FIELD(beta);
  ALOFT_EXPECT_FIELD(gamma);
}

void expect_same(const obstacle_t& expected, const obstacle_t& actual) {
  ALOFT_EXPECT_FIELD(num_vertices);
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
  ALOFT_EXPECT_FIELD(no_fly);
  ALOFT_EXPECT_FIELD(blocks_sight);
}

void expect_same(const finish_area_t& expected, const finish_area_t& actual) {
  ALOFT_EXPECT_FIELD(min_x_m);
  ALOFT_EXPECT_FIELD(min_y_m);
  ALOFT_EXPECT_FIELD(max_x_m);
  ALOFT_EXPECT_FIELD(max_y_m);
  ALOFT_EXPECT_FIELD(reward);
}

void expect_same(const road_link_t& expected, const road_link_t& actual) {
  ALOFT_EXPECT_FIELD(from_node);
  ALOFT_EXPECT_FIELD(to_node);
}

void expect_same(const road_network_t& expected, const road_network_t& actual) {
  ALOFT_EXPECT_FIELD(num_nodes);
  ALOFT_EXPECT_FIELD(node_names);
  ALOFT_EXPECT_FIELD(node_x_m);
  ALOFT_EXPECT_FIELD(node_y_m);
  ALOFT_EXPECT_FIELD(num_links);
  expect_same_array(expected.links, actual.links);
}

void expect_same(const agent_spec_t& expected, const agent_spec_t& actual) {
  ALOFT_EXPECT_FIELD(id);
  ALOFT_EXPECT_FIELD(kind);
  ALOFT_EXPECT_FIELD(motion);
  ALOFT_EXPECT_FIELD(max_speed_mps);
  ALOFT_EXPECT_FIELD(accel_sigma_mps2);
  ALOFT_EXPECT_FIELD(c_max_per_s);
  ALOFT_EXPECT_FIELD(cost_radius_m);
  ALOFT_EXPECT_FIELD(reward);
  ALOFT_EXPECT_FIELD(classification_radius_m);
  ALOFT_EXPECT_FIELD(lambda_max_per_s);
  ALOFT_EXPECT_FIELD(prior_mean_x_m);
  ALOFT_EXPECT_FIELD(prior_mean_y_m);
  ALOFT_EXPECT_FIELD(prior_sigma_m);
}

void expect_same(const mission_t& expected, const mission_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(format_version);
  ALOFT_EXPECT_FIELD(name);
  ALOFT_EXPECT_FIELD(duration_s);
  ALOFT_EXPECT_FIELD(bounds_min_x_m);
  ALOFT_EXPECT_FIELD(bounds_min_y_m);
  ALOFT_EXPECT_FIELD(bounds_max_x_m);
  ALOFT_EXPECT_FIELD(bounds_max_y_m);
  expect_same(expected.vehicle, actual.vehicle);
  ALOFT_EXPECT_FIELD(time_cost_per_s);
  expect_same(expected.sensor, actual.sensor);
  ALOFT_EXPECT_FIELD(num_obstacles);
  expect_same_array(expected.obstacles, actual.obstacles);
  ALOFT_EXPECT_FIELD(num_finish_areas);
  expect_same_array(expected.finish_areas, actual.finish_areas);
  expect_same(expected.roads, actual.roads);
  ALOFT_EXPECT_FIELD(num_agents);
  expect_same_array(expected.agents, actual.agents);
}

void expect_same(const vehicle_state_t& expected, const vehicle_state_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sim_time_s);
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
  ALOFT_EXPECT_FIELD(vx_mps);
  ALOFT_EXPECT_FIELD(vy_mps);
  ALOFT_EXPECT_FIELD(camera_heading_rad);
  ALOFT_EXPECT_FIELD(mode);
  ALOFT_EXPECT_FIELD(episode_over);
}

void expect_same(const detection_t& expected, const detection_t& actual) {
  ALOFT_EXPECT_FIELD(agent_id);
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
}

void expect_same(const detections_t& expected, const detections_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sim_time_s);
  ALOFT_EXPECT_FIELD(camera_x_m);
  ALOFT_EXPECT_FIELD(camera_y_m);
  ALOFT_EXPECT_FIELD(camera_heading_rad);
  ALOFT_EXPECT_FIELD(camera_fov_rad);
  ALOFT_EXPECT_FIELD(camera_range_m);
  ALOFT_EXPECT_FIELD(num_detections);
  expect_same_array(expected.detections, actual.detections);
}

void expect_same(const classification_t& expected, const classification_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(target_id);
  ALOFT_EXPECT_FIELD(sim_time_s);
}

void expect_same(const waypoint_t& expected, const waypoint_t& actual) {
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
}

void expect_same(const command_t& expected, const command_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sequence);
  ALOFT_EXPECT_FIELD(action);
  ALOFT_EXPECT_FIELD(num_waypoints);
  expect_same_array(expected.waypoints, actual.waypoints);
  ALOFT_EXPECT_FIELD(camera_heading_rad);
  ALOFT_EXPECT_FIELD(target_id);
}

void expect_same(const agent_belief_t& expected, const agent_belief_t& actual) {
  ALOFT_EXPECT_FIELD(agent_id);
  ALOFT_EXPECT_FIELD(particle_count);
  ALOFT_EXPECT_FIELD(effective_sample_size);
  ALOFT_EXPECT_FIELD(classified);
  ALOFT_EXPECT_FIELD(num_samples);
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
  ALOFT_EXPECT_FIELD(weight);
  ALOFT_EXPECT_FIELD(mean_x_m);
  ALOFT_EXPECT_FIELD(mean_y_m);
  ALOFT_EXPECT_FIELD(covariance_xx_m2);
  ALOFT_EXPECT_FIELD(covariance_xy_m2);
  ALOFT_EXPECT_FIELD(covariance_yy_m2);
}

void expect_same(const belief_t& expected, const belief_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sim_time_s);
  ALOFT_EXPECT_FIELD(num_agents);
  expect_same_array(expected.agents, actual.agents);
}

void expect_same(const plan_action_t& expected, const plan_action_t& actual) {
  ALOFT_EXPECT_FIELD(kind);
  ALOFT_EXPECT_FIELD(target_node);
  ALOFT_EXPECT_FIELD(target_id);
}

void expect_same(const plan_edge_t& expected, const plan_edge_t& actual) {
  ALOFT_EXPECT_FIELD(from_node);
  ALOFT_EXPECT_FIELD(to_node);
  ALOFT_EXPECT_FIELD(length_m);
  ALOFT_EXPECT_FIELD(num_vertices);
  ALOFT_EXPECT_FIELD(x_m);
  ALOFT_EXPECT_FIELD(y_m);
}

void expect_same(const plan_t& expected, const plan_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sequence);
  ALOFT_EXPECT_FIELD(sim_time_s);
  ALOFT_EXPECT_FIELD(num_nodes);
  ALOFT_EXPECT_FIELD(node_x_m);
  ALOFT_EXPECT_FIELD(node_y_m);
  ALOFT_EXPECT_FIELD(num_edges);
  expect_same_array(expected.edges, actual.edges);
  expect_same(expected.chosen_action, actual.chosen_action);
  ALOFT_EXPECT_FIELD(num_actions);
  expect_same_array(expected.action_sequence, actual.action_sequence);
  ALOFT_EXPECT_FIELD(depth_reached);
  ALOFT_EXPECT_FIELD(nodes_expanded);
  ALOFT_EXPECT_FIELD(point_utility_evaluations);
  ALOFT_EXPECT_FIELD(simulation_steps);
  ALOFT_EXPECT_FIELD(plan_time_ms);
  ALOFT_EXPECT_FIELD(deadline_ms);
  ALOFT_EXPECT_FIELD(expected_value);
  ALOFT_EXPECT_FIELD(n_points);
  ALOFT_EXPECT_FIELD(n_obs);
  ALOFT_EXPECT_FIELD(n_search_particles);
  ALOFT_EXPECT_FIELD(n_selection_particles);
  ALOFT_EXPECT_FIELD(iterations);
  ALOFT_EXPECT_FIELD(growth_stop);
  ALOFT_EXPECT_FIELD(price_per_s);
  ALOFT_EXPECT_FIELD(declined_gain);
  ALOFT_EXPECT_FIELD(declined_cost_ms);
  ALOFT_EXPECT_FIELD(has_continuation);
  ALOFT_EXPECT_FIELD(continue_value);
  ALOFT_EXPECT_FIELD(kept);
}

void expect_same(const thread_status_t& expected, const thread_status_t& actual) {
  ALOFT_EXPECT_FIELD(name);
  ALOFT_EXPECT_FIELD(rate_hz);
  ALOFT_EXPECT_FIELD(jitter_p50_ms);
  ALOFT_EXPECT_FIELD(jitter_p99_ms);
  ALOFT_EXPECT_FIELD(jitter_max_ms);
  ALOFT_EXPECT_FIELD(overruns);
}

void expect_same(const status_t& expected, const status_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(num_threads);
  expect_same_array(expected.threads, actual.threads);
  ALOFT_EXPECT_FIELD(planner_deadline_ms);
  ALOFT_EXPECT_FIELD(planner_time_used_ms);
  ALOFT_EXPECT_FIELD(planner_depth_reached);
  ALOFT_EXPECT_FIELD(inbox_drops);
  ALOFT_EXPECT_FIELD(invalid_messages);
  ALOFT_EXPECT_FIELD(failsafe_code);
  ALOFT_EXPECT_FIELD(failsafe_state);
  ALOFT_EXPECT_FIELD(uptime_s);
  ALOFT_EXPECT_FIELD(planner_n_obs);
  ALOFT_EXPECT_FIELD(planner_n_search_particles);
  ALOFT_EXPECT_FIELD(planner_n_points);
  ALOFT_EXPECT_FIELD(planner_plan_kept);
  ALOFT_EXPECT_FIELD(planner_growth_stop);
  ALOFT_EXPECT_FIELD(planner_replans_skipped);
  ALOFT_EXPECT_FIELD(oversized_messages);
  ALOFT_EXPECT_FIELD(input_failures);
  ALOFT_EXPECT_FIELD(implausible_vehicle_states);
  ALOFT_EXPECT_FIELD(missions_held_off);
  ALOFT_EXPECT_FIELD(missions_installed);
}

void expect_same(const score_t& expected, const score_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(sim_time_s);
  ALOFT_EXPECT_FIELD(value);
  ALOFT_EXPECT_FIELD(time_cost);
  ALOFT_EXPECT_FIELD(danger_cost);
  ALOFT_EXPECT_FIELD(classification_reward);
  ALOFT_EXPECT_FIELD(finish_reward);
  ALOFT_EXPECT_FIELD(classified_targets);
  ALOFT_EXPECT_FIELD(finished);
  ALOFT_EXPECT_FIELD(refused_commands);
}

void expect_same(const mavlink_status_t& expected, const mavlink_status_t& actual) {
  ALOFT_EXPECT_FIELD(utime);
  ALOFT_EXPECT_FIELD(link);
  ALOFT_EXPECT_FIELD(vehicle_heard);
  ALOFT_EXPECT_FIELD(autopilot);
  ALOFT_EXPECT_FIELD(armed);
  ALOFT_EXPECT_FIELD(offboard);
  ALOFT_EXPECT_FIELD(vehicle_mode);
  ALOFT_EXPECT_FIELD(bridge_state);
  ALOFT_EXPECT_FIELD(setpoint_rate_hz);
  ALOFT_EXPECT_FIELD(telemetry_age_s);
  ALOFT_EXPECT_FIELD(command_age_s);
  ALOFT_EXPECT_FIELD(frames_received);
  ALOFT_EXPECT_FIELD(frames_sent);
  ALOFT_EXPECT_FIELD(garbage_bytes);
  ALOFT_EXPECT_FIELD(truncated_bytes);
  ALOFT_EXPECT_FIELD(bad_checksum);
  ALOFT_EXPECT_FIELD(unknown_id);
  ALOFT_EXPECT_FIELD(unhandled_message);
  ALOFT_EXPECT_FIELD(mavlink1);
  ALOFT_EXPECT_FIELD(unsupported_flags);
  ALOFT_EXPECT_FIELD(unsigned_refused);
  ALOFT_EXPECT_FIELD(bad_signature);
  ALOFT_EXPECT_FIELD(replayed);
  ALOFT_EXPECT_FIELD(commands_refused);
  ALOFT_EXPECT_FIELD(setpoints_sent);
  ALOFT_EXPECT_FIELD(telemetry_refused);
}

#undef ALOFT_EXPECT_FIELD

template <typename Message>
void expect_same_array(const std::vector<Message>& expected, const std::vector<Message>& actual) {
  ASSERT_EQ(expected.size(), actual.size()) << Message::getTypeName();
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(std::string(Message::getTypeName()) + "[" + std::to_string(i) + "]");
    expect_same(expected[i], actual[i]);
  }
}

// --- helpers ---------------------------------------------------------------------------------

template <typename Message>
Bytes encode(const Message& message) {
  Bytes bytes(static_cast<std::size_t>(message.getEncodedSize()));
  const int written = message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  EXPECT_EQ(written, static_cast<int>(bytes.size())) << Message::getTypeName();
  return bytes;
}

// Decodes the first `length` bytes into a fresh message; any exception is a test failure.
template <typename Message>
int decode(const Bytes& bytes, std::size_t length) {
  Message message;
  int result = -1;
  EXPECT_NO_THROW(result = message.decode(bytes.data(), 0, static_cast<int>(length)))
      << Message::getTypeName() << ", " << length << " of " << bytes.size() << " bytes";
  return result;
}

// LCM integers are big-endian on the wire.
void write_int32(Bytes& bytes, std::size_t offset, std::int32_t value) {
  const auto bits = static_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i) {
    bytes[offset + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(bits >> (24 - 8 * i));
  }
}

constexpr std::size_t kFingerprintBytes = 8;

// --- typed tests: every type ------------------------------------------------------------------

template <typename Message>
class LcmType : public ::testing::Test {};

using AllTypes =
    ::testing::Types<vehicle_spec_t, sensor_spec_t, obstacle_t, finish_area_t, road_link_t,
                     road_network_t, agent_spec_t, mission_t, vehicle_state_t, detection_t,
                     detections_t, classification_t, waypoint_t, command_t, agent_belief_t,
                     belief_t, plan_action_t, plan_edge_t, plan_t, thread_status_t, status_t,
                     score_t, mavlink_status_t>;
TYPED_TEST_SUITE(LcmType, AllTypes);

TYPED_TEST(LcmType, RoundTripKeepsEveryField) {
  const TypeParam original = sample<TypeParam>();
  const Bytes bytes = encode(original);
  TypeParam decoded;
  ASSERT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
  expect_same(original, decoded);
  // Nothing the comparison could have missed: the decoded message encodes to the same bytes.
  EXPECT_EQ(encode(decoded), bytes);
}

TYPED_TEST(LcmType, RoundTripAtAnOffsetInALargerBuffer) {
  const TypeParam original = sample<TypeParam>();
  const int size = original.getEncodedSize();
  constexpr int kOffset = 3;  // not aligned, as inside a larger packet
  Bytes buffer(static_cast<std::size_t>(size + kOffset + 5), 0xAB);
  ASSERT_EQ(original.encode(buffer.data(), kOffset, size), size);
  TypeParam decoded;
  ASSERT_EQ(decoded.decode(buffer.data(), kOffset, size), size);
  expect_same(original, decoded);
}

TYPED_TEST(LcmType, EveryTruncationFails) {
  const Bytes bytes = encode(sample<TypeParam>());
  for (std::size_t length = 0; length < bytes.size(); ++length) {
    EXPECT_LT(decode<TypeParam>(bytes, length), 0) << "truncated to " << length << " bytes";
  }
}

TYPED_TEST(LcmType, GarbageFails) {
  // Random bytes carry the right 64-bit fingerprint with probability 2^-64 per buffer.
  Rng rng(20240611);
  const std::size_t size = encode(sample<TypeParam>()).size();
  for (int trial = 0; trial < 200; ++trial) {
    Bytes garbage(static_cast<std::size_t>(rng.below(2 * size + 1)));
    for (auto& byte : garbage) byte = static_cast<std::uint8_t>(rng());
    EXPECT_LT(decode<TypeParam>(garbage, garbage.size()), 0) << "trial " << trial;
  }
}

TYPED_TEST(LcmType, WrongFingerprintFails) {
  const Bytes bytes = encode(sample<TypeParam>());
  for (int bit = 0; bit < 64; ++bit) {
    Bytes flipped = bytes;
    flipped[static_cast<std::size_t>(bit / 8)] ^= static_cast<std::uint8_t>(1u << (bit % 8));
    EXPECT_LT(decode<TypeParam>(flipped, flipped.size()), 0) << "fingerprint bit " << bit;
  }
}

TYPED_TEST(LcmType, AnotherTypesMessageFails) {
  // A well-formed message of another type: right layout rules, wrong fingerprint.
  Distinct d;
  const Bytes other = TypeParam::getHash() == mission_t::getHash() ? encode(sample_score(d))
                                                                   : encode(sample_mission(d));
  EXPECT_LT(decode<TypeParam>(other, other.size()), 0);
}

TYPED_TEST(LcmType, ForgedCountsAndLengthsNeverThrowOrOverrun) {
  // Overwrites every 4-byte window after the fingerprint (so every array count and string length,
  // wherever it sits) with hostile values. Decoding may succeed when the window held plain data,
  // but it must never throw, never claim more bytes than it was given, and (under ASan) never
  // read outside the buffer.
  const Bytes bytes = encode(sample<TypeParam>());
  const std::int32_t hostile[] = {-1, 0, std::numeric_limits<std::int32_t>::min(),
                                  std::numeric_limits<std::int32_t>::max(),
                                  static_cast<std::int32_t>(bytes.size())};
  for (std::size_t offset = kFingerprintBytes; offset + 4 <= bytes.size(); ++offset) {
    for (const std::int32_t value : hostile) {
      Bytes forged = bytes;
      write_int32(forged, offset, value);
      EXPECT_LE(decode<TypeParam>(forged, forged.size()), static_cast<int>(forged.size()))
          << "value " << value << " at byte " << offset;
    }
  }
}

TYPED_TEST(LcmType, RandomByteMutationsNeverThrowOrOverrun) {
  // Like the above, for damage that is not 4-byte aligned: 1 to 4 random bytes after the
  // fingerprint replaced, 300 mutants per type (fixed seed).
  Rng rng(7);
  const Bytes bytes = encode(sample<TypeParam>());
  const std::size_t body = bytes.size() - kFingerprintBytes;
  for (int mutant = 0; mutant < 300; ++mutant) {
    Bytes mutated = bytes;
    const int changes = 1 + static_cast<int>(rng.below(4));
    for (int i = 0; i < changes; ++i) {
      mutated[kFingerprintBytes + rng.below(body)] = static_cast<std::uint8_t>(rng());
    }
    EXPECT_LE(decode<TypeParam>(mutated, mutated.size()), static_cast<int>(mutated.size()))
        << "mutant " << mutant;
  }
}

// --- hostile counts at known places: the guards harden_cpp.cmake adds -------------------------

// detections_t: fingerprint, utime, then six doubles before num_detections.
constexpr std::size_t kDetectionCountOffset = kFingerprintBytes + 8 + 6 * 8;
// classification_t: fingerprint, utime, then target_id's length.
constexpr std::size_t kTargetIdLengthOffset = kFingerprintBytes + 8;

TEST(LcmHardening, OffsetsAboveMatchTheLayout) {
  Distinct d;
  const Bytes detections = encode(sample_detections(d));
  const Bytes classification = encode(sample_classification(d));
  // 2 detections; "target-N" is 8 or 9 characters plus the terminating NUL.
  EXPECT_EQ(detections[kDetectionCountOffset + 3], 2);
  const std::size_t target_id_bytes = sample_classification(d).target_id.size() + 1;
  EXPECT_EQ(classification[kTargetIdLengthOffset + 3], target_id_bytes);
}

TEST(LcmHardening, NegativeOrHugeArrayCountFails) {
  // Without the guard, -1 makes vector::resize throw and INT32_MAX asks for ~100 GB.
  Distinct d;
  const Bytes bytes = encode(sample_detections(d));
  for (const std::int32_t count : {-1, std::numeric_limits<std::int32_t>::min(),
                                   std::numeric_limits<std::int32_t>::max(), 1 << 20}) {
    Bytes forged = bytes;
    write_int32(forged, kDetectionCountOffset, count);
    EXPECT_LT(decode<detections_t>(forged, forged.size()), 0) << "num_detections " << count;
  }
}

TEST(LcmHardening, ZeroNegativeOrHugeStringLengthFails) {
  // Without the guard, a length of 0 or less makes std::string::assign throw.
  Distinct d;
  const Bytes bytes = encode(sample_classification(d));
  for (const std::int32_t length : {0, -1, std::numeric_limits<std::int32_t>::min(),
                                    std::numeric_limits<std::int32_t>::max()}) {
    Bytes forged = bytes;
    write_int32(forged, kTargetIdLengthOffset, length);
    EXPECT_LT(decode<classification_t>(forged, forged.size()), 0) << "string length " << length;
  }
}

TEST(LcmHardening, BuffersOf256MiBOrMoreAreRefused) {
  // The count guards rely on byte sizes fitting an int (see harden_cpp.cmake). Only the length
  // argument is large here; without the guard decode would read the small valid message and
  // succeed, so the test needs no real 256 MiB buffer.
  Distinct d;
  const Bytes bytes = encode(sample_score(d));
  score_t decoded;
  EXPECT_LT(decoded.decode(bytes.data(), 0, 1 << 28), 0);
  EXPECT_EQ(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())),
            static_cast<int>(bytes.size()));
}

// --- constants -------------------------------------------------------------------------------

TEST(LcmConstants, AgentKindsAndMotionsMatchLibaloftEnums) {
  // The LCM bridge converts with static_cast, so the numbering must agree.
  EXPECT_EQ(agent_spec_t::KIND_DANGER, static_cast<int>(AgentKind::danger));
  EXPECT_EQ(agent_spec_t::KIND_TARGET, static_cast<int>(AgentKind::target));
  EXPECT_EQ(agent_spec_t::MOTION_FREE, static_cast<int>(MotionKind::free));
  EXPECT_EQ(agent_spec_t::MOTION_ROAD, static_cast<int>(MotionKind::road));
}

TEST(LcmConstants, CommandActionsMatchLibaloftActions) {
  EXPECT_EQ(command_t::ACTION_FLY, static_cast<int>(Action::fly));
  EXPECT_EQ(command_t::ACTION_HOVER, static_cast<int>(Action::hover));
  EXPECT_EQ(command_t::ACTION_CLASSIFY, static_cast<int>(Action::classify));
  EXPECT_EQ(command_t::ACTION_FINISH, static_cast<int>(Action::finish));
}

TEST(LcmConstants, GrowthStopsMatchLibaloftGrowthStop) {
  // plan_t::growth_stop and status_t::planner_growth_stop are converted with static_cast too.
  EXPECT_EQ(plan_t::GROWTH_FIXED, static_cast<int>(GrowthStop::fixed));
  EXPECT_EQ(plan_t::GROWTH_VALUE, static_cast<int>(GrowthStop::value));
  EXPECT_EQ(plan_t::GROWTH_BUDGET, static_cast<int>(GrowthStop::budget));
  EXPECT_EQ(plan_t::GROWTH_LIMITS, static_cast<int>(GrowthStop::limits));
  EXPECT_EQ(plan_t::GROWTH_DEADLINE, static_cast<int>(GrowthStop::deadline));
}

}  // namespace
}  // namespace aloft
