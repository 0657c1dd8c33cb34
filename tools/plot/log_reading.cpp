#include "log_reading.hpp"

#include "aloft/core/file_checks.hpp"
#include "aloft/mission_t.hpp"
#include "bridge/mission_message.hpp"
#include "signature.hpp"

#include <algorithm>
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
    notes.push_back(channel + ": " + std::to_string(count.n) +
                    " event(s) skipped, the last: " + count.last);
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
  // Before liblcm opens it: a FIFO would block fopen, /dev/zero would be scanned for ever.
  const files::RegularFile regular(log_file);
  if (!regular.ok()) throw std::invalid_argument(log_file + ": " + regular.problem());
  lcm::LogFile log(log_file, "r");
  if (!log.good()) throw std::invalid_argument(log_file + ": cannot open as an LCM log");
  FILE* file = log.getFilePtr();
  const std::uint64_t size = regular.size_bytes();
  long events = 0;
  std::string stopped;  // why the reading stopped before the end of the file
  for (off_t event_start = ftello(file);
       event_start >= 0 && static_cast<std::uint64_t>(event_start) < size;
       event_start = ftello(file)) {
    // liblcm trusts an event's lengths: one claiming 2 GiB made it crash. Checked first.
    const files::LogEventCheck check = files::check_next_log_event(file, size);
    const lcm::LogEvent* event = check.header ? log.readNextEvent() : nullptr;
    if (event == nullptr) {
      stopped = "the log cannot be read on from byte " + std::to_string(event_start) + " of " +
                std::to_string(size) + ": its event " + std::to_string(events + 1) + " " +
                (check.header ? "does not read as an event" : check.problem) + "; drawn: the " +
                std::to_string(events) + " event(s) before it";
      break;
    }
    ++events;
    // A signed bus's record (bus/signature.hpp): each event without its signature trailer.
    lcm::LogEvent payload = *event;
    payload.datalen = static_cast<std::int32_t>(bus::payload_size_bytes(
        {static_cast<const std::uint8_t*>(event->data),
         static_cast<std::size_t>(std::max<std::int32_t>(0, event->datalen))}));
    on_event(payload);
  }
  if (!stopped.empty()) notes.push_back(std::move(stopped));
}

}  // namespace aloft::plot
