// ViewState: what aloft-view knows of a bus — the latest message of each ALOFT_* channel,
// decoded, the vehicle's track, and per channel how many messages came, how many could not be
// decoded and when the last one arrived — as the JSON documents the page and scripts read
// (GET /state, the updates of GET /events; tools/view/README.md lists their fields). Pure: it is
// fed raw message bytes with the time they arrived (µs of whatever clock the caller keeps: the
// wall clock live, the log's timestamps in a replay) and never reads a clock itself. Not
// synchronised: the caller (aloft-view's Hub) serialises every call.
#pragma once

#include "aloft/config/config.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace aloft::view {

// What the state counts per channel.
struct ChannelHealth {
  std::uint64_t messages = 0;  // decoded
  std::uint64_t invalid = 0;   // could not be decoded as the channel's type
  std::int64_t last_utime = -1;
  std::vector<std::int64_t> recent_utimes;  // of the last kRateWindow decoded messages
};

class ViewState {
 public:
  // The channel names to listen to (the daemon's config: daemon.channels).
  explicit ViewState(const ChannelNames& channels);

  // Every channel of `channels`, in a fixed order (what a driver subscribes to).
  std::vector<std::string> channel_names() const;

  // Decodes one message of `channel` received at `utime`. False, and counted as invalid, when the
  // bytes are not a message of the channel's type (or the channel is not one of ours), hold a
  // non-finite number where a position, time or score belongs, or cannot be decoded at all (out
  // of memory): nothing escapes, and the state is then unchanged. A new
  // mission (one that differs from the last in any field), or a vehicle whose sim time went
  // backwards (the simulator restarted), starts a new track.
  bool apply(const std::string& channel, const void* data, std::size_t size, std::int64_t utime);

  // Forgets everything (a replay seeking backwards starts over).
  void clear();

  // Changes to the state so far (each accepted message is one).
  std::uint64_t sequence() const { return sequence_; }

  // The whole state as GET /state serves it: mission included, health as of `now_utime`.
  nlohmann::json state(std::int64_t now_utime) const;
  // One update as GET /events sends it: the state without the mission, whose identity
  // (`mission_id`) says when to fetch /state again.
  nlohmann::json update(std::int64_t now_utime) const;

  static constexpr std::size_t kTrackPoints = 4000;  // the newest kept, older ones thinned
  static constexpr std::size_t kRateWindow = 20;

 private:
  bool decode(const std::string& channel, const void* data, std::size_t size);
  void add_track_point(double x, double y);
  nlohmann::json health(std::int64_t now_utime) const;

  ChannelNames channels_;
  std::map<std::string, ChannelHealth> health_;
  std::uint64_t sequence_ = 0;
  std::uint64_t invalid_total_ = 0;
  std::uint64_t mission_id_ = 0;  // bumped at every new mission
  double last_sim_time_s_ = -1.0;
  std::uint64_t plans_ = 0;
  std::vector<std::int64_t> plan_utimes_;  // arrival of the last kRateWindow plans
  nlohmann::json mission_, vehicle_, camera_, belief_, plan_, status_, score_, command_;
  nlohmann::json classified_ = nlohmann::json::array();
  std::vector<std::array<double, 2>> track_;
};

// A state document's text as aloft-view serves it. A string off the bus is any bytes, not always
// UTF-8; invalid sequences come out as U+FFFD, where a plain dump() would throw (found by
// tests/fuzz's view_state target: one mission name cost every later GET /state).
std::string serialised(const nlohmann::json& document);

}  // namespace aloft::view
