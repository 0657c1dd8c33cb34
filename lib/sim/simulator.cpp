#include "aloft/sim/simulator.hpp"

#include "aloft/world/scenario_loader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace aloft {
namespace {

// A sensor tick closer than this to a step's end is taken at the step's end, so that steps whose
// lengths add up to k / rate_hz only up to rounding still land on the tick.
constexpr double kTickTolerance_s = 1e-9;

// A waypoint closer than this after a substep's flight counts as reached, so that rounding in the
// constant-speed flight never leaves a nanometre leg to fly.
constexpr double kArrival_m = 1e-9;

// The engines of one episode, one stream per concern, so that (for instance) the agents' truth
// trajectories do not depend on how many detections were drawn.
Rng engine(std::uint64_t seed, std::uint64_t stream) {
  Rng base(seed);
  return base.split(stream);
}

bool finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

}  // namespace

Score& Score::operator+=(const Score& other) {
  time_cost += other.time_cost;
  danger_cost += other.danger_cost;
  classification_reward += other.classification_reward;
  finish_reward += other.finish_reward;
  return *this;
}

Simulator::Simulator(Scenario scenario)
    : scenario_(validated(std::move(scenario))),
      sight_(sight_blocking_polygons(scenario_.mission)),
      no_fly_interiors_(no_fly_polygons(scenario_.mission)),
      no_fly_(no_fly_polygons(scenario_.mission)),
      observation_(scenario_.mission.sensor),
      motion_rng_(engine(scenario_.seed, 1)),
      sensor_rng_(engine(scenario_.seed, 2)),
      event_rng_(engine(scenario_.seed, 3)) {
  const Mission& mission = scenario_.mission;
  vehicle_ = mission.vehicle.start;
  agents_.resize(mission.agents.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentTruth& truth = scenario_.truth[i];
    AgentState& state = agents_[i];
    if (mission.agents[i].motion == MotionKind::free) {
      state.x = truth.position.x();
      state.y = truth.position.y();
      state.vx = truth.velocity.x();
      state.vy = truth.velocity.y();
    } else {
      const RoadState road = project_onto_roads(mission.roads, truth.position, truth.velocity,
                                                mission.agents[i].max_speed_mps);
      state.link = road.link;
      state.distance_m = road.distance_m;
      state.speed_mps = road.speed_mps;
      state.direction = road.direction;
    }
  }
}

Scenario Simulator::validated(Scenario scenario) {
  // world's validator is the one rule set for a scenario, whichever way it was made (a file, the
  // random family, code): what it refuses cannot be simulated.
  const std::vector<ScenarioError> errors = validate_scenario(scenario);
  if (errors.empty()) return scenario;
  std::string what = "scenario '" + scenario.mission.name + "': ";
  for (std::size_t i = 0; i < errors.size(); ++i) {
    if (i > 0) what += "; ";
    what += errors[i].to_string();
  }
  throw std::invalid_argument(what);
}

StepResult Simulator::step(double dt_s, const Command& command) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) {
    std::ostringstream what;
    what << "Simulator::step: dt_s = " << dt_s << " must be finite and >= 0";
    throw std::invalid_argument(what.str());
  }
  StepResult result;
  if (ended()) {
    result.episode_ended = true;
    return result;
  }
  take_command(command, result);

  const double rate_hz = scenario_.mission.sensor.rate_hz;
  const double end_s = std::min(time_s_ + dt_s, scenario_.mission.duration_s);
  while (time_s_ < end_s && !ended()) {
    const double tick_s = static_cast<double>(next_frame_) / rate_hz;
    const bool tick_due = tick_s <= end_s + kTickTolerance_s;
    const double boundary_s = std::max(time_s_, tick_due ? std::min(tick_s, end_s) : end_s);
    // A remainder within rounding of a whole substep is taken whole: no sliver substeps, and the
    // boundary is always reached by assignment, never by a sum that may round past or short of it.
    const double remaining_s = boundary_s - time_s_;
    const bool reaches_boundary = remaining_s <= kMaxSubstep_s * (1.0 + 1e-9);
    const double substep_s = reaches_boundary ? remaining_s : kMaxSubstep_s;
    advance(substep_s, result);
    time_s_ = reaches_boundary ? boundary_s : time_s_ + substep_s;
    if (reaches_boundary && tick_due && !ended()) {
      result.frames.push_back(sense());
      ++next_frame_;
    }
  }
  if (!ended() && time_s_ >= scenario_.mission.duration_s) end_ = EpisodeEnd::duration;
  score_ += result.reward;
  result.episode_ended = ended();
  return result;
}

