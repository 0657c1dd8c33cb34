// Reading an lcm-logger file of aloft's bus for a picture: every event handed over in order, each
// decoded and checked by daemon/bridge as aloftd checks what arrives, and what could not be used
// counted, so a picture drawn from a log says what it left out. One thread.
#pragma once

#include "aloft/world/scenario.hpp"
#include "bridge/decoded.hpp"
#include "lcm_codec.hpp"

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace aloft::plot {

// What a reading skipped, per channel, with the last reason.
class SkipCounts {
 public:
  void add(const std::string& channel, const std::string& why);
  // One line per channel: "ALOFT_SCORE: 2 event(s) skipped, the last: …".
  void report(std::vector<std::string>& notes) const;

  // The event as exactly one Message (bus/lcm_codec.hpp; read_log has cut a signature trailer
  // off); nothing, counted with the codec's reason, when its bytes are not one.
  template <typename Message>
  std::optional<Message> decoded(const lcm::LogEvent& event) {
    bus::DecodeResult<Message> result = bus::decode<Message>(
        event.data, static_cast<std::size_t>(std::max<std::int32_t>(0, event.datalen)));
    if (!result) add(event.channel, result.reason());
    return std::move(result.message);
  }

  // The checked value; nothing, counted with the check's reason, when the check refused it.
  template <typename T>
  std::optional<T> checked(bridge::Decoded<T> result, const lcm::LogEvent& event) {
    if (!result.value) add(event.channel, result.error);
    return std::move(result.value);
  }

 private:
  struct Count {
    long n = 0;
    std::string last;
  };
  std::map<std::string, Count> counts_;
};

// The event as a checked ALOFT_MISSION; nothing, counted in `skipped`, when it is not one.
std::optional<Mission> mission_of(const lcm::LogEvent& event, SkipCounts& skipped);

// Hands every event of `log_file` to `on_event`, in order. Each event's header is checked
// against what is left of the file before liblcm reads it (files::check_next_log_event), and the
// reading stops at the first event that does not fit (a log cut off mid-event, or corrupt): a
// line in `notes` then says from which byte and event on nothing was read, and why. Throws
// std::invalid_argument, naming the file, when it is not a regular file (a FIFO, /dev/zero, a
// directory) or does not open.
void read_log(const std::string& log_file,
              const std::function<void(const lcm::LogEvent&)>& on_event,
              std::vector<std::string>& notes);

// The scene a Reader builds from the whole log: its read(event) for each event, then
// finish(log_file), with read_log's notes after the reader's own.
// When finish finds nothing to draw, its std::invalid_argument carries read_log's notes too: a log
// whose first event is corrupt says so.
template <typename Reader>
auto scene_from_log(const std::string& log_file, Reader& reader) {
  std::vector<std::string> tail;
  read_log(
      log_file, [&](const lcm::LogEvent& event) { reader.read(event); }, tail);
  try {
    auto scene = reader.finish(log_file);
    scene.notes.insert(scene.notes.end(), tail.begin(), tail.end());
    return scene;
  } catch (const std::invalid_argument& error) {
    if (tail.empty()) throw;
    std::string message = error.what();
    for (const std::string& note : tail) message += "; " + note;
    throw std::invalid_argument(message);
  }
}

}  // namespace aloft::plot
