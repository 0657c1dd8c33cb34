// Estimator: the belief of docs/model.md §4 for a whole mission, one ParticleFilter per external
// agent, advanced one sensor tick at a time. It owns the filters and a private copy of the mission
// data they read (held behind a shared_ptr, so moving an Estimator keeps every model's pointers
// valid). It owns nothing random: the caller passes the Rng to the constructor and to every tick,
// so one seed and one input sequence give one belief, bit for bit. Single-threaded (the daemon's
// estimator thread); other threads get immutable BeliefSnapshots through `snapshot()`.
#pragma once

#include "aloft/belief/particle_filter.hpp"
#include "aloft/belief/particle_set.hpp"
#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/polygon.hpp"
#include "aloft/world/camera.hpp"
#include "aloft/world/observation_model.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace aloft {

// One agent's belief, frozen: a copy of its particles (full states, so the planner can predict them
// forward) with their position moments.
struct AgentBelief {
  std::string id;
  AgentKind kind = AgentKind::danger;
  ParticleSet particles;
  PositionMoments moments;
  double effective_sample_size = 0.0;
};

// The estimator's belief after a tick; immutable once built, so any number of threads may read one
// through a std::shared_ptr<const BeliefSnapshot>.
struct BeliefSnapshot {
  double time_s = 0.0;              // the estimator's time: the sum of the ticks' dt
  std::uint64_t ticks = 0;          // ticks taken so far
  std::vector<AgentBelief> agents;  // parallel to mission.agents
};

struct EstimatorCounters {
  std::uint64_t ticks = 0;
  std::uint64_t resamples = 0;
  // Observations that contradicted a whole belief (weights reset to uniform, see
  // normalise_weights).
  std::uint64_t contradicted_updates = 0;
};

class Estimator {
 public:
  // Builds and initialises one filter per mission agent from its prior. Throws
  // std::invalid_argument (naming the agent or field) for a mission the filters cannot track: an
  // invalid sensor spec, a road agent without roads, a bad prior.
  Estimator(const Mission& mission, Rng& rng, const FilterOptions& options = {});

  // One estimator tick: predict every filter by dt_s (≥ 0), weigh it with the tick's camera (which
  // carries the UAV's pose: position and heading) and its detection (`detections` parallel to
  // mission.agents; nothing = not detected), resample where degenerate.
  // Input is checked before any state changes (the belief is untouched on error): throws
  // std::invalid_argument for a negative or non-finite dt, a non-finite camera pose, a negative or
  // non-finite camera range or field of view, a detections
  // count different from the agent count, or a non-finite detection (naming the agent and value).
  void tick(double dt_s, const Camera& camera, std::span<const std::optional<Vec2>> detections,
            Rng& rng);

  // A copy of the current belief. Costs one copy of the particles (about 50 bytes each).
  std::shared_ptr<const BeliefSnapshot> snapshot() const;

  std::size_t agent_count() const { return filters_.size(); }
  const ParticleFilter& filter(std::size_t agent) const { return filters_[agent]; }
  double time_s() const { return time_s_; }
  const EstimatorCounters& counters() const { return counters_; }
  const ObservationModel& observation_model() const { return context_->observation; }
  const SightBlockers& sight_blockers() const { return context_->sight; }

 private:
  // What the filters read, allocated once so its address never changes.
  struct Context {
    explicit Context(const Mission& mission);
    Mission mission;
    std::vector<Polygon> no_fly;
    SightBlockers sight;
    ObservationModel observation;
  };

  void check_input(double dt_s, const Camera& camera,
                   std::span<const std::optional<Vec2>> detections) const;

  std::shared_ptr<const Context> context_;
  std::vector<ParticleFilter> filters_;
  double time_s_ = 0.0;
  EstimatorCounters counters_;
};

}  // namespace aloft
