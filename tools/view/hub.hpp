// Hub: aloft-view's one shared object. It owns the ViewState (and, replaying, the LogReplay)
// behind a mutex, and wakes the HTTP threads that wait for an update. Any thread may call any
// method: the bus or replay thread feeds it, the HTTP server's threads read it. Health figures
// are measured on the clock it is given (live: the wall clock's µs, which the bus thread stamps
// messages with too) or, replaying, on the head's log time.
#pragma once

#include "log_replay.hpp"
#include "view_state.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace aloft::view {

class Hub {
 public:
  Hub(const ChannelNames& channels, std::function<std::int64_t()> wall_utime)
      : wall_utime_(std::move(wall_utime)), state_(channels) {}

  std::vector<std::string> channel_names() const;

  // Live: one message from the bus, received at `utime`.
  void feed(const std::string& channel, const void* data, std::size_t size, std::int64_t utime);

  // Replay: takes the log (whose events must not be empty), playing from its start.
  void start_replay(std::vector<LogEvent> events);
  bool replaying() const;
  // Moves the replay's head on by `wall_dt_s` and applies the events it passed.
  void tick_replay(double wall_dt_s);
  // The page's controls; false when not replaying. `seek_s` and `speed` must be finite (speed
  // > 0), which the HTTP handler checks.
  bool control_play();
  bool control_pause();
  bool control_seek(double position_s);
  bool control_speed(double speed);

  // GET /state's document.
  std::string state_text() const;
  // Waits up to `timeout` for an update newer than `seen` (updating it); the update's text, or
  // nothing on a timeout or after stop().
  std::optional<std::string> next_update(std::uint64_t& seen,
                                         std::chrono::milliseconds timeout) const;

  // Wakes every waiter for good: the server is shutting down.
  void stop();
  bool stopped() const;

 private:
  nlohmann::json replay_json() const;  // with mutex_ held
  std::int64_t clock_utime() const;    // with mutex_ held
  void changed();                      // with mutex_ held

  std::function<std::int64_t()> wall_utime_;
  mutable std::mutex mutex_;
  mutable std::condition_variable updated_;
  ViewState state_;
  std::optional<LogReplay> replay_;
  std::uint64_t version_ = 0;  // bumped by every change the page should see
  bool stopped_ = false;
};

}  // namespace aloft::view
