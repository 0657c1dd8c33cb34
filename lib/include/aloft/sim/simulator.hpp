// Simulator: the world's truth of docs/model.md §1–3: the vehicle flying commanded paths, the
// external agents moving with the shared motion models, the camera drawing detections from the
// shared observation model, and the episode's score term by term. Used in-process by the bench and
// the tests, and behind LCM by aloft-sim. It owns a copy of its Scenario and its own random engines
// (derived from scenario.seed), so one seed and one sequence of (dt, command) give the same
// episode bit for bit. Single-threaded: one thread drives one Simulator.
//
// Time moves only in `step`. Inside a step the simulator integrates in substeps of at most
// kMaxSubstep_s, cut at the sensor's ticks; every substep, in this order: the vehicle flies, the
// agents move, the costs accrue (with the state at the substep's end), classification is drawn,
// and `finish` is tried. Sensor ticks fall at k / rate_hz, k = 1, 2, … on sim time (none at t = 0),
// whatever dt is; a tick less than 1e-9 s after a step's end is taken at that end, so steps that
// sum to k / rate_hz only up to rounding still land on it. A frame reports the truth at its time
// with the camera of the command active then. Nothing is sensed after the episode's end.
// Each concern draws from its own engine (agents' motion, sensing, classification), so the
// agents' truth trajectories do not depend on what the vehicle does or sees (for the same dts).
//
// Score sign convention: costs are kept as positive numbers when they hurt (a followed target,
// C_max < 0, gives a negative danger_cost), rewards as positive numbers, and
//   value = classification_reward + finish_reward − time_cost − danger_cost.
//
// Commands (see command.hpp): a new one is refused, counted in refused_commands and the previous
// command kept, when it has a non-finite number, a waypoint outside the bounds, a path (from the
// vehicle's current position through the waypoints) that enters a no_fly obstacle, a classify
// target that is not an observation target, or an unknown action. "Enters" means meets the
// obstacle's interior (the line-of-sight rule of SightBlockers applied to the no_fly polygons):
// grazing a vertex or flying along an edge is allowed, so the vehicle is never strictly inside.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/sim/command.hpp"
#include "aloft/world/camera.hpp"
#include "aloft/world/motion.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/scenario.hpp"
#include "aloft/world/sensor_frame.hpp"

namespace aloft {

struct Score {
  double time_cost = 0.0;
  double danger_cost = 0.0;
  double classification_reward = 0.0;
  double finish_reward = 0.0;

  double value() const { return classification_reward + finish_reward - time_cost - danger_cost; }
  Score& operator+=(const Score& other);
};

enum class EpisodeEnd { running, finished, duration };

// What happened in one step.
struct StepResult {
  std::vector<SensorFrame> frames;
  std::vector<ClassificationEvent> classifications;
  Score reward;                  // this step's terms
  bool command_refused = false;  // the command passed to this step was new and refused
  bool episode_ended = false;    // the episode is over (in this step or before)
};

class Simulator {
 public:
  static constexpr double kMaxSubstep_s = 0.05;

  // Throws std::invalid_argument when validate_scenario (world/scenario_loader.hpp, the one rule
  // set of a scenario) finds a problem: `scenario 'NAME': ` and every problem it found, as
  // `key.path: reason`, separated by "; " (truth not parallel to agents, a start inside a no-fly
  // obstacle or outside the world, road agents without roads, a zero max_speed, ...).
  explicit Simulator(Scenario scenario);

  // Advances sim time by dt_s (≥ 0; cut short by the episode's end). Throws std::invalid_argument
  // for a negative or non-finite dt_s. After the end it does nothing but report episode_ended.
  StepResult step(double dt_s, const Command& command);

  // Truth, for tests, the bench and aloft-sim.
  const Scenario& scenario() const { return scenario_; }
  const Mission& mission() const { return scenario_.mission; }
  double time_s() const { return time_s_; }
  const Vec2& vehicle_position() const { return vehicle_; }
  Vec2 vehicle_velocity() const;
  std::span<const Vec2> remaining_waypoints() const;
  const Command& active_command() const { return active_; }
  Camera camera() const;
  std::size_t agent_count() const { return agents_.size(); }
  Vec2 agent_position(std::size_t agent) const;
  Vec2 agent_velocity(std::size_t agent) const;
  bool classified(std::size_t agent) const { return agents_[agent].classified; }
  bool ended() const { return end_ != EpisodeEnd::running; }
  EpisodeEnd episode_end() const { return end_; }
  const Score& score() const { return score_; }
  int refused_commands() const { return refused_commands_; }
  const std::string& last_refusal() const { return last_refusal_; }
  int classified_count() const { return classified_count_; }
  const SightBlockers& sight_blockers() const { return sight_; }
  const ObservationModel& observation_model() const { return observation_; }

 private:
  struct AgentState {
    // Free motion.
    double x = 0.0, y = 0.0, vx = 0.0, vy = 0.0;
    // Road motion.
    int link = 0;
    double distance_m = 0.0;
    double speed_mps = 0.0;
    std::int8_t direction = 1;
    bool classified = false;
  };

  // `scenario` when it passes validate_scenario, else the constructor's std::invalid_argument.
  static Scenario validated(Scenario scenario);
  std::optional<std::string> refusal_reason(const Command& command) const;
  void take_command(const Command& command, StepResult& result);
  void advance(double dt_s, StepResult& result);
  void fly(double dt_s);
  void move_agents(double dt_s);
  void accrue_danger_cost(double dt_s, Score& reward) const;
  void try_classify(double dt_s, StepResult& result);
  void try_finish(StepResult& result);
  SensorFrame sense();

  Scenario scenario_;
  SightBlockers sight_;
  SightBlockers no_fly_interiors_;  // the no_fly polygons, tested for paths by the sight rule
  std::vector<Polygon> no_fly_;     // the same polygons, for FreeMotion
  ObservationModel observation_;
  Rng motion_rng_;
  Rng sensor_rng_;
  Rng event_rng_;

  double time_s_ = 0.0;
  long next_frame_ = 1;  // index k of the next sensor tick
  Vec2 vehicle_{0.0, 0.0};
  Command active_;
  std::size_t next_waypoint_ = 0;
  std::optional<std::uint64_t> last_sequence_;
  std::vector<AgentState> agents_;
  Score score_;
  EpisodeEnd end_ = EpisodeEnd::running;
  int refused_commands_ = 0;
  int classified_count_ = 0;
  std::string last_refusal_;
};

}  // namespace aloft
