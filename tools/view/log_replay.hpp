// LogReplay: an lcm-logger file held in memory for aloft-view's debriefs — its events in order, a
// play head in log time, playing or paused, a speed — and which events a move of the head passes.
// load_log reads the file once; the rest is pure (the caller advances the head by the wall time it
// measures). Not synchronised: the caller (Hub) serialises every call.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace aloft::view {

struct LogEvent {
  std::int64_t utime = 0;  // when the logger received it
  std::string channel;
  std::vector<std::uint8_t> data;
};

struct LoadedLog {
  std::vector<LogEvent> events;  // in the file's order, which lcm-logger writes by utime
  std::string error;             // empty when loaded
  // What was left out of a loaded log: the event the reading stopped at (cut off or corrupt),
  // and why, naming the path. For the operator's log.
  std::vector<std::string> notes;
};

// Every event of the file at `path`, each event's header checked against what is left of the
// file before liblcm reads it; the reading stops at the first that does not fit (a note says
// which and why). A file that is not a regular one (a FIFO, /dev/zero, a directory) is refused
// before it is opened; an unreadable or empty file, or one that is not an LCM log, gives an error
// naming the path.
LoadedLog load_log(const std::string& path);

class LogReplay {
 public:
  // `events` must not be empty.
  explicit LogReplay(std::vector<LogEvent> events);

  double duration_s() const;
  double position_s() const { return position_s_; }  // from the first event
  bool playing() const { return playing_; }
  double speed() const { return speed_; }

  void play() { playing_ = true; }
  void pause() { playing_ = false; }
  void set_speed(double speed) { speed_ = speed; }
  // Moves the head to `position_s` (clamped to the log). True when it went backwards: the
  // viewer's state must then be cleared and every event up to the head applied again, which
  // next_events() returns after a seek backwards.
  bool seek(double position_s);

  // When playing, moves the head on by wall_dt_s × speed (pausing at the end). Either way returns
  // the events the head has passed since the last call (in order): a seek backwards starts them
  // from the log's beginning.
  std::vector<const LogEvent*> advance(double wall_dt_s);

  // The log time of the head, in the log's own µs (health figures are measured in it).
  std::int64_t head_utime() const;

 private:
  std::vector<LogEvent> events_;
  std::size_t next_ = 0;  // the first event not yet returned
  double position_s_ = 0.0;
  bool playing_ = true;
  double speed_ = 1.0;
};

}  // namespace aloft::view
