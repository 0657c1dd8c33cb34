#include "aloft/planning/point_selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

std::string agent_name(const Mission& mission, std::size_t k) {
  return "agent " + std::to_string(k) + " ('" + mission.agents[k].id + "')";
}

bool is_finite(const Vec2& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// Refuses what expected_point_utility cannot average, naming the agent; done once per call of the
// public functions and once per select_points, not per particle.
void check_belief(const Mission& mission, std::span<const ParticleSet> particles,
                  const MissionProgress& progress) {
  const std::size_t agents = mission.agents.size();
  if (particles.size() != agents) {
    throw std::invalid_argument("point selection: " + std::to_string(particles.size()) +
                                " particle sets for " + std::to_string(agents) + " agents");
  }
  if (progress.classified.size() != agents) {
    throw std::invalid_argument("point selection: progress.classified has " +
                                std::to_string(progress.classified.size()) + " flags for " +
                                std::to_string(agents) + " agents");
  }
  for (std::size_t k = 0; k < agents; ++k) {
    const ParticleSet& set = particles[k];
    if (set.empty()) {
      throw std::invalid_argument("point selection: no particles for " + agent_name(mission, k));
    }
    if (set.x.size() != set.size() || set.y.size() != set.size()) {
      throw std::invalid_argument("point selection: the particles of " + agent_name(mission, k) +
                                  " have " + std::to_string(set.x.size()) + " x, " +
                                  std::to_string(set.y.size()) + " y and " +
                                  std::to_string(set.size()) + " weights");
    }
    double total = 0.0;
    for (double w : set.weight) total += w;
    if (!(total > 0.0) || !std::isfinite(total)) {
      throw std::invalid_argument("point selection: the weights of " + agent_name(mission, k) +
                                  " sum to " + std::to_string(total) +
                                  ", not a positive finite number");
    }
  }
}

// The weighted mean over one agent's particles of scale · (1 − d / radius) for the particles
// closer than `radius` whose sight line to p is clear. Both U_do (scale −C_max, radius C_R) and
// U_ot (scale R_cl, radius Cl_R) have this shape. The squared compare rejects most particles
// before the costly sight test and the square root.
double radial_term(const ParticleSet& set, const SightBlockers& sight_blockers, const Vec2& p,
                   double scale, double radius_m) {
  const double radius_squared = radius_m * radius_m;
  double total_weight = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double w = set.weight[i];
    total_weight += w;
    const double dx = set.x[i] - p.x(), dy = set.y[i] - p.y();
    const double distance_squared = dx * dx + dy * dy;
    if (!(distance_squared < radius_squared)) continue;
    if (!sight_blockers.clear({set.x[i], set.y[i]}, p)) continue;
    sum += w * (1.0 - std::sqrt(distance_squared) / radius_m);
  }
  return scale * sum / total_weight;
}

double finish_term(const Mission& mission, const MissionProgress& progress, const Vec2& p) {
  if (progress.finished) return 0.0;
  double sum = 0.0;
  for (const FinishArea& finish : mission.finish_areas) {
    if (finish.area.contains(p)) sum += finish.reward;
  }
  return sum;
}

// expected_point_utility after check_belief.
double unchecked_utility(const Mission& mission, const SightBlockers& sight_blockers,
                         std::span<const ParticleSet> particles, const MissionProgress& progress,
                         const Vec2& p) {
  double utility = finish_term(mission, progress, p);
  for (std::size_t k = 0; k < mission.agents.size(); ++k) {
    const AgentSpec& agent = mission.agents[k];
    if (agent.kind == AgentKind::danger) {
      utility +=
          radial_term(particles[k], sight_blockers, p, -agent.c_max_per_s, agent.cost_radius_m);
    } else if (!progress.classified[k]) {
      utility +=
          radial_term(particles[k], sight_blockers, p, agent.reward, agent.classification_radius_m);
    }
  }
  return utility;
}

bool in_any(std::span<const FinishArea> finish_areas, const Vec2& p) {
  return std::any_of(finish_areas.begin(), finish_areas.end(),
                     [&p](const FinishArea& finish) { return finish.area.contains(p); });
}

// The 24 steps of the §5.1 neighbourhood: 5, 10 and 20 m in the 8 compass directions.
std::array<Vec2, 24> neighbourhood_steps() {
  const double diagonal = std::sqrt(0.5);
  const std::array<Vec2, 8> directions{
      Vec2(1, 0),  Vec2(diagonal, diagonal),   Vec2(0, 1),  Vec2(-diagonal, diagonal),
      Vec2(-1, 0), Vec2(-diagonal, -diagonal), Vec2(0, -1), Vec2(diagonal, -diagonal)};
  const std::array<double, 3> radii_m{5.0, 10.0, 20.0};
  std::array<Vec2, 24> steps;
  std::size_t i = 0;
  for (double radius_m : radii_m) {
    for (const Vec2& direction : directions) steps[i++] = radius_m * direction;
  }
  return steps;
}

