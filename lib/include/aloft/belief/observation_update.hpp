// The observation update of docs/model.md §3 on a ParticleSet: multiply each weight by the shared
// ObservationModel's likelihood of the tick's detection (or of its absence), then renormalise.
// The likelihood values come only from ObservationModel and visibility only from Camera::in_view
// and SightBlockers::clear; what is added here is the order of the work, so that the expensive part
// (line of sight) runs only for particles whose likelihood depends on it:
//  - with a detection at p', a particle farther than (P_max − ε)/α from p' has likelihood ε whether
//    visible or not, so its visibility is never computed (a squared-distance test, no sqrt);
//  - otherwise line of sight is tested only for particles in the camera's range and field of view.
// The result equals ObservationModel::weigh bit for bit (the tests check it). Stateless; any
// thread.
#pragma once

#include "aloft/belief/particle_set.hpp"
#include "aloft/geometry/line_of_sight.hpp"
#include "aloft/world/camera.hpp"
#include "aloft/world/observation_model.hpp"

#include <optional>
#include <span>

namespace aloft {

// weights[i] *= likelihood of `detection` (nothing: no detection) for a state at (x[i], y[i]).
// All three spans have the same length. `detection` must be finite (the Estimator checks).
void weigh_culled(const ObservationModel& model, const Camera& camera,
                  const SightBlockers& blockers, std::span<const double> x,
                  std::span<const double> y, const std::optional<Vec2>& detection,
                  std::span<double> weights);

// Normalises weights to sum 1 and floors each at kMinWeight (so no weight becomes subnormal or
// zero and later multiplications stay fast and finite), computing the effective sample size in
// the same pass. `consistent` is false, and the weights are set uniform, when their sum is not a
// positive finite number (e.g. β = 0 and no detection of a belief that was all visible): the
// observation contradicts the whole belief, which is kept as predicted.
inline constexpr double kMinWeight = 1e-200;
struct NormalisedWeights {
  bool consistent = true;
  double effective_sample_size = 0.0;  // (Σ w)² / Σ w² of the normalised weights
};
NormalisedWeights normalise_weights(std::span<double> weights);

}  // namespace aloft