std::optional<std::string> Simulator::refusal_reason(const Command& command) const {
  const Mission& mission = scenario_.mission;
  if (command.action != Action::fly && command.action != Action::hover &&
      command.action != Action::classify && command.action != Action::finish)
    return "unknown action";
  if (!std::isfinite(command.camera_heading_rad)) return "camera heading is not finite";
  if (command.action == Action::classify) {
    const int target = command.target;
    if (target < 0 || target >= static_cast<int>(mission.agents.size()) ||
        mission.agents[target].kind != AgentKind::target)
      return "classify target " + std::to_string(target) + " is not an observation target";
  }
  if (command.action == Action::hover) return std::nullopt;
  Vec2 from = vehicle_;
  for (std::size_t i = 0; i < command.waypoints.size(); ++i) {
    const Vec2& to = command.waypoints[i];
    const std::string which = "waypoint " + std::to_string(i);
    if (!finite(to)) return which + " is not finite";
    if (!mission.bounds.contains(to)) return which + " is outside the world";
    if (!no_fly_interiors_.clear(from, to))
      return "the path to " + which + " enters a no_fly obstacle";
    from = to;
  }
  return std::nullopt;
}

void Simulator::take_command(const Command& command, StepResult& result) {
  if (last_sequence_ && *last_sequence_ == command.sequence) return;
  last_sequence_ = command.sequence;
  if (auto reason = refusal_reason(command)) {
    ++refused_commands_;
    last_refusal_ = "command " + std::to_string(command.sequence) + " refused: " + *reason;
    result.command_refused = true;
    return;
  }
  active_ = command;
  if (active_.action == Action::hover) active_.waypoints.clear();
  next_waypoint_ = 0;
}

void Simulator::advance(double dt_s, StepResult& result) {
  if (dt_s <= 0.0) return;
  fly(dt_s);
  move_agents(dt_s);
  result.reward.time_cost += scenario_.mission.time_cost_per_s * dt_s;
  accrue_danger_cost(dt_s, result.reward);
  try_classify(dt_s, result);
  try_finish(result);
}

void Simulator::fly(double dt_s) {
  double budget_m = scenario_.mission.vehicle.speed_mps * dt_s;
  const std::vector<Vec2>& path = active_.waypoints;
  while (budget_m > 0.0 && next_waypoint_ < path.size()) {
    const Vec2 leg = path[next_waypoint_] - vehicle_;
    const double leg_m = leg.norm();
    if (leg_m <= budget_m + kArrival_m) {
      vehicle_ = path[next_waypoint_];
      ++next_waypoint_;
      budget_m = std::max(0.0, budget_m - leg_m);
    } else {
      vehicle_ += leg * (budget_m / leg_m);
      budget_m = 0.0;
    }
  }
}

void Simulator::move_agents(double dt_s) {
  const Mission& mission = scenario_.mission;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentSpec& spec = mission.agents[i];
    AgentState& s = agents_[i];
    if (spec.motion == MotionKind::free) {
      const FreeMotion motion{spec.max_speed_mps, spec.accel_sigma, mission.bounds, &no_fly_};
      motion.predict({&s.x, 1}, {&s.y, 1}, {&s.vx, 1}, {&s.vy, 1}, dt_s, motion_rng_);
    } else {
      const RoadMotion motion{spec.max_speed_mps, spec.accel_sigma, &mission.roads};
      motion.predict({&s.link, 1}, {&s.distance_m, 1}, {&s.speed_mps, 1}, {&s.direction, 1}, dt_s,
                     motion_rng_);
    }
  }
}

