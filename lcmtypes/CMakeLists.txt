# LCM message types; see lcmtypes/README.md. lcm-gen runs at build time: nothing generated is
# checked in, everything lands under ${CMAKE_CURRENT_BINARY_DIR}.
#
#   aloft_lcmtypes       INTERFACE target: `#include "aloft/mission_t.hpp"`, links LCM; installed
#                        as aloft::lcmtypes (cmake/AloftPackage.cmake, docs/install.md).
#   aloft_lcmtypes_java  the jar ${CMAKE_BINARY_DIR}/aloft-lcmtypes.jar for lcm-spy, built by ALL.
#
# Each .lcm file holds one struct named after the file, so the generated file names follow from
# the .lcm names; the jar test checks that they really do.

file(GLOB ALOFT_LCM_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT ALOFT_LCM_FILES)
set(ALOFT_LCM_TYPES "")
foreach(lcm_file IN LISTS ALOFT_LCM_FILES)
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND ALOFT_LCM_TYPES ${type_name})
endforeach()

# --- C++ --------------------------------------------------------------------------------------
set(ALOFT_LCM_CPP_DIR ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(ALOFT_LCM_HEADERS "")
foreach(type_name IN LISTS ALOFT_LCM_TYPES)
  list(APPEND ALOFT_LCM_HEADERS ${ALOFT_LCM_CPP_DIR}/aloft/${type_name}.hpp)
endforeach()

# The folder is emptied first so a deleted or renamed type cannot leave a stale header behind.
# --cpp-std c++11 makes the constants constexpr (no out-of-line definitions needed).
add_custom_command(
  OUTPUT ${ALOFT_LCM_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ALOFT_LCM_CPP_DIR}/aloft
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${ALOFT_LCM_CPP_DIR} ${ALOFT_LCM_FILES}
  COMMAND ${CMAKE_COMMAND} -DHEADER_DIR=${ALOFT_LCM_CPP_DIR}/aloft
          -P ${CMAKE_CURRENT_SOURCE_DIR}/harden_cpp.cmake
  DEPENDS ${ALOFT_LCM_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/harden_cpp.cmake
  COMMENT "lcm-gen: C++ headers for the aloft LCM types"
  VERBATIM)
add_custom_target(aloft_lcmtypes_cpp DEPENDS ${ALOFT_LCM_HEADERS})

add_library(aloft_lcmtypes INTERFACE)
# SYSTEM: lcm-gen's code compares a void* with a function pointer, which -Wpedantic flags; it is
# not ours to fix, and our own code stays under the full warning set.
include(GNUInstallDirs)
# (Installed, an imported target's include folder is a system one anyway.)
target_include_directories(aloft_lcmtypes SYSTEM INTERFACE $<BUILD_INTERFACE:${ALOFT_LCM_CPP_DIR}>)
target_include_directories(aloft_lcmtypes INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(aloft_lcmtypes PROPERTIES EXPORT_NAME lcmtypes)
target_link_libraries(aloft_lcmtypes INTERFACE PkgConfig::LCM)
# lcm_coretypes.h decodes a double by writing it through an int64_t pointer. Under strict aliasing
# GCC may then keep a double's earlier value: a value-initialised message decoded at -O2 read back
# all zeros (found drawing a logged episode). Everything that touches the types compiles without it.
target_compile_options(aloft_lcmtypes INTERFACE -fno-strict-aliasing)
target_compile_features(aloft_lcmtypes INTERFACE cxx_std_11)
# Anything that links aloft_lcmtypes waits for the headers (CMake >= 3.19 follows dependencies of
# INTERFACE libraries).
add_dependencies(aloft_lcmtypes aloft_lcmtypes_cpp)

# --- Java, for lcm-spy --------------------------------------------------------------------------
set(ALOFT_LCM_JAVA_DIR ${CMAKE_CURRENT_BINARY_DIR}/java)
set(ALOFT_LCM_CLASS_DIR ${CMAKE_CURRENT_BINARY_DIR}/classes)
set(ALOFT_LCM_JAR ${CMAKE_BINARY_DIR}/aloft-lcmtypes.jar)
set(ALOFT_LCM_JAVA_SOURCES "")
foreach(type_name IN LISTS ALOFT_LCM_TYPES)
  list(APPEND ALOFT_LCM_JAVA_SOURCES ${ALOFT_LCM_JAVA_DIR}/aloft/${type_name}.java)
endforeach()

add_custom_command(
  OUTPUT ${ALOFT_LCM_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ALOFT_LCM_JAVA_DIR} ${ALOFT_LCM_CLASS_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ALOFT_LCM_JAVA_DIR} ${ALOFT_LCM_CLASS_DIR}
  COMMAND ${LCM_GEN} --java --jpath ${ALOFT_LCM_JAVA_DIR} ${ALOFT_LCM_FILES}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp ${LCM_JAR}
          -d ${ALOFT_LCM_CLASS_DIR} ${ALOFT_LCM_JAVA_SOURCES}
  COMMAND ${Java_JAR_EXECUTABLE} cf ${ALOFT_LCM_JAR} -C ${ALOFT_LCM_CLASS_DIR} aloft
  DEPENDS ${ALOFT_LCM_FILES}
  COMMENT "lcm-gen + javac: ${ALOFT_LCM_JAR}"
  VERBATIM)
add_custom_target(aloft_lcmtypes_java ALL DEPENDS ${ALOFT_LCM_JAR})

# Installed: the headers where lcm-gen's own includes find them (<aloft/NAME_t.hpp>, beside
# libaloft's part folders), the .lcm files for lcm-gen in other languages, and the jar a ground
# station needs to watch the bus (docs/install.md).
install(FILES ${ALOFT_LCM_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/aloft)
install(FILES ${ALOFT_LCM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/aloft/lcmtypes)
install(FILES ${ALOFT_LCM_JAR} DESTINATION ${CMAKE_INSTALL_DATADIR}/aloft/java)

# The jar holds every type, and lcm-spy's type discovery (lcm.util.ClassDiscoverer, which scans
# CLASSPATH) sees them as LCM types.
string(REPLACE ";" "," ALOFT_LCM_TYPE_LIST "${ALOFT_LCM_TYPES}")
add_test(NAME lcmtypes_jar_contents
  COMMAND ${CMAKE_COMMAND}
          -DJAR=${ALOFT_LCM_JAR}
          -DJAR_TOOL=${Java_JAR_EXECUTABLE}
          -DJAVA=${Java_JAVA_EXECUTABLE}
          -DLCM_JAR=${LCM_JAR}
          -DTYPES=${ALOFT_LCM_TYPE_LIST}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_jar.cmake)
set_tests_properties(lcmtypes_jar_contents PROPERTIES LABELS unit TIMEOUT 60)

# LCM's windows, live, as tools/aloft starts them (check_gui.sh; each under a private Xvfb, on
# LCM ports of its own by PID: 7800-7899 and 7900-7999; the HIL tests use 7731-7738).
#   lcm_spy_live     `tools/aloft spy --no-build` while aloft-sim publishes: it stays up, finds
#                    every aloft type, and shows each channel decoded as its type. The table is
#                    read inside the real program by a Java agent, SpyProbe (spy-probe.jar, given
#                    through JAVA_TOOL_OPTIONS).
#   lcm_replay_live  `tools/aloft replay --no-build` of a recorded flight: it stays up, and
#                    lcm-logger on its URL records every channel of the flight again.
# They need aloft-sim, so only with the tools.
set(ALOFT_SPY_PROBE_DIR ${CMAKE_CURRENT_BINARY_DIR}/spy-probe)
set(ALOFT_SPY_PROBE_JAR ${CMAKE_CURRENT_BINARY_DIR}/spy-probe.jar)
set(ALOFT_SPY_PROBE_MANIFEST ${CMAKE_CURRENT_BINARY_DIR}/spy-probe-manifest.txt)
file(WRITE ${ALOFT_SPY_PROBE_MANIFEST} "Premain-Class: SpyProbe\n")
add_custom_command(
  OUTPUT ${ALOFT_SPY_PROBE_JAR}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${ALOFT_SPY_PROBE_DIR}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ALOFT_SPY_PROBE_DIR}
  COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -d ${ALOFT_SPY_PROBE_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR}/SpyProbe.java
  COMMAND ${Java_JAR_EXECUTABLE} cfm ${ALOFT_SPY_PROBE_JAR} ${ALOFT_SPY_PROBE_MANIFEST}
          -C ${ALOFT_SPY_PROBE_DIR} SpyProbe.class
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/SpyProbe.java
  COMMENT "javac + jar: ${ALOFT_SPY_PROBE_JAR} (the lcm_spy_live test's agent)"
  VERBATIM)
add_custom_target(aloft_spy_probe ALL DEPENDS ${ALOFT_SPY_PROBE_JAR})

if(ALOFT_BUILD_TOOLS)
  set(check_gui ${CMAKE_CURRENT_SOURCE_DIR}/check_gui.sh)
  set(flight ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml)
  list(LENGTH ALOFT_LCM_TYPES type_count)
  add_test(NAME lcm_spy_live
    COMMAND ${check_gui} spy ${PROJECT_SOURCE_DIR}/tools/aloft ${CMAKE_BINARY_DIR}
            $<TARGET_FILE:aloft-sim> ${flight} 7800 ${type_count} ${ALOFT_SPY_PROBE_JAR}
            ALOFT_MISSION=mission_t ALOFT_VEHICLE_STATE=vehicle_state_t
            ALOFT_DETECTIONS=detections_t ALOFT_SCORE=score_t)
  add_test(NAME lcm_replay_live
    COMMAND ${check_gui} replay ${PROJECT_SOURCE_DIR}/tools/aloft ${CMAKE_BINARY_DIR}
            $<TARGET_FILE:aloft-sim> ${flight} 7900)
  set_tests_properties(lcm_spy_live lcm_replay_live
    PROPERTIES LABELS integration RUN_SERIAL TRUE TIMEOUT 150)
endif()
