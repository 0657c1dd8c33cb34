#include "aloft/world/observation_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace aloft {
namespace {

[[noreturn]] void reject(const char* field, double value, const char* rule) {
  std::ostringstream message;
  message << "sensor." << field << " = " << value << " is invalid: " << rule;
  throw std::invalid_argument(message.str());
}

}  // namespace

ObservationModel::ObservationModel(const SensorSpec& spec) : spec_(spec) {
  // Written as negations so that NaN fails every check.
  if (!(spec.rate_hz > 0.0) || !std::isfinite(spec.rate_hz))
    reject("rate_hz", spec.rate_hz, "needs 0 < rate_hz < inf");
  if (!(spec.p_max > 0.0) || !std::isfinite(spec.p_max))
    reject("p_max", spec.p_max, "needs 0 < P_max < inf");
  if (!(spec.alpha_per_m > 0.0) || !std::isfinite(spec.alpha_per_m))
    reject("alpha_per_m", spec.alpha_per_m, "needs 0 < alpha < inf");
  if (!(spec.epsilon > 0.0) || !std::isfinite(spec.epsilon))
    reject("epsilon", spec.epsilon, "needs 0 < epsilon < inf");
  if (!(spec.beta >= 0.0 && spec.beta < 1.0)) reject("beta", spec.beta, "needs 0 <= beta < 1");
  if (!(spec.gamma > spec.beta && spec.gamma <= 1.0))
    reject("gamma", spec.gamma, "needs beta < gamma <= 1");
}

double ObservationModel::likelihood(const Camera& camera, const SightBlockers& blockers,
                                    const Vec2& p, const std::optional<Vec2>& detection) const {
  const bool visible = camera.visible(p, blockers);
  return detection ? detection_likelihood(visible, (p - *detection).norm())
                   : no_detection_likelihood(visible);
}

void ObservationModel::weigh(const Camera& camera, const SightBlockers& blockers,
                             std::span<const double> x, std::span<const double> y,
                             const std::optional<Vec2>& detection,
                             std::span<double> weights) const {
  for (std::size_t i = 0, n = weights.size(); i < n; ++i) {
    weights[i] *= likelihood(camera, blockers, Vec2(x[i], y[i]), detection);
  }
}

std::optional<Vec2> ObservationModel::draw(const Camera& camera, const SightBlockers& blockers,
                                           const Vec2& p, Rng& rng) const {
  return camera.visible(p, blockers) ? draw_visible(p, rng) : draw_invisible(camera, rng);
}

std::optional<Vec2> ObservationModel::draw_visible(const Vec2& p, Rng& rng) const {
  if (rng.bernoulli(spec_.beta)) return std::nullopt;
  const double radius_m = draw_noise_radius_m(rng);
  const double bearing_rad = rng.uniform(0.0, 2.0 * std::numbers::pi);
  return Vec2(p.x() + radius_m * std::cos(bearing_rad), p.y() + radius_m * std::sin(bearing_rad));
}

std::optional<Vec2> ObservationModel::draw_invisible(const Camera& camera, Rng& rng) const {
  if (rng.bernoulli(spec_.gamma)) return std::nullopt;
  return draw_in_footprint(camera, rng);
}

double ObservationModel::draw_noise_radius_m(Rng& rng) const {
  const double a = rng.uniform();
  const double b = rng.uniform();
  const double c = rng.uniform();
  const double median = std::max(std::min(a, b), std::min(std::max(a, b), c));
  return noise_radius_m() * median;
}

Vec2 ObservationModel::draw_in_footprint(const Camera& camera, Rng& rng) {
  // Uniform by area in a sector: the radius's CDF is r² / R², so r = R sqrt(U).
  const double radius_m = camera.range_m() * std::sqrt(rng.uniform());
  const double spread_rad = std::min(camera.fov_rad(), 2.0 * std::numbers::pi);
  const double bearing_rad = camera.heading_rad() + spread_rad * (rng.uniform() - 0.5);
  return camera.position() + radius_m * Vec2(std::cos(bearing_rad), std::sin(bearing_rad));
}

}  // namespace aloft