void Simulator::accrue_danger_cost(double dt_s, Score& reward) const {
  const Mission& mission = scenario_.mission;
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    const AgentSpec& spec = mission.agents[i];
    if (spec.kind != AgentKind::danger) continue;
    const Vec2 danger = agent_position(i);
    const double closeness = 1.0 - (danger - vehicle_).norm() / spec.cost_radius_m;
    if (closeness <= 0.0 || !sight_.clear(danger, vehicle_)) continue;
    reward.danger_cost += spec.c_max_per_s * closeness * dt_s;
  }
}

void Simulator::try_classify(double dt_s, StepResult& result) {
  if (active_.action != Action::classify) return;
  const std::size_t target = static_cast<std::size_t>(active_.target);
  AgentState& state = agents_[target];
  if (state.classified) return;
  const AgentSpec& spec = scenario_.mission.agents[target];
  const Vec2 position = agent_position(target);
  const double closeness = 1.0 - (position - vehicle_).norm() / spec.classification_radius_m;
  if (closeness <= 0.0 || !camera().visible(position, sight_)) return;
  const double rate_per_s = spec.lambda_max_per_s * closeness;
  if (!event_rng_.bernoulli(-std::expm1(-rate_per_s * dt_s))) return;
  state.classified = true;
  ++classified_count_;
  result.reward.classification_reward += spec.reward;
  result.classifications.push_back({time_s_ + dt_s, active_.target});
}

void Simulator::try_finish(StepResult& result) {
  if (active_.action != Action::finish) return;
  const FinishArea* best = nullptr;
  for (const FinishArea& area : scenario_.mission.finish_areas) {
    if (area.area.contains(vehicle_) && (best == nullptr || area.reward > best->reward))
      best = &area;
  }
  if (best == nullptr) return;
  result.reward.finish_reward += best->reward;
  end_ = EpisodeEnd::finished;
}

SensorFrame Simulator::sense() {
  SensorFrame frame;
  frame.time_s = time_s_;
  frame.camera = camera();
  frame.detections.reserve(agents_.size());
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    frame.detections.push_back(
        observation_.draw(frame.camera, sight_, agent_position(i), sensor_rng_));
  }
  return frame;
}

Vec2 Simulator::vehicle_velocity() const {
  if (next_waypoint_ >= active_.waypoints.size()) return Vec2::Zero();
  const Vec2 leg = active_.waypoints[next_waypoint_] - vehicle_;
  const double leg_m = leg.norm();
  return leg_m > 0.0 ? Vec2(leg * (scenario_.mission.vehicle.speed_mps / leg_m)) : Vec2::Zero();
}

std::span<const Vec2> Simulator::remaining_waypoints() const {
  return std::span<const Vec2>(active_.waypoints).subspan(next_waypoint_);
}

Camera Simulator::camera() const {
  const VehicleSpec& vehicle = scenario_.mission.vehicle;
  return Camera(vehicle_, active_.camera_heading_rad, vehicle.camera_fov_rad,
                vehicle.camera_range_m);
}

Vec2 Simulator::agent_position(std::size_t agent) const {
  const AgentState& s = agents_[agent];
  if (scenario_.mission.agents[agent].motion == MotionKind::free) return {s.x, s.y};
  return scenario_.mission.roads.point_on_link(s.link, s.distance_m);
}

Vec2 Simulator::agent_velocity(std::size_t agent) const {
  const AgentState& s = agents_[agent];
  if (scenario_.mission.agents[agent].motion == MotionKind::free) return {s.vx, s.vy};
  const RoadNetwork& roads = scenario_.mission.roads;
  const RoadLink& link = roads.link(s.link);
  const Vec2 along = roads.node_position(link.to) - roads.node_position(link.from);
  if (link.length_m <= 0.0) return Vec2::Zero();
  return along * (s.direction * s.speed_mps / link.length_m);
}

}  // namespace aloft
