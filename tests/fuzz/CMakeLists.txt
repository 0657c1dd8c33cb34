# Robustness tests of the parsers and decoders (tests/fuzz/README.md).
#
#   scenario_mutation_fuzz  a plain ctest: fixed-seed mutants of the shipped scenarios.
#   targets/NAME.cpp        one LLVMFuzzerTestOneInput each, seeded from corpus/NAME/. In every
#                           build fuzz_replay_NAME (the target with replay_main.cpp) runs the corpus
#                           and regressions/NAME/ (every crash found, kept) as the ctest
#                           fuzz_replay_NAME (labels unit and fuzz, so the ASan build runs it too).
#                           With ALOFT_FUZZ (clang) fuzz_NAME is the libFuzzer binary; the target
#                           aloft_fuzz_targets builds them all (tools/aloft fuzz runs them).
#   fuzz_make_corpus        writes the LCM seeds of corpus/ from the shipped scenarios.
add_executable(scenario_mutation_fuzz scenario_mutation_fuzz.cpp)
target_link_libraries(scenario_mutation_fuzz PRIVATE aloft aloft_options)
target_compile_definitions(scenario_mutation_fuzz PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Sanitizers slow parsing about tenfold; fewer mutants keep the CI run within its budget.
if(ALOFT_SANITIZE OR ALOFT_FUZZ)
  set(mutants 3000)
else()
  set(mutants 20000)
endif()
add_test(NAME scenario_mutation_fuzz COMMAND scenario_mutation_fuzz ${mutants})
set_tests_properties(scenario_mutation_fuzz PROPERTIES LABELS fuzz TIMEOUT 300)

# What a target may call: the library, the bridge's decoders, aloftd's input path, and where they
# exist the signed bus and aloft-view's state.
set(fuzz_libraries aloft aloft_bridge aloftd_core aloft_lcmtypes aloft_options)
if(TARGET aloft_bus)
  list(APPEND fuzz_libraries aloft_bus)
endif()
if(TARGET aloft_mavlink)
  list(APPEND fuzz_libraries aloft_mavlink)
endif()
if(TARGET aloft_view_core)
  list(APPEND fuzz_libraries aloft_view_core)
endif()

if(ALOFT_FUZZ)
  add_custom_target(aloft_fuzz_targets)
endif()
file(GLOB ALOFT_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)
list(SORT ALOFT_FUZZ_TARGETS)
set(ALOFT_FUZZ_TARGET_NAMES "")
foreach(source IN LISTS ALOFT_FUZZ_TARGETS)
  get_filename_component(name ${source} NAME_WE)
  # bus_* targets fuzz aloft_bus; without it (a tree before bus/) they are left out.
  if(name MATCHES "^bus_" AND NOT TARGET aloft_bus)
    message(STATUS "tests/fuzz: ${name} left out (no aloft_bus)")
    continue()
  endif()
  if(name MATCHES "^mavlink_" AND NOT TARGET aloft_mavlink)
    message(STATUS "tests/fuzz: ${name} left out (no aloft_mavlink)")
    continue()
  endif()
  if(name STREQUAL "view_state" AND NOT TARGET aloft_view_core)
    continue()
  endif()
  list(APPEND ALOFT_FUZZ_TARGET_NAMES ${name})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})

  add_executable(fuzz_replay_${name} ${source} replay_main.cpp)
  target_include_directories(fuzz_replay_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${name} PRIVATE ${fuzz_libraries})
  target_compile_definitions(fuzz_replay_${name} PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_replay_${name} ${corpus} ${regressions})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 120)

  if(ALOFT_FUZZ)
    add_executable(fuzz_${name} ${source})
    target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(fuzz_${name} PRIVATE ${fuzz_libraries})
    target_compile_definitions(fuzz_${name} PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
    add_dependencies(aloft_fuzz_targets fuzz_${name})
  endif()
endforeach()
if(ALOFT_FUZZ)
  # The names, for tools/aloft fuzz (one per line).
  list(JOIN ALOFT_FUZZ_TARGET_NAMES "\n" names)
  file(WRITE ${CMAKE_BINARY_DIR}/fuzz/targets.txt "${names}\n")
endif()

add_executable(fuzz_make_corpus make_corpus.cpp)
target_link_libraries(fuzz_make_corpus PRIVATE aloft aloft_bridge aloftd_core aloft_lcmtypes
                                               aloft_mavlink aloft_options)
# The MAVLink seeds are frames of the unit tests' sample messages (tests/unit/support/).
target_include_directories(fuzz_make_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(fuzz_make_corpus PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
