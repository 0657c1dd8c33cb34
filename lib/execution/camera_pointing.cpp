#include "aloft/execution/camera_pointing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

namespace aloft {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Relative tolerance within which two candidates' sums count as equal: far above the rounding of
// a sum of 1500 terms (≈ 1500 · 2⁻⁵³ ≈ 2e-13), far below any difference one particle makes.
constexpr double kTieTolerance = 1e-9;

struct Scores {
  std::vector<double> relevance;
  std::vector<double> centring;
};

// What one agent contributes per particle: amplitude · exp(−decay · d).
struct Term {
  double amplitude = 0.0;
  double decay_per_m = 0.0;
};

std::string agent_name(const Mission& mission, std::size_t i) {
  return "agent " + std::to_string(i) + " ('" + mission.agents[i].id + "')";
}

double checked_decay(const Mission& mission, std::size_t i, double radius_m, const char* what) {
  if (!(radius_m > 0.0) || !std::isfinite(radius_m))
    throw std::invalid_argument("camera pointing: " + agent_name(mission, i) + " has " + what +
                                " = " + std::to_string(radius_m) +
                                "; it must be positive and finite");
  return std::numbers::ln10 / radius_m;
}

void check_input(const Vec2& vehicle, const BeliefSnapshot& belief, const Mission& mission,
                 const std::vector<bool>& classified, const CameraPointingOptions& options) {
  if (!std::isfinite(vehicle.x()) || !std::isfinite(vehicle.y()))
    throw std::invalid_argument("camera pointing: the vehicle position is not finite");
  if (belief.agents.size() != mission.agents.size())
    throw std::invalid_argument("camera pointing: the belief has " +
                                std::to_string(belief.agents.size()) + " agents, the mission " +
                                std::to_string(mission.agents.size()));
  if (!classified.empty() && classified.size() != mission.agents.size())
    throw std::invalid_argument("camera pointing: " + std::to_string(classified.size()) +
                                " classified flags for " + std::to_string(mission.agents.size()) +
                                " agents");
  if (options.candidate_count < 1)
    throw std::invalid_argument("camera pointing: candidate_count = " +
                                std::to_string(options.candidate_count) + "; it must be ≥ 1");
  if (options.only_agent < -1 || options.only_agent >= static_cast<int>(mission.agents.size()))
    throw std::invalid_argument("camera pointing: only_agent = " +
                                std::to_string(options.only_agent) + " is not an agent index");
  const VehicleSpec& v = mission.vehicle;
  if (!(v.camera_range_m > 0.0) || !std::isfinite(v.camera_range_m) || !(v.camera_fov_rad > 0.0) ||
      !std::isfinite(v.camera_fov_rad))
    throw std::invalid_argument(
        "camera pointing: the camera range (" + std::to_string(v.camera_range_m) + " m) and fov (" +
        std::to_string(v.camera_fov_rad) + " rad) must be positive and finite");
  for (std::size_t i = 0; i < belief.agents.size(); ++i) {
    const ParticleSet& p = belief.agents[i].particles;
    if (p.x.size() != p.size() || p.y.size() != p.size())
      throw std::invalid_argument("camera pointing: the particles of " + agent_name(mission, i) +
                                  " have " + std::to_string(p.x.size()) + " x, " +
                                  std::to_string(p.y.size()) + " y and " +
                                  std::to_string(p.size()) + " weights");
  }
}

// The term of agent i, or amplitude 0 when it does not count.
Term term_of(const Mission& mission, std::size_t i, const std::vector<bool>& classified,
             const CameraPointingOptions& options) {
  if (options.only_agent >= 0 && static_cast<std::size_t>(options.only_agent) != i) return {};
  const AgentSpec& spec = mission.agents[i];
  if (spec.kind == AgentKind::danger)
    return {std::abs(spec.c_max_per_s),
            checked_decay(mission, i, spec.cost_radius_m, "cost_radius_m (C_R)")};
  const bool done = !classified.empty() && classified[i];
  if (done && options.only_agent < 0) return {};
  return {spec.reward, checked_decay(mission, i, spec.classification_radius_m,
                                     "classification_radius_m (Cl_R)")};
}

Scores score(const Vec2& vehicle, const BeliefSnapshot& belief, const Mission& mission,
             const std::vector<bool>& classified, const SightBlockers& blockers,
             const CameraPointingOptions& options) {
  check_input(vehicle, belief, mission, classified, options);
  const int n = options.candidate_count;
  const double step_rad = kTwoPi / n;
  const double range_m = mission.vehicle.camera_range_m;
  const double fov_rad = mission.vehicle.camera_fov_rad;
  const double half_fov_rad = 0.5 * fov_rad;
  const double cos_half_fov = std::cos(half_fov_rad);
  const bool omnidirectional = fov_rad >= kTwoPi;

  // Axes computed as Camera computes its own, so the in-view test below is Camera::in_view's.
  std::vector<Vec2> axes(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double h = candidate_heading_rad(k, n);
    axes[static_cast<std::size_t>(k)] = Vec2(std::cos(h), std::sin(h));
  }

  Scores s{std::vector<double>(static_cast<std::size_t>(n), 0.0),
           std::vector<double>(static_cast<std::size_t>(n), 0.0)};
  auto add = [&](int k, double relevance, double cos_off_axis) {
    s.relevance[static_cast<std::size_t>(k)] += relevance;
    s.centring[static_cast<std::size_t>(k)] += relevance * cos_off_axis;
  };

  for (std::size_t i = 0; i < belief.agents.size(); ++i) {
    const Term term = term_of(mission, i, classified, options);
    if (term.amplitude == 0.0) continue;
    const ParticleSet& particles = belief.agents[i].particles;
    for (std::size_t j = 0; j < particles.size(); ++j) {
      const double w = particles.weight[j];
      if (!(w > 0.0)) continue;
      const Vec2 p(particles.x[j], particles.y[j]);
      const Vec2 offset = p - vehicle;
      const double distance_sq = offset.squaredNorm();
      if (!(distance_sq <= range_m * range_m)) continue;  // also drops NaN positions
      if (!blockers.clear(vehicle, p)) continue;
      const double distance_m = std::sqrt(distance_sq);
      const double relevance = w * term.amplitude * std::exp(-term.decay_per_m * distance_m);
      if (omnidirectional || distance_sq == 0.0) {
        for (int k = 0; k < n; ++k)
          add(k, relevance,
              distance_sq == 0.0 ? 1.0
                                 : offset.dot(axes[static_cast<std::size_t>(k)]) / distance_m);
        continue;
      }
      const double bearing_rad = std::atan2(offset.y(), offset.x());
      // The candidates within ±fov/2 of the bearing, one more either side for rounding; each
      // decided by Camera's test.
      const int lo = static_cast<int>(std::floor((bearing_rad - half_fov_rad) / step_rad)) - 1;
      int hi = static_cast<int>(std::ceil((bearing_rad + half_fov_rad) / step_rad)) + 1;
      if (hi - lo + 1 > n) hi = lo + n - 1;  // a footprint wider than the circle: each once
      for (int m = lo; m <= hi; ++m) {
        const int k = ((m % n) + n) % n;
        const double dot = offset.dot(axes[static_cast<std::size_t>(k)]);
        if (dot >= cos_half_fov * distance_m) add(k, relevance, dot / distance_m);
      }
    }
  }
  return s;
}

CameraChoice pick(const Scores& s, int n) {
  double best = 0.0;
  for (double r : s.relevance) best = std::max(best, r);
  const double relevance_floor = best - kTieTolerance * best;
  double best_centring = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k)
    if (s.relevance[static_cast<std::size_t>(k)] >= relevance_floor)
      best_centring = std::max(best_centring, s.centring[static_cast<std::size_t>(k)]);
  const double centring_floor = best_centring - kTieTolerance * std::abs(best_centring);
  for (int k = 0; k < n; ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (s.relevance[u] >= relevance_floor && s.centring[u] >= centring_floor)
      return {k, candidate_heading_rad(k, n), s.relevance[u]};
  }
  return {0, 0.0, s.relevance[0]};  // unreachable: the best candidate passes both floors
}

}  // namespace

