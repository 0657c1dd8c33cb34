#include "bridge/command_intake.hpp"

#include "bridge/command_message.hpp"
#include "bridge/message_budget.hpp"
#include "lcm_codec.hpp"

#include <cstdio>
#include <exception>
#include <new>
#include <utility>

namespace aloft::bridge {

CommandIntake::CommandIntake(const Mission& mission, double max_rate_hz)
    : mission_(mission), max_rate_hz_(max_rate_hz) {}

std::optional<Command> CommandIntake::file(const void* data, int size, double now_s) noexcept {
  try {
    return take(data, size, now_s);
  } catch (...) {
    ++counters_.invalid;
    ++counters_.input_failures;
    try {
      counters_.last_refusal = "filing it failed (out of memory?)";
    } catch (...) {
    }
    return std::nullopt;
  }
}

void CommandIntake::lost() {
  last_executor_sequence_.reset();
  last_hover_sequence_.reset();
}

std::nullopt_t CommandIntake::refuse(std::int64_t& counter, std::string why) {
  ++counter;
  counters_.last_refusal = std::move(why);
  return std::nullopt;
}

std::optional<Command> CommandIntake::take(const void* data, int size, double now_s) {
  // Every message counts towards the rate, whatever it holds: a flood of garbage is a flood.
  const double limit = max_rate_hz_ * kCommandWindow_s;
  if (!window_started_ || now_s >= window_start_s_ + kCommandWindow_s) {
    // The window just ended decides, unless a silent window came after it.
    const bool just_ended = window_started_ && now_s < window_start_s_ + 2 * kCommandWindow_s;
    flooded_ = just_ended && static_cast<double>(window_count_) > limit;
    window_start_s_ = now_s;
    window_count_ = 0;
    window_started_ = true;
  }
  ++window_count_;
  if (static_cast<double>(window_count_) > limit) flooded_ = true;
  if (flooded_) {
    char why[128];
    std::snprintf(why, sizeof why, "more than %.0f commands in %.1f s: a flood, not aloftd", limit,
                  kCommandWindow_s);
    return refuse(counters_.flooded, why);
  }
  if (data == nullptr || size < 0) return refuse(counters_.invalid, "does not decode");
  if (std::string why = over_budget(static_cast<std::size_t>(size), kCommandBudget_bytes);
      !why.empty()) {
    ++counters_.oversized;
    return refuse(counters_.invalid, why);
  }
  const bus::DecodeResult<command_t> wire =
      bus::decode<command_t>(data, static_cast<std::size_t>(size));
  // Memory running out while decoding is a filing failure (file() counts it), as before.
  if (wire.problem.kind == bus::DecodeProblem::Kind::out_of_memory) throw std::bad_alloc();
  if (!wire) return refuse(counters_.invalid, wire.reason());
  Decoded<Command> decoded = from_message(*wire.message, mission_);
  if (!decoded.value) return refuse(counters_.invalid, decoded.error);
  const std::uint64_t sequence = decoded.value->sequence;
  std::optional<std::uint64_t>& last =
      sequence >= kHoverSequenceBase ? last_hover_sequence_ : last_executor_sequence_;
  if (last && sequence < *last) {
    return refuse(counters_.backwards,
                  "sequence " + std::to_string(sequence) + " after " + std::to_string(*last));
  }
  last = sequence;
  ++counters_.taken;
  return std::move(decoded.value);
}

}  // namespace aloft::bridge
