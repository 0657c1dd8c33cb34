// aloftd: the onboard autonomy daemon. Parses the command line and the configuration, sets up
// logging, and runs the daemon (daemon.hpp) until SIGINT or SIGTERM.
#include "daemon.hpp"

#include "aloft/config/config.hpp"
#include "aloft/world/scenario_loader.hpp"
#include "bus_options.hpp"
#include "signed_bus.hpp"

#include "command_line.hpp"
#include "program_log.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <limits>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{
      "aloftd: belief-space planning autonomy for a UAV. Tracks dangers and observation targets "
      "with particle filters, plans under a deadline, and commands the vehicle over LCM "
      "(channels in the config's daemon.channels)."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloftd");
  std::string config_file;
  std::vector<std::string> sets;
  aloft::cli::add_config_options(app, config_file, sets, "config/default.yaml",
                                 "n_obs, planner_deadline_s, channels.command");
  std::string lcm_url;
  app.add_option("--lcm-url", lcm_url,
                 "LCM URL (default: daemon.lcm_url, else $LCM_DEFAULT_URL, else " +
                     std::string(aloft::cli::kBuiltInLcmUrl) + ")")
      ->type_name("URL");
  std::string mission_file;
  app.add_option("--mission", mission_file,
                 "Fly this scenario file's mission (its truth is ignored) instead of waiting for "
                 "ALOFT_MISSION")
      ->type_name("FILE");
  double time_scale = 1.0;
  app.add_option("--time-scale", time_scale,
                 "Run the daemon's clock R times faster than the wall clock, to fly with an "
                 "aloft-sim at --rate R (default 1)")
      ->type_name("R")
      ->check(aloft::cli::finite_in(0.01, 1000.0));
  std::uint64_t seed = 0;
  app.add_option("--seed", seed, "Seed of the estimator's and the planner's random engines")
      ->type_name("N");
  std::string log_level = "info";
  aloft::cli::add_log_level_option(app, log_level);
  double max_runtime_s = std::numeric_limits<double>::infinity();
  app.add_option("--max-runtime", max_runtime_s,
                 "Stop after this many seconds of daemon time (tests; default: run until "
                 "signalled)")
      ->type_name("S")
      ->check(aloft::cli::finite_positive());
  aloft::bus::BusOptions bus_options{"", aloft::bus::kLinkAloftd};
  aloft::bus::add_bus_options(app, bus_options, true);
  app.footer(
      "Exit status: 0 after SIGINT/SIGTERM (or --max-runtime), 2 bad usage, configuration or "
      "mission, "
      "1 LCM could not start.\n"
      "Examples: aloftd --config /etc/aloft/aloftd.yaml --bus-key /etc/aloft/bus.key\n"
      "          aloftd --mission config/scenarios/harbour.yaml --time-scale 10 \\\n"
      "                 --lcm-url 'udpm://239.255.76.67:7701?ttl=0'");
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;

  std::optional<aloft::bus::BusKey> bus_key;
  if (!aloft::bus::load_key_option(bus_options, "aloftd", bus_key, std::cerr)) return 2;

  const auto log = aloft::cli::stderr_logger("aloftd", log_level);

  const std::optional<aloft::AloftConfig> config =
      aloft::cli::read_config_options<aloft::AloftConfig>(
          config_file, sets, aloft::load_config_file, aloft::apply_overrides, std::cerr);
  if (!config) return 2;

  aloft::daemon::DaemonOptions options;
  options.config = *config;
  options.time_scale = time_scale;
  options.seed = seed;
  options.bus_key = std::move(bus_key);
  options.bus_link_id = static_cast<std::uint8_t>(bus_options.link_id);
  options.lcm_url = !lcm_url.empty()                         ? lcm_url
                    : !options.config.daemon.lcm_url.empty() ? options.config.daemon.lcm_url
                                                             : aloft::cli::default_lcm_url();
  if (!mission_file.empty()) {
    const aloft::ScenarioLoadResult loaded = aloft::load_scenario_file(mission_file);
    for (const aloft::ScenarioError& error : loaded.errors) std::cerr << error.to_string() << '\n';
    if (!loaded.scenario) return 2;
    options.mission = loaded.scenario->mission;
  }
  return aloft::daemon::run_daemon(options, log, max_runtime_s);
}