// Clamps one coordinate into [lo, hi] and, when the clamp moved it, on by `inset` inside (at most
// to the middle), so a point on the side is moved strictly in.
double clamp_inside(double value, double lo, double hi, double inset_m) {
  const double inset = std::min(inset_m, 0.5 * (hi - lo));
  if (value < lo) return lo + inset;
  if (value > hi) return hi - inset;
  return value;
}

}  // namespace

std::optional<Vec2> finish_area_neighbour(std::span<const FinishArea> finish_areas, const Vec2& p) {
  const Box* nearest = nullptr;
  double nearest_squared = 0.0;
  for (const FinishArea& finish : finish_areas) {
    const double distance_squared = (finish.area.clamp(p) - p).squaredNorm();
    if (nearest == nullptr || distance_squared < nearest_squared) {
      nearest = &finish.area;
      nearest_squared = distance_squared;
    }
  }
  if (nearest == nullptr || nearest->contains(p)) return std::nullopt;
  return Vec2(clamp_inside(p.x(), nearest->min.x(), nearest->max.x(), kFinishInset_m),
              clamp_inside(p.y(), nearest->min.y(), nearest->max.y(), kFinishInset_m));
}

namespace {

struct Candidate {
  Vec2 point;
  double value = 0.0;
};

// One select_points call: the objective (utility plus penalty against the points chosen so far),
// its evaluation count, and the climbs.
class HillClimber {
 public:
  HillClimber(const Mission& mission, const SightBlockers& sight_blockers,
              const FlightSpace& flight_space, const PlannerParameters& parameters,
              std::span<const ParticleSet> particles, const MissionProgress& progress)
      : mission_(mission),
        sight_blockers_(sight_blockers),
        flight_space_(flight_space),
        parameters_(parameters),
        particles_(particles),
        progress_(progress),
        steps_(neighbourhood_steps()),
        held_(mission.finish_areas.size(), false) {}

  // Adds a point to the selection; with one_point_per_finish_area, the areas it lies in are held.
  void select(const Vec2& p) {
    selected_.push_back(p);
    for (std::size_t i = 0; i < held_.size(); ++i) {
      held_[i] = held_[i] || mission_.finish_areas[i].area.contains(p);
    }
  }
  std::vector<Vec2> take_selected() { return std::move(selected_); }
  std::uint64_t evaluations() const { return evaluations_; }

