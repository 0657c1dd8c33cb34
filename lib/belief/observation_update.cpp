#include "aloft/belief/observation_update.hpp"

#include <algorithm>
#include <cmath>

namespace aloft {
namespace {

// Squared radius beyond which a detection's likelihood is ε for every state: P_max − α d ≤ ε there.
// Widened by a relative 1e-9 so that rounding in P_max − α d cannot leave a culled state with a
// value just above ε.
double detection_support_sq(const SensorSpec& spec) {
  const double radius_m = std::max(0.0, (spec.p_max - spec.epsilon) / spec.alpha_per_m);
  const double widened_m = radius_m * (1.0 + 1e-9) + 1e-9;
  return widened_m * widened_m;
}

}  // namespace

void weigh_culled(const ObservationModel& model, const Camera& camera,
                  const SightBlockers& blockers, std::span<const double> x,
                  std::span<const double> y, const std::optional<Vec2>& detection,
                  std::span<double> weights) {
  const std::size_t n = weights.size();
  if (!detection) {
    const double seen = model.no_detection_likelihood(true);
    const double unseen = model.no_detection_likelihood(false);
    for (std::size_t i = 0; i < n; ++i) {
      weights[i] *= camera.visible(Vec2(x[i], y[i]), blockers) ? seen : unseen;
    }
    return;
  }
  const Vec2& reported = *detection;
  const double support_sq = detection_support_sq(model.spec());
  const double floor = model.detection_likelihood(false, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p(x[i], y[i]);
    const Vec2 offset = p - reported;
    if (offset.squaredNorm() > support_sq) {
      weights[i] *= floor;
      continue;
    }
    weights[i] *= model.detection_likelihood(camera.visible(p, blockers), offset.norm());
  }
}

NormalisedWeights normalise_weights(std::span<double> weights) {
  const auto n = static_cast<double>(weights.size());
  double total = 0.0;
  for (const double w : weights) total += w;
  if (!(total > 0.0) || !std::isfinite(total)) {
    std::fill(weights.begin(), weights.end(), weights.empty() ? 0.0 : 1.0 / n);
    return {false, n};
  }
  const double scale = 1.0 / total;
  double sum = 0.0, sum_sq = 0.0;
  for (double& w : weights) {
    w = std::max(w * scale, kMinWeight);
    sum += w;
    sum_sq += w * w;
  }
  return {true, sum * sum / sum_sq};
}

}  // namespace aloft
