// aloft-sim: the vehicle and the world's truth as a separate process (ARCHITECTURE.md). This file
// only parses the command line and hands over to one mode; each mode lives in its own file.
#include "check_command.hpp"
#include "scripted_demo_command.hpp"

#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{
      "aloft-sim: the UAV's world and vehicle for aloft.\n"
      "Scenario files are YAML (see config/scenarios/README.md)."};
  app.set_help_flag("-h,--help", "Print this help and exit");

  std::vector<std::string> check_files;
  auto* check = app.add_option(
      "--check", check_files,
      "Validate scenario files and exit: one summary line per valid file on stdout; errors as "
      "FILE:LINE: key.path: reason on stderr. Exit 0 if all are valid, 2 otherwise");
  check->type_name("FILE")->expected(1, -1);
  std::string demo_file;
  app.add_option("--scripted-demo", demo_file,
                 "Fly one episode of the scenario with the scripted pilot (no belief, no planner) "
                 "and print its score as one JSON line on stdout")
      ->type_name("FILE")
      ->excludes(check);
  app.footer(
      "Exit status: 0 success, 2 an invalid scenario (--check), other non-zero bad usage.\n"
      "Examples: aloft-sim --check config/scenarios/*.yaml\n"
      "          aloft-sim --scripted-demo config/scenarios/default.yaml");
  app.require_option(1);  // exactly one mode

  CLI11_PARSE(app, argc, argv);

  if (!check_files.empty()) return aloft::sim_tool::run_check(check_files, std::cout, std::cerr);
  return aloft::sim_tool::run_scripted_demo(demo_file, std::cout, std::cerr);
}