  // The climbs' end points of one round, best first (stable: restart order on ties).
  std::vector<Candidate> climb_round(Rng& rng) {
    std::vector<Candidate> ends;
    for (int restart = 0; restart < parameters_.hill_climb_restarts; ++restart) {
      const std::optional<Vec2> origin = random_free_point(rng);
      if (origin) ends.push_back(climb(*origin));
    }
    std::stable_sort(ends.begin(), ends.end(),
                     [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
    return ends;
  }

 private:
  bool is_free(const Vec2& p) const {
    return mission_.bounds.contains(p) && flight_space_.is_free(p);
  }

  double objective(const Vec2& p) {
    ++evaluations_;
    return unchecked_utility(mission_, sight_blockers_, particles_, progress_, p) -
           represented_finish(p) +
           diversity_penalty(mission_.finish_areas, parameters_, selected_, p);
  }

  // With one_point_per_finish_area: the R_fa of the areas containing p that already hold a
  // selected point, which p's utility counted but the problem already has a node for.
  double represented_finish(const Vec2& p) const {
    if (!parameters_.one_point_per_finish_area || progress_.finished) return 0.0;
    double sum = 0.0;
    for (std::size_t i = 0; i < held_.size(); ++i) {
      const FinishArea& finish = mission_.finish_areas[i];
      if (held_[i] && finish.area.contains(p)) sum += finish.reward;
    }
    return sum;
  }

  std::optional<Vec2> random_free_point(Rng& rng) const {
    const Box& bounds = mission_.bounds;
    for (int draw = 0; draw < kMaxFreeDraws; ++draw) {
      const Vec2 p(rng.uniform(bounds.min.x(), bounds.max.x()),
                   rng.uniform(bounds.min.y(), bounds.max.y()));
      if (is_free(p)) return p;
    }
    return std::nullopt;
  }

  // Steepest ascent from `origin` to a point no free neighbour strictly improves.
  Candidate climb(const Vec2& origin) {
    Candidate current{origin, objective(origin)};
    for (int step = 0; step < kMaxClimbSteps; ++step) {
      Candidate best = current;
      auto consider = [&](const Vec2& q) {
        if (!is_free(q)) return;
        const double value = objective(q);
        if (value > best.value) best = {q, value};
      };
      for (const Vec2& offset : steps_) consider(current.point + offset);
      if (const auto finish = finish_area_neighbour(mission_.finish_areas, current.point)) {
        consider(*finish);
      }
      if (!(best.value > current.value)) break;
      current = best;
    }
    return current;
  }

  const Mission& mission_;
  const SightBlockers& sight_blockers_;
  const FlightSpace& flight_space_;
  const PlannerParameters& parameters_;
  std::span<const ParticleSet> particles_;
  const MissionProgress& progress_;
  const std::array<Vec2, 24> steps_;
  std::vector<Vec2> selected_;
  std::vector<bool> held_;  // per finish area: a selected point lies in it
  std::uint64_t evaluations_ = 0;
};

void check_selection_input(const Mission& mission, const FlightSpace& flight_space,
                           const PlannerParameters& parameters, const Vec2& start) {
  if (parameters.n_pg < 0) {
    throw std::invalid_argument("select_points: n_pg = " + std::to_string(parameters.n_pg) +
                                " must not be negative");
  }
  if (parameters.hill_climb_restarts < 1) {
    throw std::invalid_argument(
        "select_points: hill_climb_restarts = " + std::to_string(parameters.hill_climb_restarts) +
        " must be at least 1");
  }
  if (!(parameters.diversity_radius_m >= 0.0) || !std::isfinite(parameters.diversity_radius_m) ||
      !std::isfinite(parameters.diversity_penalty)) {
    throw std::invalid_argument(
        "select_points: diversity_radius_m = " + std::to_string(parameters.diversity_radius_m) +
        " and diversity_penalty = " + std::to_string(parameters.diversity_penalty) +
        " must be finite, the radius not negative");
  }
  if (!is_finite(start)) throw std::invalid_argument("select_points: the start is not finite");
  const Vec2 size = mission.bounds.size();
  if (!(size.x() > 0.0) || !(size.y() > 0.0) || !std::isfinite(size.x()) ||
      !std::isfinite(size.y())) {
    throw std::invalid_argument("select_points: the mission's bounds have no area");
  }
  if (!flight_space.is_free || !flight_space.is_reachable) {
    throw std::invalid_argument("select_points: the flight space lacks is_free or is_reachable");
  }
}

}  // namespace

double expected_point_utility(const Mission& mission, const SightBlockers& sight_blockers,
                              std::span<const ParticleSet> particles,
                              const MissionProgress& progress, const Vec2& p) {
  check_belief(mission, particles, progress);
  if (!is_finite(p)) throw std::invalid_argument("expected_point_utility: p is not finite");
  return unchecked_utility(mission, sight_blockers, particles, progress, p);
}

double expected_point_utility(const PlanningContext& context,
                              std::span<const ParticleSet> particles,
                              const MissionProgress& progress, const Vec2& p) {
  return expected_point_utility(context.mission(), context.sight_blockers(), particles, progress,
                                p);
}

double diversity_penalty(std::span<const FinishArea> finish_areas,
                         const PlannerParameters& parameters, std::span<const Vec2> selected,
                         const Vec2& p) {
  if (in_any(finish_areas, p) && std::none_of(selected.begin(), selected.end(), [&](const Vec2& q) {
        return in_any(finish_areas, q);
      })) {
    return 0.0;
  }
  const double radius_m = parameters.diversity_radius_m;
  if (!(radius_m > 0.0)) return 0.0;  // r_div = 0: no point penalises another
  const double radius_squared = radius_m * radius_m;
  double sum = 0.0;
  for (const Vec2& q : selected) {
    const double distance_squared = (q - p).squaredNorm();
    if (distance_squared < radius_squared) sum += 1.0 - std::sqrt(distance_squared) / radius_m;
  }
  return -parameters.diversity_penalty * sum;
}

double diversity_penalty(const PlanningContext& context, const PlannerParameters& parameters,
                         std::span<const Vec2> selected, const Vec2& p) {
  return diversity_penalty(context.mission().finish_areas, parameters, selected, p);
}

PointSelectionResult select_points(const Mission& mission, const SightBlockers& sight_blockers,
                                   const FlightSpace& flight_space,
                                   const PlannerParameters& parameters,
                                   std::span<const ParticleSet> particles,
                                   const MissionProgress& progress, const Vec2& start, Rng& rng) {
  check_selection_input(mission, flight_space, parameters, start);
  check_belief(mission, particles, progress);
  HillClimber climber(mission, sight_blockers, flight_space, parameters, particles, progress);
  for (int round = 0; round < parameters.n_pg; ++round) {
    for (const Candidate& candidate : climber.climb_round(rng)) {
      if (flight_space.is_reachable(start, candidate.point)) {
        climber.select(candidate.point);
        break;
      }
    }
  }
  std::uint64_t particles_per_evaluation = 0;
  for (const ParticleSet& set : particles) particles_per_evaluation += set.size();
  const std::uint64_t evaluations = climber.evaluations();
  return {climber.take_selected(), evaluations, evaluations * particles_per_evaluation};
}

}  // namespace aloft
