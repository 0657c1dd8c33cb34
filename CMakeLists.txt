# aloft: belief-space planning autonomy for a UAV. See README.md for the layout.
cmake_minimum_required(VERSION 3.25)
project(aloft VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ALOFT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ALOFT_SANITIZE_THREAD "Build with ThreadSanitizer (aloftd's threads; tools/aloft test --tsan)" OFF)
option(ALOFT_BUILD_BENCHMARKS "Build aloft-microbench (Google Benchmark)" ON)
# The sanitizer build of CI needs only the library and its unit tests.
option(ALOFT_BUILD_TOOLS "Build the programs in tools/ (aloft-sim, aloft-bench, ...)" ON)
# The libFuzzer build (clang; tools/aloft fuzz): libraries instrumented, see cmake/AloftFuzz.cmake.
option(ALOFT_FUZZ "Build the libFuzzer targets of tests/fuzz with every library instrumented" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/AloftCompilerFlags.cmake)
include(cmake/AloftFuzz.cmake)
include(cmake/AloftDependencies.cmake)
# The version --version prints: generated/aloft/version.hpp, target aloft_version.
include(cmake/AloftVersion.cmake)
# Install folders (bin, lib, include, etc): every install rule and the units take them from here.
include(GNUInstallDirs)

enable_testing()

add_subdirectory(lcmtypes)
add_subdirectory(lib)
# Signed LCM (aloft_bus): every program on the bus signs and verifies through it.
add_subdirectory(bus)
# MAVLink 2 (aloft_mavlink: codec, framing, signing; aloft_mavlink_link: UDP and serial links).
add_subdirectory(mavlink)
# The programs' shared command-line checks and --version (tools/cli, header-only over CLI11).
add_library(aloft_cli INTERFACE)
target_include_directories(aloft_cli INTERFACE ${PROJECT_SOURCE_DIR}/tools/cli)
target_link_libraries(aloft_cli INTERFACE CLI11::CLI11 aloft_version)
add_subdirectory(daemon)
if(ALOFT_BUILD_TOOLS)
  add_subdirectory(tools)
  add_subdirectory(systemd)
else()
  # aloft-view decodes whatever the bus carries: its unit tests run under the sanitizers too.
  add_subdirectory(tools/view)
  # aloft-mavlink's pure parts (aloft_mavlink_bridge), for their unit tests in tests/unit.
  add_subdirectory(tools/mavlink)
endif()
add_subdirectory(tests)

# `cmake --install` and CPack's .deb: libaloft and its CMake and pkg-config files, the LCM types,
# the configuration and the systemd units; docs/install.md says what goes where.
include(cmake/AloftPackage.cmake)
