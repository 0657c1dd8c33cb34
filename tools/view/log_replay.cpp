#include "log_replay.hpp"

#include "aloft/core/file_checks.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace aloft::view {

LoadedLog load_log(const std::string& path) {
  LoadedLog loaded;
  // Before liblcm opens it: a FIFO would block fopen, /dev/zero would be scanned for ever.
  const files::RegularFile regular(path);
  if (!regular.ok()) {
    loaded.error = path + ": " + regular.problem();
    return loaded;
  }
  lcm::LogFile log(path, "r");
  if (!log.good()) {
    loaded.error = path + ": not an LCM log file";
    return loaded;
  }
  FILE* file = log.getFilePtr();
  const std::uint64_t size = regular.size_bytes();
  std::string stopped;
  for (off_t at = ftello(file); at >= 0 && static_cast<std::uint64_t>(at) < size;
       at = ftello(file)) {
    // liblcm trusts an event's lengths: one claiming 2 GiB made it crash. Checked first.
    const files::LogEventCheck check = files::check_next_log_event(file, size);
    const lcm::LogEvent* event = check.header ? log.readNextEvent() : nullptr;
    if (event == nullptr) {
      stopped = "event " + std::to_string(loaded.events.size() + 1) + " at byte " +
                std::to_string(at) + " of " + std::to_string(size) + " " +
                (check.header ? "does not read as an event" : check.problem);
      break;
    }
    const auto* bytes = static_cast<const std::uint8_t*>(event->data);
    loaded.events.push_back(
        {event->timestamp, event->channel,
         std::vector<std::uint8_t>(bytes, bytes + std::max<std::int32_t>(0, event->datalen))});
  }
  if (loaded.events.empty()) {
    loaded.error =
        path + ": holds no LCM event (" + (stopped.empty() ? std::string("empty") : stopped) + ")";
  } else if (!stopped.empty()) {
    loaded.notes.push_back(path + ": " + stopped + "; replayed: the " +
                           std::to_string(loaded.events.size()) + " event(s) before it");
  }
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
