# LCM message types; see lcmtypes/README.md. lcm-gen runs at build time: nothing generated is
# checked in, everything lands under ${CMAKE_CURRENT_BINARY_DIR}.
#
#   aloft_lcmtypes       INTERFACE target: `#include "aloft/mission_t.hpp"`, links LCM.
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
target_include_directories(aloft_lcmtypes SYSTEM INTERFACE ${ALOFT_LCM_CPP_DIR})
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

# Headers are build-time only; the jar is what a ground station needs to watch the bus.
install(FILES ${ALOFT_LCM_JAR} DESTINATION share/aloft/java)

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
