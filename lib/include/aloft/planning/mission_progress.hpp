// MissionProgress: the part of the state that is known exactly and changes during an episode —
// which observation targets are classified and whether the agent has finished. A plain value.
#pragma once

#include <vector>

namespace aloft {

struct MissionProgress {
  std::vector<bool> classified;  // parallel to mission.agents; only targets can be true
  bool finished = false;
};

}  // namespace aloft
