// aloft-monitor: a one-line live view of an aloft bus for `tools/aloft demo` — sim time, the
// score so far, the last plan's depth, N_obs and whether it kept the plan being flown ("d3 o2
// kept", else "new"), and the daemon's failsafe — rewritten in place on stderr
// (a new line per second when stderr is not a terminal). Runs until SIGINT/SIGTERM or until the
// vehicle reports the episode over. One thread.
#include "aloft/plan_t.hpp"
#include "aloft/score_t.hpp"
#include "aloft/status_t.hpp"
#include "aloft/vehicle_state_t.hpp"

#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <string>

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop.store(true); }

struct View {
  double sim_time_s = 0.0;
  double value = 0.0;
  int classified = 0;
  int depth = 0;
  int n_obs = 0;
  bool kept = false;
  long plans = 0;
  std::string failsafe = "waiting for aloftd";
  bool over = false;

  void on_vehicle(const lcm::ReceiveBuffer*, const std::string&, const aloft::vehicle_state_t* m) {
    sim_time_s = m->sim_time_s;
    over = over || m->episode_over;
  }
  void on_score(const lcm::ReceiveBuffer*, const std::string&, const aloft::score_t* m) {
    value = m->value;
    classified = m->classified_targets;
  }
  void on_plan(const lcm::ReceiveBuffer*, const std::string&, const aloft::plan_t* m) {
    depth = m->depth_reached;
    n_obs = m->n_obs;
    kept = m->kept != 0;
    ++plans;
  }
  void on_status(const lcm::ReceiveBuffer*, const std::string&, const aloft::status_t* m) {
    failsafe = m->failsafe_state;
  }
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aloft-monitor: a live progress line for an aloft bus (tools/aloft demo)"};
  std::string url;
  app.add_option("--lcm-url", url, "LCM URL (default: LCM's)")->type_name("URL");
  CLI11_PARSE(app, argc, argv);
  lcm::LCM bus(url);
  if (!bus.good()) {
    std::fprintf(stderr, "aloft-monitor: cannot start LCM on '%s'\n", url.c_str());
    return 1;
  }
  View view;
  bus.subscribe("ALOFT_VEHICLE_STATE", &View::on_vehicle, &view);
  bus.subscribe("ALOFT_SCORE", &View::on_score, &view);
  bus.subscribe("ALOFT_PLAN", &View::on_plan, &view);
  bus.subscribe("ALOFT_STATUS", &View::on_status, &view);
  std::signal(SIGINT, on_stop);
  std::signal(SIGTERM, on_stop);
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto next_line = std::chrono::steady_clock::now();
  while (!g_stop.load() && !view.over) {
    bus.handleTimeout(100);
    const auto now = std::chrono::steady_clock::now();
    if (tty || now >= next_line) {
      std::fprintf(stderr,
                   "%s t %6.1f s | score %7.2f | classified %d | plans %ld, d%d o%d %s | %s%s",
                   tty ? "\r" : "", view.sim_time_s, view.value, view.classified, view.plans,
                   view.depth, view.n_obs, view.kept ? "kept" : "new", view.failsafe.c_str(),
                   tty ? "\033[K" : "\n");
      next_line = now + std::chrono::seconds(1);
    }
  }
  std::fprintf(stderr, "%s t %6.1f s | score %7.2f | classified %d | plans %ld, d%d o%d %s | %s\n",
               tty ? "\r" : "", view.sim_time_s, view.value, view.classified, view.plans,
               view.depth, view.n_obs, view.kept ? "kept" : "new",
               view.over ? "episode over" : view.failsafe.c_str());
  return 0;
}
