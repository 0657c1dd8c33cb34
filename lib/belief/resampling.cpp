#include "aloft/belief/resampling.hpp"

namespace aloft {

double effective_sample_size(std::span<const double> weights) {
  double sum = 0.0, sum_sq = 0.0;
  for (const double w : weights) {
    sum += w;
    sum_sq += w * w;
  }
  return sum_sq > 0.0 ? sum * sum / sum_sq : 0.0;
}

void systematic_indices(std::span<const double> weights, double u0,
                        std::span<std::size_t> indices) {
  const std::size_t n = weights.size();
  const std::size_t m = indices.size();
  if (n == 0 || m == 0) return;
  double total = 0.0;
  for (const double w : weights) total += w;
  const double step = total / static_cast<double>(m);
  // Particle i owns [cumulative_{i−1}, cumulative_i); both the points and the cumulative sum only
  // move forward, so the walk is one pass. Each point is computed afresh from j rather than
  // accumulated, so rounding does not drift over M points; the last particle takes any point that
  // rounding pushes past the end of the sum.
  std::size_t i = 0;
  double cumulative = weights[0];
  for (std::size_t j = 0; j < m; ++j) {
    const double point = (u0 + static_cast<double>(j)) * step;
    while (cumulative <= point && i + 1 < n) cumulative += weights[++i];
    indices[j] = i;
  }
}

}  // namespace aloft
