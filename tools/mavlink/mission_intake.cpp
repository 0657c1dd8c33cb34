#include "mission_intake.hpp"

#include "aloft/mission_t.hpp"
#include "bridge/message_budget.hpp"
#include "bridge/mission_message.hpp"
#include "lcm_codec.hpp"

#include <algorithm>
#include <utility>

namespace aloft::mavlink_bridge {
namespace {

// utime follows the fingerprint; the rest of the encoding is the mission's content.
constexpr std::size_t kUtimeOffset = bridge::wire::kFingerprint;

std::vector<std::uint8_t> content_of(const void* data, std::size_t size) {
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  std::vector<std::uint8_t> content(bytes, bytes + size);
  if (content.size() >= kUtimeOffset + bridge::wire::kInt64)
    std::fill_n(content.begin() + kUtimeOffset, bridge::wire::kInt64, std::uint8_t{0});
  return content;
}

}  // namespace

MissionIntake::Filed MissionIntake::refuse(std::string why) {
  ++refused_;
  last_refusal_ = std::move(why);
  return Filed::refused;
}

MissionIntake::Filed MissionIntake::file(const void* data, int size) noexcept {
  try {
    return take(data, size);
  } catch (...) {
    ++refused_;
    try {
      last_refusal_ = "filing it failed (out of memory?)";
    } catch (...) {
    }
    return Filed::refused;
  }
}

MissionIntake::Filed MissionIntake::take(const void* data, int size) {
  if (data == nullptr || size < 0) return refuse("does not decode");
  const auto bytes = static_cast<std::size_t>(size);
  if (std::string why = bridge::over_budget(bytes, bridge::kMissionBudget_bytes); !why.empty())
    return refuse(why);
  const bridge::CountCheck counts = bridge::check_mission_counts(data, bytes);
  if (!counts.problem.empty())
    return refuse(counts.over_limit ? counts.problem : "malformed: " + counts.problem);
  std::vector<std::uint8_t> content = content_of(data, bytes);
  if (mission_ && content == content_) return Filed::same;
  const bus::DecodeResult<mission_t> wire = bus::decode<mission_t>(data, bytes);
  if (!wire) return refuse(wire.reason());
  bridge::MissionDecodeResult decoded = bridge::from_message(*wire.message);
  if (!decoded.mission) {
    std::string why = decoded.errors.empty() ? "invalid" : decoded.errors.front();
    if (decoded.errors.size() > 1)
      why += " (and " + std::to_string(decoded.errors.size() - 1) + " more)";
    return refuse(why);
  }
  auto mission = std::make_shared<const Mission>(std::move(*decoded.mission));
  content_ = std::move(content);
  mission_ = std::move(mission);
  return Filed::installed;
}

}  // namespace aloft::mavlink_bridge
