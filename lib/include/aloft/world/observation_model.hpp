// ObservationModel: docs/model.md §3's sensor model, one object for both sides of it: the
// likelihoods the particle filters weigh with, and the draws the truth simulator makes, so the two
// can never drift apart. Built from a SensorSpec (validated here), then immutable; const methods,
// any thread (each with its own Rng for the draws).
//
// Likelihoods of one sensor tick for a state at p (visible = Camera::visible):
//   detection at p':  max(ε, P_max − α |p − p'|) if visible, else ε
//   no detection:     β if visible, else γ
//
// Draws (the simulator's truth), read from docs/model.md §3 as follows:
//  - A visible agent is detected with probability 1 − β, at its true position plus a radial noise
//    whose density IN THE PLANE is ∝ max(0, P_max − α r). In polar coordinates the area element
//    brings a factor r, so the distance r has density ∝ r (P_max − α r) on [0, R], R = P_max / α:
//    r = R · s with s ~ Beta(2, 2). s is drawn as the median of three U(0, 1), whose density is
//    exactly 6 s (1 − s) = Beta(2, 2). The bearing is uniform. The reported position is not
//    clipped to the world (a real sensor's noise does not know the map).
//  - An invisible agent gives a spurious detection with probability 1 − γ, uniform (by area) in
//    the camera's footprint: the sector of radius V_max and angle fov (the whole disc for an
//    omnidirectional camera). Parts of the sector in an obstacle's shadow are included: a false
//    positive is an artefact of the image, which covers the whole sector, and the filter's
//    likelihood ε for it does not depend on where it lands either.
#pragma once

#include <optional>
#include <span>

#include "aloft/core/random.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/geometry/vec2.hpp"
#include "aloft/world/camera.hpp"
#include "aloft/world/scenario.hpp"

namespace aloft {

class ObservationModel {
 public:
  // Throws std::invalid_argument naming the offending field when the spec is not a model:
  // rate_hz > 0, P_max > 0, α > 0, 0 < ε, 0 ≤ β < γ ≤ 1 are required.
  explicit ObservationModel(const SensorSpec& spec);

  const SensorSpec& spec() const { return spec_; }
  // R = P_max / α: the largest radial noise the simulator draws.
  double noise_radius_m() const { return spec_.p_max / spec_.alpha_per_m; }

  // The table above, for a state whose visibility is already known.
  double detection_likelihood(bool visible, double distance_m) const {
    if (!visible) return spec_.epsilon;
    const double value = spec_.p_max - spec_.alpha_per_m * distance_m;
    return value > spec_.epsilon ? value : spec_.epsilon;
  }
  double no_detection_likelihood(bool visible) const { return visible ? spec_.beta : spec_.gamma; }

  // The likelihood of `detection` (nothing: no detection) for a state at p.
  double likelihood(const Camera& camera, const SightBlockers& blockers, const Vec2& p,
                    const std::optional<Vec2>& detection) const;

  // Batch for the filters: weights[i] *= likelihood of `detection` for the state (x[i], y[i]).
  void weigh(const Camera& camera, const SightBlockers& blockers, std::span<const double> x,
             std::span<const double> y, const std::optional<Vec2>& detection,
             std::span<double> weights) const;

  // The simulator's draw for an agent whose truth is at p: a reported position, or nothing.
  std::optional<Vec2> draw(const Camera& camera, const SightBlockers& blockers, const Vec2& p,
                           Rng& rng) const;

  // The parts of `draw`, exposed for tests and for the planner's sampled observations.
  std::optional<Vec2> draw_visible(const Vec2& p, Rng& rng) const;
  std::optional<Vec2> draw_invisible(const Camera& camera, Rng& rng) const;
  double draw_noise_radius_m(Rng& rng) const;  // R · Beta(2, 2)
  static Vec2 draw_in_footprint(const Camera& camera, Rng& rng);

 private:
  SensorSpec spec_;
};

}  // namespace aloft
