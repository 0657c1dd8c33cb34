# daemon/: aloftd and its LCM bridge. The bridge (aloft_bridge) converts between libaloft's types
# and the LCM messages, validating what arrives; aloft-sim links it too.
add_library(aloft_bridge STATIC)
file(GLOB ALOFT_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
target_sources(aloft_bridge PRIVATE ${ALOFT_BRIDGE_SOURCES})
target_include_directories(aloft_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_bridge PUBLIC aloft aloft_lcmtypes PRIVATE aloft_options)

# aloftd's own pieces (threads, clocks, health), linked by aloftd and tested in tests/unit.
add_library(aloftd_core STATIC)
file(GLOB ALOFTD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
target_sources(aloftd_core PRIVATE ${ALOFTD_CORE_SOURCES})
target_include_directories(aloftd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloftd_core PUBLIC aloft_bridge PRIVATE aloft_options)

# aloftd itself: the threads and the LCM runtime over the core above.
if(ALOFT_BUILD_TOOLS)
  add_executable(aloftd main.cpp daemon.cpp)
  target_link_libraries(aloftd PRIVATE aloftd_core aloft_options aloft_cli spdlog::spdlog
                                       PkgConfig::SYSTEMD Threads::Threads)
  set_target_properties(aloftd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/daemon)
  install(TARGETS aloftd RUNTIME DESTINATION bin)

  # Bad input on the command line: a clear message and exit 2 (which systemd does not restart).
  add_test(NAME aloftd_help COMMAND aloftd --help)
  function(aloftd_refuses name stderr_regex)
    string(REPLACE ";" "\\;" args "${ARGN}")
    add_test(NAME aloftd_refuses_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloftd> "-DARGS=${ARGN}" -DEXPECTED_EXIT=2
              "-DEXPECTED_STDERR=${stderr_regex}" -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
  endfunction()
  aloftd_refuses(unknown_option "The following argument was not expected: --frob" --frob)
  aloftd_refuses(bad_time_scale "--time-scale: '0' is not in \\[0.01, 1000\\]" --time-scale 0)
  aloftd_refuses(nan_time_scale "--time-scale: 'nan' is not a finite number" --time-scale nan)
  aloftd_refuses(missing_config "none.yaml: cannot open: no such file"
                 --config ${CMAKE_CURRENT_BINARY_DIR}/none.yaml)
  aloftd_refuses(unknown_key "--set bogus=1: unknown key 'bogus'" --set bogus=1)
  aloftd_refuses(bad_mission "bad_misspelt_key.yaml:9: agents\\[0\\].cost_radus: unknown key"
                 --mission ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad_misspelt_key.yaml)
  set_tests_properties(aloftd_help aloftd_refuses_unknown_option aloftd_refuses_bad_time_scale
                       aloftd_refuses_nan_time_scale aloftd_refuses_missing_config
                       aloftd_refuses_unknown_key aloftd_refuses_bad_mission
                       PROPERTIES LABELS tool)
endif()
