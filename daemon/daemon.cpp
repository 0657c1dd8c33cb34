#include "daemon.hpp"

#include "bus_start.hpp"
#include "core/handoff.hpp"
#include "core/inputs.hpp"
#include "core/loop_timing.hpp"
#include "loops/estimator_loop.hpp"
#include "loops/executor_loop.hpp"
#include "loops/loop_wiring.hpp"
#include "loops/planner_loop.hpp"
#include "signed_bus.hpp"

#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <systemd/sd-daemon.h>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <exception>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace aloft::daemon {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

using Steady = std::chrono::steady_clock;

// steady_clock scaled by the time scale, from the daemon's start.
class DaemonClock : public Clock {
 public:
  explicit DaemonClock(double scale) : start_(Steady::now()), scale_(scale) {}
  double now_s() const override {
    return scale_ * std::chrono::duration<double>(Steady::now() - start_).count();
  }
  Steady::time_point wall_at(double daemon_s) const {
    return start_ + std::chrono::duration_cast<Steady::duration>(
                        std::chrono::duration<double>(daemon_s / scale_));
  }
  double scale() const { return scale_; }

 private:
  Steady::time_point start_;
  double scale_;
};

constexpr double kHealthWindow_s = 1.0;
constexpr double kEstimatorPriority = 10;  // SCHED_FIFO, where the system allows it

// Threads, schedules and wiring; the loops (loops/*) hold their own state and do the work.
class Runtime {
 public:
  Runtime(const DaemonOptions& options, std::shared_ptr<spdlog::logger> log, lcm::LCM& lcm,
          bus::MessageBus& bus)
      : config_(options.config),
        log_(std::move(log)),
        lcm_(lcm),
        clock_(options.time_scale),
        inputs_(options.config.daemon.channels),
        estimator_(wiring(options, bus)),
        planner_(wiring(options, bus), [this] { planner_beat_.store(clock_.now_s()); }),
        executor_(wiring(options, bus)) {
    if (options.mission) inputs_.fix_mission(*options.mission, clock_.now_s());
    subscribe_inputs(bus, options.config.daemon.channels, inputs_, clock_, handoffs_);
  }

