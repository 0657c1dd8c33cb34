// MissionIntake: aloft-mavlink's gate for ALOFT_MISSION, with aloftd's rules
// (daemon/core/inputs.cpp): a message over its byte budget or with counts over their limits is
// refused unread, one that does not decode or check (bridge/mission_message.hpp) is refused,
// and the same mission again (aloft-sim repeats it every second; only utime differs) changes
// nothing. A mission that differs from the one in force replaces it. Refusals are counted, the
// last one kept in words. Pure; one owner, one thread.
#pragma once

#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aloft::mavlink_bridge {

class MissionIntake {
 public:
  enum class Filed { same, installed, refused };

  // One ALOFT_MISSION payload (its signature trailer cut off).
  Filed file(const void* data, int size) noexcept;

  // The mission in force; null before the first. Shared so that a holder outlives a change.
  const std::shared_ptr<const Mission>& mission() const { return mission_; }
  std::int64_t refused() const { return refused_; }
  const std::string& last_refusal() const { return last_refusal_; }

 private:
  Filed take(const void* data, int size);
  Filed refuse(std::string why);

  std::shared_ptr<const Mission> mission_;
  std::vector<std::uint8_t> content_;  // the mission's encoding, utime zeroed
  std::int64_t refused_ = 0;
  std::string last_refusal_;
};

}  // namespace aloft::mavlink_bridge
