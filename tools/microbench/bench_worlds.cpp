#include "bench_worlds.hpp"

namespace aloft::bench {

std::vector<Vec2> random_points(Rng& rng, std::size_t count) {
  std::vector<Vec2> points;
  points.reserve(count);
  for (std::size_t i = 0; i < count; ++i)
    points.emplace_back(rng.uniform(0.0, kWorldSize_m), rng.uniform(0.0, kWorldSize_m));
  return points;
}

}  // namespace aloft::bench
