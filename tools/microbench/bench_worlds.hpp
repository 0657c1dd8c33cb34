// Random queries in the paper's 200 x 200 m worlds, shared by the benchmark files (the worlds
// themselves come from make_random_world). Single-threaded: each benchmark builds its own fixtures.
#pragma once

#include "aloft/core/random.hpp"
#include "aloft/geometry/vec2.hpp"

#include <cstdint>
#include <vector>

namespace aloft::bench {

inline constexpr double kWorldSize_m = 200.0;

// `count` points uniform in the world.
std::vector<Vec2> random_points(Rng& rng, std::size_t count);

}  // namespace aloft::bench
