// The episode picture: one lock-step episode (aloft-bench's run_episode, Table 1) drawn — the
// flown track with camera footprints, the agents' true and believed tracks, and a timeline of the
// score's terms. Any thread, one canvas each.
#pragma once

#include "canvas.hpp"

#include "aloft/execution/episode.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace aloft::plot {

// A stretch of a daemon run in which its failsafe held the vehicle hovering (ALOFT_STATUS).
struct FailsafeInterval {
  double begin_s = 0.0, end_s = 0.0;  // sim time
  std::string state;                  // the status's text at its start
};

struct EpisodeScene {
  Scenario scenario;
  EpisodeResult result;
  EpisodeTrace trace;
  std::vector<FailsafeInterval> failsafes;  // from a log; none for a lock-step episode
  // From a log: what its reading skipped or could not reach, one line each (empty otherwise).
  std::vector<std::string> notes;
};

// Flies the episode with the default configuration (SD counted) and episode seed `seed`.
EpisodeScene episode_scene(const Scenario& scenario, std::uint64_t seed);

// The episode of a daemon run, from an lcm-logger file of its bus: the mission (its first
// ALOFT_MISSION), the vehicle's states, the camera of each ALOFT_DETECTIONS, the believed means of
// ALOFT_BELIEF and the running ALOFT_SCORE, sampled every 0.5 s of sim time, and the stretches in
// which ALOFT_STATUS reported a hovering failsafe (timed by the vehicle state before each
// status). The agents' truth is not on the bus, so the picture has believed tracks only. Events
// are checked as aloftd checks them (daemon/bridge); one that does not decode or check is skipped
// and counted in `notes`, as is a tail the reader cannot frame (a log cut off mid-event, or
// corrupt). Throws std::invalid_argument, naming the file, for one that does not open or holds no
// valid mission or no valid vehicle state.
EpisodeScene episode_scene_from_log(const std::string& log_file);

void episode_picture(Canvas& canvas, const EpisodeScene& scene);

}  // namespace aloft::plot
