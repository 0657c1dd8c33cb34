#include "bridge/sim_messages.hpp"

#include "bridge/world_checks.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace aloft::bridge {
namespace {

static_assert(vehicle_state_t::MODE_IDLE == static_cast<int>(VehicleMode::idle));
static_assert(vehicle_state_t::MODE_FLYING == static_cast<int>(VehicleMode::flying));
static_assert(vehicle_state_t::MODE_HOVERING == static_cast<int>(VehicleMode::hovering));
static_assert(vehicle_state_t::MODE_CLASSIFYING == static_cast<int>(VehicleMode::classifying));
static_assert(vehicle_state_t::MODE_FINISHED == static_cast<int>(VehicleMode::finished));

using bridge::finite;
bool finite(double value) { return std::isfinite(value); }

// "must be finite" / "outside the world" for a position, or empty.
std::string position_problem(const char* field, const Vec2& p, const Mission& mission) {
  if (!finite(p)) return std::string(field) + ": not finite";
  if (!inside_world(p, mission)) return std::string(field) + ": outside the world";
  return "";
}

std::string time_problem(double time_s) {
  if (!finite(time_s) || time_s < 0.0) return "sim_time_s: must be finite and >= 0";
  return "";
}

int agent_index(const Mission& mission, const std::string& id) {
  for (std::size_t i = 0; i < mission.agents.size(); ++i) {
    if (mission.agents[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace

vehicle_state_t to_message(const VehicleState& state, std::int64_t utime) {
  vehicle_state_t out;
  out.utime = utime;
  out.sim_time_s = state.time_s;
  out.x_m = state.position.x();
  out.y_m = state.position.y();
  out.vx_mps = state.velocity.x();
  out.vy_mps = state.velocity.y();
  out.camera_heading_rad = state.camera_heading_rad;
  out.mode = static_cast<std::int8_t>(state.mode);
  out.episode_over = state.episode_over;
  return out;
}

Decoded<VehicleState> from_message(const vehicle_state_t& message, const Mission& mission) {
  using Result = Decoded<VehicleState>;
  VehicleState state;
  state.time_s = message.sim_time_s;
  state.position = Vec2(message.x_m, message.y_m);
  state.velocity = Vec2(message.vx_mps, message.vy_mps);
  state.camera_heading_rad = message.camera_heading_rad;
  state.episode_over = message.episode_over != 0;
  if (std::string why = time_problem(state.time_s); !why.empty()) return Result::fail(why);
  if (std::string why = position_problem("position", state.position, mission); !why.empty())
    return Result::fail(why);
  if (!finite(state.velocity)) return Result::fail("velocity: not finite");
  if (state.velocity.norm() > kMaxSpeedFactor * mission.vehicle.speed_mps)
    return Result::fail("velocity: faster than " + std::to_string(kMaxSpeedFactor) +
                        " x the vehicle's speed");
  if (!finite(state.camera_heading_rad)) return Result::fail("camera_heading_rad: not finite");
  if (message.mode < vehicle_state_t::MODE_IDLE || message.mode > vehicle_state_t::MODE_FINISHED)
    return Result::fail("mode: unknown mode " + std::to_string(message.mode));
  state.mode = static_cast<VehicleMode>(message.mode);
  return Result::ok(state);
}

detections_t to_message(const SensorFrame& frame, const Mission& mission, std::int64_t utime) {
  detections_t out;
  out.utime = utime;
  out.sim_time_s = frame.time_s;
  out.camera_x_m = frame.camera.position().x();
  out.camera_y_m = frame.camera.position().y();
  out.camera_heading_rad = frame.camera.heading_rad();
  out.camera_fov_rad = frame.camera.fov_rad();
  out.camera_range_m = frame.camera.range_m();
  for (std::size_t i = 0; i < frame.detections.size() && i < mission.agents.size(); ++i) {
    if (!frame.detections[i]) continue;
    out.detections.push_back(
        {mission.agents[i].id, frame.detections[i]->x(), frame.detections[i]->y()});
  }
  out.num_detections = static_cast<std::int32_t>(out.detections.size());
  return out;
}

Decoded<SensorFrame> from_message(const detections_t& message, const Mission& mission) {
  using Result = Decoded<SensorFrame>;
  if (std::string why = time_problem(message.sim_time_s); !why.empty()) return Result::fail(why);
  const Vec2 camera(message.camera_x_m, message.camera_y_m);
  if (std::string why = position_problem("camera", camera, mission); !why.empty())
    return Result::fail(why);
  if (!finite(message.camera_heading_rad)) return Result::fail("camera_heading_rad: not finite");
  if (!(message.camera_fov_rad > 0.0 && message.camera_fov_rad <= 2.0 * std::numbers::pi))
    return Result::fail("camera_fov_rad: must be in (0, 2 pi]");
  if (!(message.camera_range_m > 0.0) || !finite(message.camera_range_m))
    return Result::fail("camera_range_m: must be finite and > 0");
  const auto agents = static_cast<std::int32_t>(mission.agents.size());
  if (message.num_detections < 0 || message.num_detections > agents ||
      static_cast<std::size_t>(message.num_detections) != message.detections.size()) {
    return Result::fail("detections: count " + std::to_string(message.num_detections) +
                        " for a mission of " + std::to_string(agents) + " agents");
  }
  const double reach_m =
      message.camera_range_m + (mission.sensor.alpha_per_m > 0.0
                                    ? mission.sensor.p_max / mission.sensor.alpha_per_m
                                    : HUGE_VAL);
  SensorFrame frame;
  frame.time_s = message.sim_time_s;
  frame.camera =
      Camera(camera, message.camera_heading_rad, message.camera_fov_rad, message.camera_range_m);
  frame.detections.assign(mission.agents.size(), std::nullopt);
  for (std::size_t k = 0; k < message.detections.size(); ++k) {
    const detection_t& d = message.detections[k];
    const std::string field = "detections[" + std::to_string(k) + "]";
    const int i = agent_index(mission, d.agent_id);
    if (i < 0) return Result::fail(field + ".agent_id: unknown agent '" + d.agent_id + "'");
    if (frame.detections[i])
      return Result::fail(field + ": a second detection of '" + d.agent_id + "'");
    const Vec2 p(d.x_m, d.y_m);
    if (!finite(p)) return Result::fail(field + ": not finite");
    if ((p - camera).norm() > reach_m)
      return Result::fail(field + ": farther from the camera than its range and noise allow");
    frame.detections[i] = p;
  }
  return Result::ok(std::move(frame));
}

classification_t to_message(const ClassificationEvent& event, const Mission& mission,
                            std::int64_t utime) {
  classification_t out;
  out.utime = utime;
  out.sim_time_s = event.time_s;
  if (event.target >= 0 && event.target < static_cast<int>(mission.agents.size()))
    out.target_id = mission.agents[event.target].id;
  return out;
}

Decoded<ClassificationEvent> from_message(const classification_t& message, const Mission& mission) {
  using Result = Decoded<ClassificationEvent>;
  if (std::string why = time_problem(message.sim_time_s); !why.empty()) return Result::fail(why);
  const int i = agent_index(mission, message.target_id);
  if (i < 0 || mission.agents[i].kind != AgentKind::target)
    return Result::fail("target_id: '" + message.target_id + "' is no observation target");
  return Result::ok({message.sim_time_s, i});
}

score_t to_message(const ScoreReport& report, std::int64_t utime) {
  score_t out;
  out.utime = utime;
  out.sim_time_s = report.time_s;
  out.value = report.score.value();
  out.time_cost = report.score.time_cost;
  out.danger_cost = report.score.danger_cost;
  out.classification_reward = report.score.classification_reward;
  out.finish_reward = report.score.finish_reward;
  out.classified_targets = report.classified_targets;
  out.finished = report.finished;
  out.refused_commands = report.refused_commands;
  return out;
}

Decoded<ScoreReport> from_message(const score_t& message) {
  using Result = Decoded<ScoreReport>;
  if (std::string why = time_problem(message.sim_time_s); !why.empty()) return Result::fail(why);
  for (const double term : {message.value, message.time_cost, message.danger_cost,
                            message.classification_reward, message.finish_reward}) {
    if (!finite(term)) return Result::fail("score: a term is not finite");
  }
  if (message.classified_targets < 0) return Result::fail("classified_targets: negative");
  if (message.refused_commands < 0) return Result::fail("refused_commands: negative");
  ScoreReport report;
  report.time_s = message.sim_time_s;
  report.score = {message.time_cost, message.danger_cost, message.classification_reward,
                  message.finish_reward};
  // Finite terms can still sum past the largest double (found by tests/fuzz's score target).
  if (!std::isfinite(report.score.value()))
    return Result::fail("score: the terms' sum is not finite");
  report.classified_targets = message.classified_targets;
  report.finished = message.finished != 0;
  report.refused_commands = message.refused_commands;
  return Result::ok(report);
}

}  // namespace aloft::bridge
