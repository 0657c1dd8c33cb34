# daemon/: aloftd and its LCM bridge. The bridge (aloft_bridge) converts between libaloft's types
# and the LCM messages, validating what arrives; aloft-sim links it too.
add_library(aloft_bridge STATIC)
file(GLOB ALOFT_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
target_sources(aloft_bridge PRIVATE ${ALOFT_BRIDGE_SOURCES})
target_include_directories(aloft_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_bridge PUBLIC aloft aloft_lcmtypes aloft_lcm_codec PRIVATE aloft_options)

# aloftd's own pieces (threads, clocks, health), linked by aloftd and tested in tests/unit.
add_library(aloftd_core STATIC)
file(GLOB ALOFTD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
target_sources(aloftd_core PRIVATE ${ALOFTD_CORE_SOURCES})
target_include_directories(aloftd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloftd_core PUBLIC aloft_bridge PRIVATE aloft_options)

# aloftd's loops (estimator, planner, executor, status), each a class with its state and one
# cycle(now) over bus::MessageBus: no threads and no LCM of their own, so unit tests drive them.
add_library(aloftd_loops STATIC)
file(GLOB ALOFTD_LOOPS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loops/*.cpp)
target_sources(aloftd_loops PRIVATE ${ALOFTD_LOOPS_SOURCES})
target_link_libraries(aloftd_loops PUBLIC aloftd_core aloft_bus spdlog::spdlog PRIVATE aloft_options)

# aloftd itself: the threads and the LCM runtime over the loops above.
if(ALOFT_BUILD_TOOLS)
  add_executable(aloftd main.cpp daemon.cpp)
  target_link_libraries(aloftd PRIVATE aloftd_loops aloftd_core aloft_bus aloft_options aloft_cli
                                       spdlog::spdlog PkgConfig::SYSTEMD Threads::Threads)
  set_target_properties(aloftd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/daemon)
  install(TARGETS aloftd RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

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
  # The oracle needs the truth, which only a simulation has: refused at startup, naming the key.
  aloftd_refuses(oracle_planner
    "planner\\.kind: 'oracle' plans on the true state of the world, which only a simulation has"
    --set planner.kind=oracle)
  aloftd_refuses(bad_mission "bad_misspelt_key.yaml:9: agents\\[0\\].cost_radus: unknown key"
                 --mission ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad_misspelt_key.yaml)
  # --bus-key: a key file others may read, or a FIFO, is refused up front (bus/bus_key.hpp).
  set(key_work ${CMAKE_CURRENT_BINARY_DIR}/bus-key-test)
  file(MAKE_DIRECTORY ${key_work})
  file(WRITE ${key_work}/readable.key "0123456789abcdef0123456789abcdef")
  file(CHMOD ${key_work}/readable.key PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  aloftd_refuses(readable_bus_key
    "aloftd: --bus-key [^\n]*readable.key: mode 0644 lets others read the bus key; it must be 0600"
    --bus-key ${key_work}/readable.key)
  aloftd_refuses(bus_key_directory
    "aloftd: --bus-key [^\n]*: the bus key must be a regular file; this is a directory"
    --bus-key ${key_work})
  set_tests_properties(aloftd_refuses_readable_bus_key aloftd_refuses_bus_key_directory
                       PROPERTIES LABELS tool)
  # --mission and --config name regular files: a FIFO (which blocked aloftd for ever), a device or
  # a directory is refused before it is opened (issue 15), each run under a 10 s timeout.
  set(daemon_fifo ${CMAKE_CURRENT_BINARY_DIR}/input.fifo)
  if(NOT EXISTS ${daemon_fifo})
    execute_process(COMMAND mkfifo ${daemon_fifo})
  endif()
  foreach(flag IN ITEMS mission config)
    foreach(refused IN ITEMS "fifo|${daemon_fifo}|input.fifo: cannot read: is a FIFO"
                             "dev_zero|/dev/zero|/dev/zero: cannot read: is a character device"
                             "directory|${CMAKE_CURRENT_SOURCE_DIR}|daemon: cannot read: is a directory")
      string(REPLACE "|" ";" refused "${refused}")
      list(GET refused 0 name)
      list(GET refused 1 file)
      list(GET refused 2 message)
      add_test(NAME aloftd_refuses_${flag}_${name}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloftd> "-DARGS=--${flag};${file}"
                -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=${message}" -DTIMEOUT=10
                -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
      set_tests_properties(aloftd_refuses_${flag}_${name} PROPERTIES LABELS tool)
    endforeach()
  endforeach()
  set_tests_properties(aloftd_help aloftd_refuses_unknown_option aloftd_refuses_bad_time_scale
                       aloftd_refuses_nan_time_scale aloftd_refuses_missing_config
                       aloftd_refuses_unknown_key aloftd_refuses_oracle_planner
                       aloftd_refuses_bad_mission
                       PROPERTIES LABELS tool)
endif()
