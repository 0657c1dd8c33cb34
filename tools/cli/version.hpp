// The version aloft's programs print with --version (command_line.hpp's add_version_flag), from
// the one place CMake writes it: project()'s VERSION and the git commit at configure time
// (cmake/AloftVersion.cmake, generated/aloft/version.hpp). Target aloft_version.
#pragma once

namespace aloft::cli {

// "0.1.0 (git 1fe1d13)", or "0.1.0" when not built from a git checkout.
const char* version_string();

}  // namespace aloft::cli
