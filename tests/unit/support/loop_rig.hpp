// Test rig for aloftd's loops (daemon/loops/*): everything a LoopWiring borrows — a config, the
// inputs subscribed to the given bus as aloftd subscribes them, the handoffs, a log the test can
// read, a clock the test sets — and helpers that deliver a mission and vehicle states on the bus.
// One thread only.
#pragma once

#include "bridge/mission_message.hpp"
#include "bridge/sim_messages.hpp"
#include "loops/loop_wiring.hpp"
#include "message_bus.hpp"

#include <spdlog/sinks/ostream_sink.h>
#include <spdlog/spdlog.h>

#include <cstdint>
#include <memory>
#include <sstream>
#include <string>

namespace aloft::test {

// A clock that says what the test set; each reading then moves it on by step_s (0: it stands
// still), so that a deadline taken from it expires after a known number of readings.
class ManualClock : public Clock {
 public:
  double now_s() const override {
    const double now = now_s_;
    now_s_ += step_s;
    return now;
  }
  void set(double now_s) { now_s_ = now_s; }
  double step_s = 0.0;

 private:
  mutable double now_s_ = 0.0;
};

inline constexpr std::int64_t kRigUnixUs = 1'700'000'000'000'000;  // 2023-11-14

struct LoopRig {
  explicit LoopRig(bus::MessageBus& bus_in, AloftConfig config_in = AloftConfig{})
      : config(std::move(config_in)),
        channels(config.daemon.channels),
        inputs(config.daemon.channels),
        bus(bus_in),
        log(std::make_shared<spdlog::logger>(
            "loops", std::make_shared<spdlog::sinks::ostream_sink_st>(log_text))) {
    log->set_level(spdlog::level::debug);
    log->set_pattern("%l %v");
    daemon::subscribe_inputs(bus, channels, inputs, clock, handoffs);
  }

  daemon::LoopWiring wiring() {
    return daemon::LoopWiring{config, 7,   inputs, handoffs,
                              bus,    log, clock,  [] { return kRigUnixUs; }};
  }

  // The log so far, and forgotten.
  std::string take_log() {
    const std::string text = log_text.str();
    log_text.str("");
    return text;
  }

  AloftConfig config;
  ChannelNames channels;
  daemon::DaemonInputs inputs;
  daemon::LoopHandoffs handoffs;
  bus::MessageBus& bus;
  std::ostringstream log_text;
  std::shared_ptr<spdlog::logger> log;
  ManualClock clock;
};

// The vehicle hovering at `position` at episode time `time_s`.
inline vehicle_state_t vehicle_message(double time_s, Vec2 position,
                                       bridge::VehicleMode mode = bridge::VehicleMode::hovering) {
  bridge::VehicleState state;
  state.time_s = time_s;
  state.position = position;
  state.mode = mode;
  return bridge::to_message(state, kRigUnixUs);
}

}  // namespace aloft::test
