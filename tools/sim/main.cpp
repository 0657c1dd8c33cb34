// aloft-sim: the vehicle and the world's truth as a separate process (docs/architecture.md). This
// file only parses the command line and hands over to one mode; each mode lives in its own file.
#include "check_command.hpp"
#include "live_command.hpp"
#include "mavlink_live.hpp"
#include "scripted_demo_command.hpp"

#include "bus_options.hpp"
#include "command_line.hpp"
#include "signed_bus.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-sim: the UAV's world and vehicle for aloft.\n"
      "Scenario files are YAML (see config/scenarios/README.md)."};
  app.set_help_flag("-h,--help", "Print this help and exit");
  aloft::cli::add_version_flag(app, "aloft-sim");

  std::vector<std::string> check_files;
  auto* check = app.add_option(
      "--check", check_files,
      "Validate scenario files and exit: one summary line per valid file on stdout; errors as "
      "FILE:LINE: key.path: reason on stderr. Exit 0 if all are valid, 2 otherwise");
  check->type_name("FILE")->expected(1, -1);
  std::string demo_file;
  auto* demo = app.add_option("--scripted-demo", demo_file,
                              "Fly one episode of the scenario with the scripted pilot (no belief, "
                              "no planner) and print its score as one JSON line on stdout")
                   ->type_name("FILE")
                   ->excludes(check);
  aloft::sim_tool::LiveOptions live;
  auto* scenario =
      app.add_option(
             "--scenario", live.scenario,
             "Fly the scenario live on LCM for aloftd: publish ALOFT_MISSION (at start "
             "and 1 Hz), ALOFT_VEHICLE_STATE (20 Hz), ALOFT_DETECTIONS, "
             "ALOFT_CLASSIFICATION (each, and all so far again at 1 Hz) and ALOFT_SCORE "
             "(1 Hz), obey ALOFT_COMMAND, and at the "
             "episode's end print the score as one JSON line on stdout. FILE or random:SEED. "
             "With --mavlink the vehicle is on MAVLink instead (see there)")
          ->type_name("FILE|random:SEED")
          ->excludes(check)
          ->excludes(demo);
  app.add_option("--rate", live.rate, "With --scenario: sim seconds per wall second (default 1)")
      ->type_name("R")
      ->check(aloft::cli::finite_in(0.01, 1000.0))
      ->needs(scenario);
  live.lcm_url = aloft::cli::default_lcm_url();
  app.add_option("--lcm-url", live.lcm_url,
                 "With --scenario: the LCM URL (default: $LCM_DEFAULT_URL, else "
                 "udpm://239.255.76.67:7667?ttl=0)")
      ->type_name("URL")
      ->needs(scenario);
  app.add_option("--command-timeout", live.command_timeout_s,
                 "With --scenario: sim seconds without a valid command before the vehicle hovers "
                 "on its own (default 0.5, as PX4 on offboard loss); with --mavlink: how long the "
                 "last CLASSIFY command keeps the payload classifying")
      ->type_name("S")
      ->check(aloft::cli::finite_positive())
      ->needs(scenario);
  aloft::sim_tool::MavlinkOptions mavlink;
  auto* mavlink_link =
      app.add_option(
             "--mavlink", mavlink.link,
             "With --scenario: the vehicle is a PX4 autopilot in offboard mode on this MAVLink 2 "
             "link (system --mavlink-system-id, component 1), for aloft-mavlink or another "
             "offboard computer: "
             "HEARTBEAT, EXTENDED_SYS_STATE and HOME_POSITION at 1 Hz, LOCAL_POSITION_NED and "
             "ATTITUDE at 20 Hz (sim time; local NED origin at aloft's (0, 0), north = aloft +y); "
             "it takes SET_POSITION_TARGET_LOCAL_NED (position and yaw given; velocity and "
             "acceleration feed-forward ignored) in OFFBOARD and "
             "COMMAND_LONG arm, DO_SET_MODE, NAV_LAND (in a finish area: the mission's finish), "
             "REQUEST_MESSAGE. The world stays on LCM, without ALOFT_VEHICLE_STATE, and "
             "ALOFT_COMMAND only sets the payload's classify target. SPEC: udp:BIND_HOST:PORT "
             "(listen, answer the peer heard), udpout:HOST:PORT (send there, as PX4 SITL) or "
             "serial:DEVICE[:BAUD]")
          ->type_name("SPEC")
          ->needs(scenario);
  std::string mavlink_key_file;
  app.add_option("--mavlink-key", mavlink_key_file,
                 "With --mavlink: sign every frame (MAVLink 2 signing, link id 1) and take only "
                 "frames validly signed with this key: FILE holds the 32-byte secret, mode 0600 "
                 "or stricter, as --bus-key's. Without it frames go unsigned and any is taken")
      ->type_name("FILE")
      ->needs(mavlink_link);
  int mavlink_system_id = 1;
  app.add_option("--mavlink-system-id", mavlink_system_id,
                 "With --mavlink: the autopilot's system id (PX4's MAV_SYS_ID, default 1): its "
                 "frames go out as it, and it obeys only commands and setpoints for it (or for "
                 "system 0, everyone)")
      ->type_name("N")
      ->check(CLI::Range(1, 255))
      ->needs(mavlink_link);
  app.add_option("--offboard-loss-timeout", mavlink.offboard_loss_timeout_s,
                 "With --mavlink: sim seconds without a setpoint after which OFFBOARD falls back "
                 "to HOLD (PX4's COM_OF_LOSS_T, default 1); only a new DO_SET_MODE returns to "
                 "OFFBOARD")
      ->type_name("S")
      ->check(aloft::cli::finite_positive())
      ->needs(mavlink_link);
  aloft::bus::BusOptions bus_options{"", aloft::bus::kLinkAloftSim};
  aloft::bus::add_bus_options(app, bus_options, true);
  app.footer(
      "Exit status: 0 success, 2 bad usage, an invalid scenario or a refused key file, 1 LCM "
      "could not start or the MAVLink link could not open (or failed).\n"
      "Examples: aloft-sim --check config/scenarios/*.yaml\n"
      "          aloft-sim --scripted-demo config/scenarios/default.yaml\n"
      "          aloft-sim --scenario config/scenarios/harbour.yaml --rate 10 \\\n"
      "                    --lcm-url 'udpm://239.255.76.67:7701?ttl=0'\n"
      "          aloft-sim --scenario config/scenarios/default.yaml \\\n"
      "                    --mavlink udpout:127.0.0.1:14540   # for aloft-mavlink's default");

  if (const std::optional<int> status = aloft::cli::parse(app, argc, argv)) return *status;
  if (check_files.empty() && demo_file.empty() && live.scenario.empty()) {
    std::cerr << "aloft-sim: give one of --check, --scripted-demo or --scenario (see --help)\n";
    return 2;
  }

  if (!check_files.empty()) return aloft::sim_tool::run_check(check_files, std::cout, std::cerr);
  if (!demo_file.empty())
    return aloft::sim_tool::run_scripted_demo(demo_file, std::cout, std::cerr);
  if (!aloft::bus::load_key_option(bus_options, "aloft-sim", live.bus_key, std::cerr)) return 2;
  live.bus_link_id = static_cast<std::uint8_t>(bus_options.link_id);
  if (mavlink.link.empty()) return aloft::sim_tool::run_live(live, std::cout, std::cerr);
  mavlink.system_id = static_cast<std::uint8_t>(mavlink_system_id);
  if (!mavlink_key_file.empty() &&
      !aloft::bus::load_key_file(mavlink_key_file, "aloft-sim", "--mavlink-key", mavlink.key,
                                 std::cerr))
    return 2;
  return aloft::sim_tool::run_mavlink_live(live, mavlink, std::cout, std::cerr);
}