  void start() {
    // Named for top -H, gdb and perf (15 characters at most).
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "lcm-io");
      io_loop();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "estimator");
      estimator_thread();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "planner");
      planner_thread();
    });
    threads_.emplace_back([this] {
      pthread_setname_np(pthread_self(), "executor");
      fixed_rate(config_.daemon.executor_rate_hz, executor_beat_, handoffs_.executor_health,
                 [this](double now) { executor_.cycle(now); });
    });
  }

  void stop() {
    g_stop.store(true);
    handoffs_.replan_cv.notify_all();
    for (std::thread& thread : threads_) thread.join();
    threads_.clear();
  }

  const DaemonClock& clock() const { return clock_; }
  bool mission_loaded() const { return inputs_.mission() != nullptr; }

  // Every loop has beaten within `limit_s` of wall time.
  bool all_alive(double limit_s) const {
    const double now = clock_.now_s();
    for (const auto* beat : {&io_beat_, &estimator_beat_, &planner_beat_, &executor_beat_}) {
      if ((now - beat->load()) / clock_.scale() > limit_s) return false;
    }
    return true;
  }

 private:
  // Members the loops borrow are declared before the loops.
  LoopWiring wiring(const DaemonOptions& options, bus::MessageBus& bus) {
    return LoopWiring{options.config, options.seed,       inputs_, handoffs_, bus, log_,
                      clock_,         bus::system_unix_us};
  }

  // The absolute-schedule loop of daemon/README.md, Threads: wake at start + k · period; an overrun
  // skips the missed wakes and counts them. Publishes its health figures every kHealthWindow_s.
  template <typename Body>
  void fixed_rate(double rate_hz, std::atomic<double>& beat, Latest<LoopHealth>& health,
                  Body body) {
    const double period_s = 1.0 / rate_hz;
    double scheduled = clock_.now_s();
    LoopTiming timing(scheduled);
    double next_window = scheduled + kHealthWindow_s;
    double next_error_log = -std::numeric_limits<double>::infinity();
    long errors_unlogged = 0;
    while (!g_stop.load()) {
      std::this_thread::sleep_until(clock_.wall_at(scheduled));
      const double woke = clock_.now_s();
      timing.record_wake(scheduled, woke);
      beat.store(woke);
      try {
        body(woke);
      } catch (const std::exception& error) {
        // A cycle that fails fails again next period: one line a second, with the count.
        ++errors_unlogged;
        if (woke >= next_error_log) {
          log_->error("{} ({} failed cycle(s) since the last such line)", error.what(),
                      errors_unlogged);
          errors_unlogged = 0;
          next_error_log = woke + 1.0;
        }
      }
      const double done = clock_.now_s();
      const NextWake next = next_wake(scheduled, period_s, done);
      timing.record_overruns(next.skipped);
      scheduled = next.at_s;
      if (done >= next_window) {
        health.publish(std::make_shared<const LoopHealth>(timing.take_window(done)));
        next_window = done + kHealthWindow_s;
      }
    }
  }

  void io_loop() {
    while (!g_stop.load()) {
      io_beat_.store(clock_.now_s());
      lcm_.handleTimeout(50);
    }
  }

  void estimator_thread() {
    sched_param priority{};
    priority.sched_priority = static_cast<int>(kEstimatorPriority);
    if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &priority)) {
      log_->warn("estimator: no realtime priority ({}); running at normal priority",
                 std::strerror(error));
    } else {
      log_->info("estimator: SCHED_FIFO priority {}", priority.sched_priority);
    }
    fixed_rate(config_.daemon.estimator_rate_hz, estimator_beat_, handoffs_.estimator_health,
               [this](double now) { estimator_.cycle(now); });
  }

  // Anytime: a cycle as soon as the last one ends; between them, a wait for the executor's
  // request (or 20 ms) while nothing is due, a 100 ms pause after a failure.
  void planner_thread() {
    while (!g_stop.load()) {
      const double now = clock_.now_s();
      planner_beat_.store(now);
      switch (planner_.cycle(now)) {
        case PlannerLoop::Step::waiting: {
          std::unique_lock lock(handoffs_.replan_mutex);
          handoffs_.replan_cv.wait_for(lock, std::chrono::milliseconds(20));
          break;
        }
        case PlannerLoop::Step::failed:
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          break;
        case PlannerLoop::Step::planned:
        case PlannerLoop::Step::skipped: break;
      }
    }
  }

  const AloftConfig& config_;
  std::shared_ptr<spdlog::logger> log_;
  lcm::LCM& lcm_;
  DaemonClock clock_;
  DaemonInputs inputs_;
  LoopHandoffs handoffs_;
  EstimatorLoop estimator_;
  PlannerLoop planner_;
  ExecutorLoop executor_;
  std::atomic<double> io_beat_{0.0}, estimator_beat_{0.0}, planner_beat_{0.0}, executor_beat_{0.0};
  std::vector<std::thread> threads_;
};

}  // namespace

int run_daemon(const DaemonOptions& options, const std::shared_ptr<spdlog::logger>& log,
               double max_runtime_s) {
  if (const std::string refused = refused_planner(options.config); !refused.empty()) {
    log->critical("{}", refused);
    return 2;
  }
  const std::unique_ptr<lcm::LCM> lcm = bus::start_lcm(options.lcm_url, *log);
  if (!lcm) return 1;
  const std::unique_ptr<bus::SignedBus> bus = bus::open_signed_bus(
      *lcm, options.bus_key, options.bus_link_id, *log, "steer or end the mission");
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  Runtime runtime(options, log, *lcm, *bus);
  runtime.start();
  log->info("aloftd up on LCM '{}' (time scale {}), {}", options.lcm_url, options.time_scale,
            options.mission ? "mission from file"
                            : "waiting for a mission on " + options.config.daemon.channels.mission);

  std::uint64_t watchdog_us = 0;
  const bool watchdog = sd_watchdog_enabled(0, &watchdog_us) > 0;
  const double watchdog_s = static_cast<double>(watchdog_us) * 1e-6;
  // A planning cycle holds its thread up to the deadline and point selection; the others beat
  // every period. Twice the watchdog's half interval, or 5 s without one.
  const double alive_limit_s = watchdog ? watchdog_s : 5.0;
  bool ready = false;
  while (!g_stop.load() && runtime.clock().now_s() < max_runtime_s) {
    if (!ready && runtime.mission_loaded()) {
      sd_notify(0, "READY=1\nSTATUS=mission loaded, flying");
      log->info("ready: mission loaded");
      ready = true;
    }
    if (watchdog && runtime.all_alive(alive_limit_s)) sd_notify(0, "WATCHDOG=1");
    std::this_thread::sleep_for(std::chrono::duration<double>(watchdog ? watchdog_s / 4 : 0.1));
  }
  sd_notify(0, "STOPPING=1");
  runtime.stop();
  log->info("aloftd stopped");
  return 0;
}

}  // namespace aloft::daemon
