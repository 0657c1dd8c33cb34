// aloft-sim: the vehicle and the world's truth as a separate process (ARCHITECTURE.md). This file
// only parses the command line and hands over to one mode; each mode lives in its own file.
#include "check_command.hpp"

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
  app.footer(
      "Exit status: 0 success, 2 an invalid scenario (--check), other non-zero bad usage.\n"
      "Example: aloft-sim --check config/scenarios/*.yaml");
  app.require_option(1);  // a mode; --scripted-demo etc. join --check here as they arrive

  CLI11_PARSE(app, argc, argv);

  if (!check_files.empty()) return aloft::sim_tool::run_check(check_files, std::cout, std::cerr);
  return 0;
}