double candidate_heading_rad(int index, int candidate_count) {
  return kTwoPi * static_cast<double>(index) / static_cast<double>(candidate_count);
}

std::vector<double> camera_heading_relevance(const Vec2& vehicle, const BeliefSnapshot& belief,
                                             const Mission& mission,
                                             const std::vector<bool>& classified,
                                             const SightBlockers& blockers,
                                             const CameraPointingOptions& options) {
  return score(vehicle, belief, mission, classified, blockers, options).relevance;
}

CameraChoice choose_camera_heading(const Vec2& vehicle, const BeliefSnapshot& belief,
                                   const Mission& mission, const std::vector<bool>& classified,
                                   const SightBlockers& blockers,
                                   const CameraPointingOptions& options) {
  return pick(score(vehicle, belief, mission, classified, blockers, options),
              options.candidate_count);
}

CameraChoice target_camera_heading(const Vec2& vehicle, const BeliefSnapshot& belief,
                                   const Mission& mission, int target,
                                   const SightBlockers& blockers, double fallback_heading_rad,
                                   int candidate_count) {
  if (target < 0 || target >= static_cast<int>(mission.agents.size()))
    throw std::invalid_argument("camera pointing: target " + std::to_string(target) +
                                " is not an agent index (" + std::to_string(mission.agents.size()) +
                                " agents)");
  CameraPointingOptions options;
  options.candidate_count = candidate_count;
  options.only_agent = target;
  const CameraChoice best = choose_camera_heading(vehicle, belief, mission, {}, blockers, options);
  if (best.relevance > 0.0) return best;

  // Nothing of the target visible: look where it most probably is.
  const ParticleSet& particles = belief.agents[static_cast<std::size_t>(target)].particles;
  Vec2 mean(0.0, 0.0);
  double total = 0.0;
  for (std::size_t j = 0; j < particles.size(); ++j) {
    mean += particles.weight[j] * Vec2(particles.x[j], particles.y[j]);
    total += particles.weight[j];
  }
  const Vec2 offset = total > 0.0 ? Vec2(mean / total - vehicle) : Vec2(0.0, 0.0);
  if (!(offset.squaredNorm() > 0.0)) return {-1, fallback_heading_rad, 0.0};
  double heading_rad = std::atan2(offset.y(), offset.x());
  if (heading_rad < 0.0) heading_rad += kTwoPi;
  return {-1, heading_rad, 0.0};
}

}  // namespace aloft
