# aloft-pathbench: aloft's PathPlanner against OMPL's PRM on the same random worlds, side by side
# (docs/benchmarks-path-planner.md). Optional: built only when OMPL is installed (Debian's
# libompl-dev ships /usr/share/ompl/cmake/omplConfig.cmake, found here in CONFIG mode).
find_package(ompl CONFIG QUIET)
if(NOT ompl_FOUND AND NOT OMPL_FOUND)
  message(STATUS "aloft-pathbench: OMPL not found, skipped (install libompl-dev to build it)")
  return()
endif()
# Found at the top level already; asked again so this folder also builds when added on its own.
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
add_executable(aloft-pathbench pathbench.cpp)
# OMPL's headers are not warning-clean under -Wpedantic: include them as system headers.
target_include_directories(aloft-pathbench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# OMPL_LIBRARIES also names Boost's and ODE's development symlinks (libboost_*.so), which Debian
# leaves out unless their -dev packages are installed; libompl.so already records them as its
# own runtime dependencies, so linking libompl alone is enough.
find_library(ALOFT_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} REQUIRED)
target_link_libraries(aloft-pathbench PRIVATE aloft aloft_options aloft_cli Threads::Threads
  ${ALOFT_OMPL_LIBRARY})
set_target_properties(aloft-pathbench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/pathbench)
