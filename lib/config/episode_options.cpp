#include "aloft/config/episode_options.hpp"

namespace aloft {

EpisodeOptions episode_options(const AloftConfig& config) {
  EpisodeOptions options;
  options.parameters = config.planner;
  options.dynamics = config.simulated_dynamics;
  options.executor = executor_options(config);
  options.planner = config.planner_kind;
  return options;
}

}  // namespace aloft
