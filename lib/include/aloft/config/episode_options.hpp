// The lock-step episode's options of a configuration, as the bench and aloft-plot fly them. Here in
// config, on top of execution, because run_episode knows nothing of AloftConfig (the layering of
// docs/architecture.md). A pure function; any thread.
#pragma once

#include "aloft/config/config.hpp"
#include "aloft/execution/episode.hpp"

namespace aloft {

// The options of `config`: parameters = config.planner, dynamics = config.simulated_dynamics,
// executor = executor_options(config), planner = config.planner_kind; no budget.
EpisodeOptions episode_options(const AloftConfig& config);

}  // namespace aloft
