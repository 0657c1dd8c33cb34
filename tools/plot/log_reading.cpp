#include "log_reading.hpp"

#include "aloft/mission_t.hpp"
#include "bridge/mission_message.hpp"

#include <cstdio>
#include <stdexcept>

namespace aloft::plot {

void SkipCounts::add(const std::string& channel, const std::string& why) {
  Count& count = counts_[channel];
  ++count.n;
  count.last = why;
}

void SkipCounts::report(std::vector<std::string>& notes) const {
  for (const auto& [channel, count] : counts_) {
    notes.push_back(channel + ": " + std::to_string(count.n) + " event(s) skipped, the last: " +
                    count.last);
  }
}

std::optional<Mission> mission_of(const lcm::LogEvent& event, SkipCounts& skipped) {
  const auto message = skipped.decoded<mission_t>(event);
  if (!message) return std::nullopt;
  bridge::MissionDecodeResult result = bridge::from_message(*message);
  if (!result.mission)
    skipped.add(event.channel, result.errors.empty() ? "invalid" : result.errors.front());
  return std::move(result.mission);
}

void read_log(const std::string& log_file,
              const std::function<void(const lcm::LogEvent&)>& on_event,
              std::vector<std::string>& notes) {
  lcm::LogFile log(log_file, "r");
  if (!log.good()) throw std::invalid_argument(log_file + ": cannot open as an LCM log");
  FILE* file = log.getFilePtr();
  long events = 0;
  off_t event_start = ftello(file);
  for (const lcm::LogEvent* event = log.readNextEvent(); event != nullptr;
       event_start = ftello(file), event = log.readNextEvent()) {
    ++events;
    on_event(*event);
  }
  fseeko(file, 0, SEEK_END);
  const off_t size = ftello(file);
  if (event_start >= 0 && event_start < size) {
    notes.push_back("the log cannot be read on from byte " + std::to_string(event_start) + " of " +
                    std::to_string(size) + " (a truncated or corrupt event); drawn: the " +
                    std::to_string(events) + " event(s) before it");
  }
}

}  // namespace aloft::plot
