# aloft-sim: the simulator process. main.cpp picks a mode; each mode is a source of its own.
add_executable(aloft-sim main.cpp check_command.cpp live_command.cpp live_world.cpp mavlink_live.cpp
                         px4_emulation.cpp scripted_demo_command.cpp)
target_link_libraries(aloft-sim PRIVATE aloft aloft_bridge aloft_bus aloft_mavlink aloft_mavlink_link
                                aloft_options aloft_cli PkgConfig::SYSTEMD)
install(TARGETS aloft-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_target_properties(aloft-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/sim)

# --check accepts every shipped scenario and rejects a bad one with its located message.
file(GLOB ALOFT_SHIPPED_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/config/scenarios/*.yaml)
foreach(scenario IN LISTS ALOFT_SHIPPED_SCENARIOS)
  get_filename_component(name ${scenario} NAME_WE)
  add_test(NAME aloft_sim_check_${name} COMMAND aloft-sim --check ${scenario})
  set_tests_properties(aloft_sim_check_${name} PROPERTIES LABELS tool)
endforeach()

set(bad_scenario ${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad_misspelt_key.yaml)
add_test(NAME aloft_sim_check_bad_file
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--check;${bad_scenario}"
          -DEXPECTED_EXIT=2
          "-DEXPECTED_STDERR=bad_misspelt_key.yaml:9: agents\\[0\\]\\.cost_radus: unknown key 'cost_radus' \\(did you mean 'cost_radius'\\?\\)"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_check_missing_file
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--check;/nonexistent/none.yaml"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=none.yaml: cannot open: no such file"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_check_directory
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--check;${PROJECT_SOURCE_DIR}/config"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=config: cannot read: is a directory"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
# Files that are not regular ones are refused before they are opened (issue 15: a FIFO blocked
# --check for ever); each run under a 10 s timeout, so a hang fails rather than waits.
set(sim_fifo ${CMAKE_CURRENT_BINARY_DIR}/scenario.fifo)
if(NOT EXISTS ${sim_fifo})
  execute_process(COMMAND mkfifo ${sim_fifo})
endif()
foreach(refused IN ITEMS "dev_null|/dev/null|is a character device, not a regular file"
                         "dev_zero|/dev/zero|is a character device, not a regular file"
                         "fifo|${sim_fifo}|scenario.fifo: cannot read: is a FIFO")
  string(REPLACE "|" ";" refused "${refused}")
  list(GET refused 0 name)
  list(GET refused 1 file)
  list(GET refused 2 message)
  add_test(NAME aloft_sim_check_${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--check;${file}"
            -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=${message}" -DTIMEOUT=10
            -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
endforeach()
add_test(NAME aloft_sim_check_binary_file
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--check;$<TARGET_FILE:aloft-sim>"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=aloft-sim"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_help COMMAND aloft-sim --help)
set_tests_properties(aloft_sim_help PROPERTIES PASS_REGULAR_EXPRESSION "--check FILE")
set_tests_properties(aloft_sim_check_bad_file aloft_sim_check_missing_file
  aloft_sim_check_directory aloft_sim_check_dev_null aloft_sim_check_dev_zero aloft_sim_check_fifo
  aloft_sim_check_binary_file aloft_sim_help
  PROPERTIES LABELS tool)

# The scripted demo flies the default scenario to its end and prints a parsable score line.
add_test(NAME aloft_sim_scripted_demo
  COMMAND aloft-sim --scripted-demo ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml)
set_tests_properties(aloft_sim_scripted_demo PROPERTIES LABELS tool
  PASS_REGULAR_EXPRESSION "\\{\"value\": -?[0-9.]+, \"time_cost\": [0-9.]+")

# Live mode on a private LCM port with nobody listening: no command ever comes, so the vehicle
# idles to the mission's end (at 1000x, a third of a second) and the score line says so.
add_test(NAME aloft_sim_live_without_a_daemon
  COMMAND aloft-sim --scenario ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml --rate 1000
          --lcm-url "udpm://239.255.76.67:7702?ttl=0")
set_tests_properties(aloft_sim_live_without_a_daemon PROPERTIES LABELS tool
  PASS_REGULAR_EXPRESSION "\\{\"value\": -60, \"time_cost\": 60, .*\"sim_time_s\": 300,")
add_test(NAME aloft_sim_live_bad_random_seed
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--scenario;random:abc"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=expected random:SEED with SEED a number"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_no_mode
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=" -DEXPECTED_EXIT=2
          "-DEXPECTED_STDERR=give one of --check, --scripted-demo or --scenario"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_nan_rate
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim>
          "-DARGS=--scenario;${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml;--rate;nan"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=--rate: 'nan' is not a finite number"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
set_tests_properties(aloft_sim_live_bad_random_seed aloft_sim_no_mode aloft_sim_nan_rate
                     PROPERTIES LABELS tool)

# The MAVLink face's bad input: a link that does not open (exit 1, naming the spec), a key file
# that does not load (exit 2, naming the option), --mavlink without --scenario (exit 2); and with
# nobody on the link the vehicle waits on the ground to the mission's end (at 1000x).
set(default_scenario ${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml)
add_test(NAME aloft_sim_mavlink_bad_link
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim>
          "-DARGS=--scenario;${default_scenario};--mavlink;udpout:127.0.0.1:notaport;--lcm-url;udpm://239.255.76.67:7703?ttl=0"
          -DEXPECTED_EXIT=1 "-DEXPECTED_STDERR=--mavlink: cannot open 'udpout:127.0.0.1:notaport'"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_mavlink_missing_key
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim>
          "-DARGS=--scenario;${default_scenario};--mavlink;udpout:127.0.0.1:14999;--mavlink-key;/nonexistent/mavlink.key"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=--mavlink-key /nonexistent/mavlink.key: "
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_mavlink_needs_a_scenario
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-sim> "-DARGS=--mavlink;udpout:127.0.0.1:14999"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=--mavlink requires --scenario"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_sim_mavlink_without_an_offboard_computer
  COMMAND aloft-sim --scenario ${default_scenario} --rate 1000 --mavlink udpout:127.0.0.1:14998
          --lcm-url "udpm://239.255.76.67:7704?ttl=0")
set_tests_properties(aloft_sim_mavlink_without_an_offboard_computer PROPERTIES
  PASS_REGULAR_EXPRESSION "\\{\"value\": -60, \"time_cost\": 60, .*\"sim_time_s\": 300,")
set_tests_properties(aloft_sim_mavlink_bad_link aloft_sim_mavlink_missing_key
  aloft_sim_mavlink_needs_a_scenario aloft_sim_mavlink_without_an_offboard_computer
  PROPERTIES LABELS tool)
