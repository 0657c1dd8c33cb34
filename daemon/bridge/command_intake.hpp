// CommandIntake: the vehicle side's gate for ALOFT_COMMAND (aloft-sim's live mode, a vehicle
// adapter). It takes each message's bytes and the vehicle's clock and gives the command to act
// on, or nothing: a message over its budget (message_budget.hpp) is refused unread, one that does
// not decode or check (command_message.hpp) is refused, and nothing it does escapes (an
// allocation failure drops the message, counted). On top, two plausibility rules, since without
// signed messages nothing tells aloftd's commands from anyone else's:
//  - Rate: aloftd sends one command per executor tick (daemon.executor_rate_hz, 20 Hz by
//    default). More than max_rate_hz over a window of kCommandWindow_s is a flood that aloftd
//    alone cannot make: every command is refused until a whole window passes within the rate, so
//    the vehicle does what it does on command loss (aloft-sim hovers) instead of obeying it.
//  - Order: aloftd numbers its executor's commands upwards from 1 and its own hovers upwards from
//    kHoverSequenceBase; a sequence below the last taken of its stream is refused. After a
//    command loss (lost(): aloftd may have restarted) either stream may begin again.
// Refusals are counted by reason. Owns no LCM; the vehicle's thread only.
#pragma once

#include "aloft/command_t.hpp"
#include "aloft/config/config.hpp"
#include "aloft/sim/command.hpp"
#include "aloft/world/scenario.hpp"

#include <cstdint>
#include <optional>
#include <string>

namespace aloft::bridge {

// aloftd's hover commands take sequence ids from here up (daemon/loops/executor_loop.*).
inline constexpr std::uint64_t kHoverSequenceBase = std::uint64_t{1} << 62;
// Five times aloftd's default executor rate, twice its bound. The rate is of the vehicle's clock:
// aloftd must run at the vehicle's time scale (aloftd --time-scale R with aloft-sim --rate R), or
// its commands come faster than its executor rate on that clock.
inline constexpr double kMaxCommandRate_hz = 2.0 * kMaxExecutorRate_hz;
inline constexpr double kCommandWindow_s = 1.0;

struct CommandIntakeCounters {
  std::int64_t taken = 0;
  std::int64_t invalid = 0;         // did not decode or check, over budget, or filing failed
  std::int64_t oversized = 0;       // of invalid: over the budget, refused unread
  std::int64_t input_failures = 0;  // of invalid: filing threw (out of memory)
  std::int64_t flooded = 0;         // refused while the rate was above max_rate_hz
  std::int64_t backwards = 0;       // a sequence below the last taken of its stream
  std::string last_refusal;         // why the latest refused command was refused
  std::int64_t refused() const { return invalid + flooded + backwards; }
};

class CommandIntake {
 public:
  // `mission` is borrowed and must outlive the intake.
  explicit CommandIntake(const Mission& mission, double max_rate_hz = kMaxCommandRate_hz);

  // One ALOFT_COMMAND message at `now_s` on the vehicle's clock: the command to act on, if any.
  std::optional<Command> file(const void* data, int size, double now_s) noexcept;
  // The vehicle lost its commands (and hovers on its own): either stream may begin anew.
  void lost();

  bool flooded() const { return flooded_; }
  const CommandIntakeCounters& counters() const { return counters_; }

 private:
  std::optional<Command> take(const void* data, int size, double now_s);
  std::nullopt_t refuse(std::int64_t& counter, std::string why);

  const Mission& mission_;
  const double max_rate_hz_;
  double window_start_s_ = 0.0;
  std::int64_t window_count_ = 0;
  bool window_started_ = false;
  bool flooded_ = false;
  std::optional<std::uint64_t> last_executor_sequence_;
  std::optional<std::uint64_t> last_hover_sequence_;
  CommandIntakeCounters counters_;
};

}  // namespace aloft::bridge
