// aloft-monitor: a one-line live view of an aloft bus for `tools/aloft demo` — sim time, the
// score so far, the last plan's depth, N_obs and whether it kept the plan being flown ("d3 o2
// kept", else "new"), and the daemon's failsafe — rewritten in place on stderr
// (a new line per second when stderr is not a terminal). One thread.
//
// It ends on SIGINT/SIGTERM, or by itself once the final score is in: an ALOFT_SCORE that is
// finished or at the mission's duration_s (ALOFT_MISSION), or one at or after the vehicle's
// first episode_over (ALOFT_VEHICLE_STATE). aloft-sim publishes the last vehicle state first and
// the final score after it, so stopping at the vehicle's word alone showed the score of up to a
// second before the end (the last 1 Hz one), not the one aloft-sim prints as its final JSON
// line. The final line says "episode over" and carries that final score; should the final score
// never come (a lost datagram), the monitor gives up kLastScoreWait after the vehicle's
// episode_over and says so.
#include "aloft/mission_t.hpp"
#include "aloft/plan_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include "bus_options.hpp"
#include "command_line.hpp"
#include "signed_bus.hpp"

#include <unistd.h>
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop.store(true); }

// How long, in wall time, to wait for the final score once the vehicle has said the episode is
// over: aloft-sim sends it right after, in the same step.
constexpr auto kLastScoreWait = std::chrono::seconds(2);

struct View {
  double sim_time_s = 0.0;
  double value = 0.0;
  int classified = 0;
  int depth = 0;
  int n_obs = 0;
  bool kept = false;
  long plans = 0;
  std::string failsafe = "waiting for aloftd";
  std::optional<double> duration_s;  // the mission's
  std::optional<double> over_at_s;   // sim time of the vehicle's first episode_over
  std::optional<double> score_at_s;  // sim time of the last score
  bool score_finished = false;       // the last score's: the episode ended with a finish

  void on_mission(const aloft::mission_t& message) { duration_s = message.duration_s; }

  void on_vehicle(const aloft::vehicle_state_t& message) {
    sim_time_s = message.sim_time_s;
    if (message.episode_over && !over_at_s) over_at_s = message.sim_time_s;
  }
  void on_score(const aloft::score_t& message) {
    value = message.value;
    classified = message.classified_targets;
    score_at_s = message.sim_time_s;
    score_finished = message.finished != 0;
  }
  void on_plan(const aloft::plan_t& message) {
    depth = message.depth_reached;
    n_obs = message.n_obs;
    kept = message.kept != 0;
    ++plans;
  }
  void on_status(const aloft::status_t& message) { failsafe = message.failsafe_state; }

  bool over() const { return over_at_s.has_value(); }
  // The episode is over and its final score is in: nothing the line shows changes any more.
  // aloft-sim ends an episode at a finish or at the mission's duration (Simulator::ended), and
  // the scores it sends then are all the final one.
  bool complete() const {
    if (!score_at_s) return false;
    return score_finished || (duration_s && *score_at_s >= *duration_s) ||
           (over_at_s && *score_at_s >= *over_at_s);
  }

  void print(bool tty, const std::string& last_field, bool final) const {
    std::fprintf(stderr,
                 "%s t %6.1f s | score %7.2f | classified %d | plans %ld, d%d o%d %s | %s%s",
                 tty ? "\r" : "", sim_time_s, value, classified, plans, depth, n_obs,
                 kept ? "kept" : "new", last_field.c_str(), final || !tty ? "\n" : "\033[K");
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-monitor: a live progress line for an aloft bus (tools/aloft demo). It ends "
      "once the vehicle reports the episode over and its final ALOFT_SCORE has come, "
      "or on SIGINT/SIGTERM"};
  aloft::cli::add_version_flag(app, "aloft-monitor");
  std::string url;
  app.add_option("--lcm-url", url, "LCM URL (default: LCM's)")->type_name("URL");
  aloft::bus::BusOptions bus_options{"", aloft::bus::kLinkAloftMonitor};
  aloft::bus::add_bus_options(app, bus_options, false);
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;
  std::optional<aloft::bus::BusKey> key;
  if (!aloft::bus::load_key_option(bus_options, "aloft-monitor", key, std::cerr)) return 2;
  lcm::LCM lcm(url);
  if (!lcm.good()) {
    std::fprintf(stderr, "aloft-monitor: cannot start LCM on '%s'\n", url.c_str());
    return 1;
  }
  // With a key, only what is validly signed moves the line; without, a signed bus still reads.
  aloft::bus::SignedBus bus(lcm, std::move(key), aloft::bus::kLinkAloftMonitor);
  View view;
  bus.subscribe_decoded<aloft::mission_t>(
      "ALOFT_MISSION", [&](const std::string&, const aloft::mission_t& m) { view.on_mission(m); });
  bus.subscribe_decoded<aloft::vehicle_state_t>(
      "ALOFT_VEHICLE_STATE",
      [&](const std::string&, const aloft::vehicle_state_t& m) { view.on_vehicle(m); });
  bus.subscribe_decoded<aloft::score_t>(
      "ALOFT_SCORE", [&](const std::string&, const aloft::score_t& m) { view.on_score(m); });
  bus.subscribe_decoded<aloft::plan_t>(
      "ALOFT_PLAN", [&](const std::string&, const aloft::plan_t& m) { view.on_plan(m); });
  bus.subscribe_decoded<aloft::status_t>(
      "ALOFT_STATUS", [&](const std::string&, const aloft::status_t& m) { view.on_status(m); });
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  const bool tty = isatty(STDERR_FILENO) != 0;
  using Clock = std::chrono::steady_clock;
  auto next_line = Clock::now();
  std::optional<Clock::time_point> over_seen;
  while (!g_stop.load() && !view.complete()) {
    lcm.handleTimeout(100);
    const auto now = Clock::now();
    if (view.over()) {
      // Only the final score is still to come: no more progress lines until it has.
      if (!over_seen) over_seen = now;
      if (now - *over_seen >= kLastScoreWait) break;
      continue;
    }
    if (tty || now >= next_line) {
      view.print(tty, view.failsafe, false);
      next_line = now + std::chrono::seconds(1);
    }
  }
  if (view.complete()) view.sim_time_s = *view.score_at_s;  // its last vehicle state may be lost
  view.print(tty,
             view.complete() ? "episode over"
             : view.over()   ? "episode over (its final score did not arrive)"
                             : view.failsafe,
             true);
  return 0;
}
