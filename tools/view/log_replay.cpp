#include "log_replay.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace aloft::view {

LoadedLog load_log(const std::string& path) {
  LoadedLog loaded;
  // LogFile reports an unreadable file only as !good(); fopen says why.
  if (FILE* probe = std::fopen(path.c_str(), "rb")) {
    std::fclose(probe);
  } else {
    loaded.error = path + ": cannot open it for reading";
    return loaded;
  }
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    loaded.error = path + ": not an LCM log file";
    return loaded;
  }
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    const auto* bytes = static_cast<const std::uint8_t*>(event->data);
    loaded.events.push_back(
        {event->timestamp, event->channel,
         std::vector<std::uint8_t>(bytes, bytes + std::max<std::int32_t>(0, event->datalen))});
  }
  if (loaded.events.empty()) loaded.error = path + ": holds no LCM event (empty, or not a log)";
  return loaded;
}

LogReplay::LogReplay(std::vector<LogEvent> events) : events_(std::move(events)) {}

double LogReplay::duration_s() const {
  return static_cast<double>(events_.back().utime - events_.front().utime) * 1e-6;
}

std::int64_t LogReplay::head_utime() const {
  return events_.front().utime + static_cast<std::int64_t>(position_s_ * 1e6);
}

bool LogReplay::seek(double position_s) {
  const double target = std::clamp(position_s, 0.0, duration_s());
  const bool backwards = target < position_s_;
  if (backwards) next_ = 0;
  position_s_ = target;
  return backwards;
}

std::vector<const LogEvent*> LogReplay::advance(double wall_dt_s) {
  if (playing_) {
    position_s_ = std::min(duration_s(), position_s_ + std::max(0.0, wall_dt_s) * speed_);
    if (position_s_ >= duration_s()) playing_ = false;
  }
  const std::int64_t head = head_utime();
  std::vector<const LogEvent*> passed;
  while (next_ < events_.size() && events_[next_].utime <= head) {
    passed.push_back(&events_[next_++]);
  }
  return passed;
}

}  // namespace aloft::view
