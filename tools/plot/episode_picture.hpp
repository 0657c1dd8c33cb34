// The episode picture: one lock-step episode (aloft-bench's run_episode, Table 1) drawn — the
// flown track with camera footprints, the agents' true and believed tracks, and a timeline of the
// score's terms. Any thread, one canvas each.
#pragma once

#include "canvas.hpp"

#include "aloft/execution/episode.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>

namespace aloft::plot {

struct EpisodeScene {
  Scenario scenario;
  EpisodeResult result;
  EpisodeTrace trace;
};

// Flies the episode with the default configuration (SD counted) and episode seed `seed`.
EpisodeScene episode_scene(const Scenario& scenario, std::uint64_t seed);

void episode_picture(Canvas& canvas, const EpisodeScene& scene);

}  // namespace aloft::plot
