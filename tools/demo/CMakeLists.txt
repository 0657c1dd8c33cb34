# aloft-monitor: the live progress line of `tools/aloft demo`.
add_executable(aloft-monitor monitor.cpp)
target_link_libraries(aloft-monitor PRIVATE aloft_lcmtypes aloft_bus aloft_options aloft_cli)
set_target_properties(aloft-monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/demo)
install(TARGETS aloft-monitor RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The monitor's final line is the final score: aloft-sim flies the default scenario with no daemon
# at 100x (the vehicle idles to the end: -60 at 300 s, in 3 s), and the monitor must end by itself
# with "episode over" and the JSON's score, not the 1 Hz score of a second before the end.
set(demo_check ${CMAKE_CURRENT_SOURCE_DIR}/demo_check.sh)
set(demo_work ${CMAKE_CURRENT_BINARY_DIR}/test-output)
add_test(NAME aloft_monitor_final_line
  COMMAND ${demo_check} monitor $<TARGET_FILE:aloft-monitor> $<TARGET_FILE:aloft-sim>
          ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml "udpm://239.255.76.67:7741?ttl=0"
          ${demo_work}/monitor)
set_tests_properties(aloft_monitor_final_line PROPERTIES LABELS tool TIMEOUT 60)

# `tools/aloft demo` itself, on this build (ALOFT_BUILD_DIR). Its build step is a no-op unless
# the tree changed since the build (then it builds, hence the long timeouts); one at a time:
# they share the build folder's `cmake --build`.
set(demo_env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR} ALOFT_JOBS=2)
# The whole demo, aloftd flying tests/data/scenarios/demo_short.yaml at 20x: the last progress
# line agrees with the final JSON.
add_test(NAME aloft_demo_final_line
  COMMAND ${demo_check} demo ${PROJECT_SOURCE_DIR}/tools/aloft
          ${PROJECT_SOURCE_DIR}/tests/data/scenarios/demo_short.yaml 20 ${demo_work}/demo)
# A bad scenario is refused up front (aloft-sim --check) with its located message, exit 2.
add_test(NAME aloft_demo_bad_scenario
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DARGS=demo;--scenario;${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad_misspelt_key.yaml;--record;${demo_work}/bad-scenario.lcmlog"
          -DEXPECTED_EXIT=2
          "-DEXPECTED_STDERR=bad_misspelt_key.yaml:9: agents\\[0\\]\\.cost_radus: unknown key 'cost_radus'.*is not a valid scenario"
          -DTIMEOUT=280 -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
# A child failing once started: aloft-sim refusing random:abc (no up-front check for random
# worlds), and lcm-logger unable to write its record (a directory). The demo stops, names the
# child, shows what it printed and exits with its status.
add_test(NAME aloft_demo_sim_fails
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DARGS=demo;--scenario;random:abc;--record;${demo_work}/sim-fails.lcmlog"
          -DEXPECTED_EXIT=2
          "-DEXPECTED_STDERR=demo: aloft-sim failed \\(exit 2\\); its messages [^\n]*:\nrandom:abc: expected random:SEED with SEED a number"
          -DTIMEOUT=280 -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
file(MAKE_DIRECTORY ${demo_work}/a-directory)
add_test(NAME aloft_demo_logger_fails
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DARGS=demo;--rate;10;--record;${demo_work}/a-directory"
          -DEXPECTED_EXIT=1
          "-DEXPECTED_STDERR=demo: lcm-logger stopped before the episode's end \\(exit 1\\); its messages [^\n]*:\n[^\n]*Is a directory"
          -DTIMEOUT=280 -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
# --view: aloft-view beside the demo, its address said, and the replay command at the end.
add_test(NAME aloft_demo_view
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DARGS=demo;--rate;20;--view;--view-http;127.0.0.1:0;--scenario;${PROJECT_SOURCE_DIR}/tests/data/scenarios/demo_short.yaml;--record;${demo_work}/view.lcmlog"
          -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=watch it live in a browser: http://127\\.0\\.0\\.1:[0-9]+/.*replay it in the browser: [^\n]*aloft-view --log [^\n]*view\\.lcmlog"
          -DTIMEOUT=280 -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
# --mavlink: the vehicle flown through aloft-mavlink and aloft-sim's PX4 face; the mission ends
# with the final line agreeing with the JSON, as over LCM.
add_test(NAME aloft_demo_mavlink
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DARGS=demo;--rate;20;--mavlink;--scenario;${PROJECT_SOURCE_DIR}/tests/data/scenarios/demo_short.yaml;--record;${demo_work}/mavlink.lcmlog"
          -DEXPECTED_EXIT=0
          "-DEXPECTED_STDERR=MAVLink 2 on udp 127\\.0\\.0\\.1:[0-9]+, signed with [^\n]*mavlink-mavlink\\.key.*episode over.*the bus was recorded to [^\n]*mavlink\\.lcmlog"
          -DTIMEOUT=280 -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
set_tests_properties(aloft_demo_final_line aloft_demo_bad_scenario aloft_demo_sim_fails
  aloft_demo_logger_fails aloft_demo_view aloft_demo_mavlink PROPERTIES LABELS tool ENVIRONMENT "${demo_env}"
  RESOURCE_LOCK aloft_demo TIMEOUT 300)
