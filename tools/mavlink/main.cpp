// aloft-mavlink: the vehicle bridge between aloftd's LCM bus and a MAVLink autopilot (PX4 in
// offboard mode, ArduPilot in GUIDED). Parses the command line and config/aloft-mavlink.yaml's
// keys, sets up logging, and runs the bridge (runtime.hpp) until SIGINT or SIGTERM.
#include "bridge_config.hpp"
#include "bus_key.hpp"
#include "bus_options.hpp"
#include "runtime.hpp"
#include "signed_bus.hpp"

#include "command_line.hpp"
#include "program_log.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <optional>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-mavlink: the vehicle bridge between aloftd and a MAVLink autopilot (PX4 offboard, "
      "ArduPilot GUIDED). Streams aloftd's ALOFT_COMMAND as position setpoints "
      "(SET_POSITION_TARGET_LOCAL_NED), publishes the vehicle's LOCAL_POSITION_NED as "
      "ALOFT_VEHICLE_STATE in aloft's frame and its own health as ALOFT_MAVLINK_STATUS, and hands "
      "the vehicle back (HOLD) when commands or telemetry stop."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloft-mavlink");
  std::string config_file;
  std::vector<std::string> sets;
  aloft::cli::add_config_options(app, config_file, sets, "config/aloft-mavlink.yaml",
                                 "vehicle.altitude_m, request_offboard, frame.origin");
  std::string link_spec;
  app.add_option("--link", link_spec,
                 "The MAVLink link, overriding mavlink.link: udp:BIND_HOST:PORT (listen, answer "
                 "the last valid sender; PX4 SITL: udp:0.0.0.0:14540), udpout:HOST:PORT, "
                 "serial:DEVICE[:BAUD]")
      ->type_name("SPEC");
  std::string lcm_url;
  app.add_option("--lcm-url", lcm_url,
                 "LCM URL (default: $LCM_DEFAULT_URL, else " +
                     std::string(aloft::cli::kBuiltInLcmUrl) + ")")
      ->type_name("URL");
  std::string mavlink_key_file;
  app.add_option("--mavlink-key", mavlink_key_file,
                 "Sign every MAVLink frame and take only frames validly signed with this key "
                 "(MAVLink 2 signing): FILE holds the 32-byte secret, mode 0600 or stricter, as "
                 "--bus-key's. Without it frames are unsigned and any well-formed one is taken")
      ->type_name("FILE");
  double time_scale = 1.0;
  app.add_option("--time-scale", time_scale,
                 "Run the bridge's clock R times faster than the wall clock, to fly with an "
                 "aloft-sim at --rate R and an aloftd at --time-scale R (default 1)")
      ->type_name("R")
      ->check(aloft::cli::finite_in(0.01, 1000.0));
  std::string log_level = "info";
  aloft::cli::add_log_level_option(app, log_level);
  aloft::bus::BusOptions bus_options{"", aloft::bus::kLinkAloftMavlink};
  aloft::bus::add_bus_options(app, bus_options, true);
  app.footer(
      "Signals: SIGTERM/SIGINT hand the vehicle back (HOLD, with vehicle.handback_on_exit) and "
      "exit; SIGUSR1 asks for OFFBOARD now.\n"
      "Exit status: 0 after SIGINT/SIGTERM, 2 bad usage or configuration, 1 LCM or the link "
      "could not open (or the link failed).\n"
      "Examples: aloft-mavlink --config /etc/aloft/aloft-mavlink.yaml --bus-key "
      "/etc/aloft/bus.key\n"
      "          aloft-mavlink --link udpout:127.0.0.1:14580 --time-scale 10 \\\n"
      "                        --lcm-url 'udpm://239.255.76.67:7701?ttl=0' --set "
      "request_offboard=true");
  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;

  std::optional<aloft::bus::BusKey> bus_key;
  if (!aloft::bus::load_key_option(bus_options, "aloft-mavlink", bus_key, std::cerr)) return 2;
  std::optional<aloft::bus::BusKey> mavlink_key;
  if (!mavlink_key_file.empty() &&
      !aloft::bus::load_key_file(mavlink_key_file, "aloft-mavlink", "--mavlink-key", mavlink_key,
                                 std::cerr))
    return 2;

  using namespace aloft::mavlink_bridge;
  std::optional<BridgeConfig> config = aloft::cli::read_config_options<BridgeConfig>(
      config_file, sets, [](const std::string& path) { return load_bridge_config_file(path); },
      apply_bridge_overrides, std::cerr);
  if (!config) return 2;
  if (!link_spec.empty()) {
    if (const std::string why = link_spec_problem(link_spec); !why.empty()) {
      std::cerr << "--link: " << why << '\n';
      return 2;
    }
    config->mavlink.link = link_spec;
  }

  const auto log = aloft::cli::stderr_logger("aloft-mavlink", log_level);

  BridgeOptions options;
  options.config = *config;
  options.lcm_url = !lcm_url.empty() ? lcm_url : aloft::cli::default_lcm_url();
  options.bus_key = std::move(bus_key);
  options.bus_link_id = static_cast<std::uint8_t>(bus_options.link_id);
  options.mavlink_key = std::move(mavlink_key);
  options.time_scale = time_scale;
  return run_bridge(options, log);
}
