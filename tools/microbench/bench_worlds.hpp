// Random obstacle sets of the paper's world family (MODEL.md §1: 4–8 obstacles 10–40 m across in
// a 200 x 200 m world) and random queries in them, shared by the benchmark files. Single-threaded:
// each benchmark builds its own fixtures.
#pragma once

#include "aloft/core/random.hpp"
#include "aloft/geometry/polygon.hpp"

#include <cstdint>
#include <vector>

namespace aloft::bench {

inline constexpr double kWorldSize_m = 200.0;

// 4–8 valid polygons (convex, star-shaped, L and U outlines, randomly turned), 10–40 m across,
// with disjoint bounding boxes. Generated here rather than by make_random_world so the geometry
// benchmarks depend on geometry alone.
std::vector<Polygon> random_obstacles(Rng& rng);

// `count` points uniform in the world.
std::vector<Vec2> random_points(Rng& rng, std::size_t count);

}  // namespace aloft::bench
