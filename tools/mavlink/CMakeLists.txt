# aloft-mavlink: the vehicle bridge between aloftd's LCM bus and a MAVLink autopilot. Its pure
# parts (frame mapping, setpoint follower, offboard handshake, telemetry, intakes, config) are
# aloft_mavlink_bridge, which tests/unit tests (mavlink_bridge_*_test.cpp) in every build, the
# sanitizers' included; the program (main.cpp, runtime.cpp: LCM, the link, signals) only with the
# tools.
add_library(aloft_mavlink_bridge STATIC
  autopilot_modes.cpp bridge_config.cpp local_frame.cpp mission_intake.cpp offboard_handshake.cpp
  setpoint_follower.cpp telemetry.cpp)
target_include_directories(aloft_mavlink_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_mavlink_bridge PUBLIC aloft aloft_bridge aloft_lcmtypes aloft_mavlink
                                           PRIVATE aloft_lcm_codec aloft_options)

if(ALOFT_BUILD_TOOLS)
  include(GNUInstallDirs)
  add_executable(aloft-mavlink main.cpp runtime.cpp)
  target_link_libraries(aloft-mavlink PRIVATE aloft_mavlink_bridge aloft_mavlink_link aloft_bus
                                      aloft_options aloft_cli spdlog::spdlog PkgConfig::SYSTEMD)
  set_target_properties(aloft-mavlink PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                 ${CMAKE_BINARY_DIR}/tools/mavlink)
  install(TARGETS aloft-mavlink RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

  # Bad input on the command line or in the config: a clear message and exit 2 (which systemd
  # does not restart); a link that cannot open: exit 1.
  add_test(NAME aloft_mavlink_help COMMAND aloft-mavlink --help)
  set_tests_properties(aloft_mavlink_help PROPERTIES LABELS tool
                       PASS_REGULAR_EXPRESSION "--mavlink-key FILE")
  function(aloft_mavlink_exits name status stderr_regex)
    string(REPLACE ";" "\\;" args "${ARGN}")
    add_test(NAME aloft_mavlink_${name}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-mavlink> "-DARGS=${ARGN}"
              -DEXPECTED_EXIT=${status} "-DEXPECTED_STDERR=${stderr_regex}" -DTIMEOUT=20
              -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
    set_tests_properties(aloft_mavlink_${name} PROPERTIES LABELS tool)
  endfunction()
  aloft_mavlink_exits(refuses_unknown_option 2 "The following argument was not expected: --frob"
                      --frob)
  aloft_mavlink_exits(refuses_bad_set 2
    "--set vehicle.altitude_m=-5: vehicle\\.altitude_m: must be > 0 and <= 10000, got -5"
    --set vehicle.altitude_m=-5)
  aloft_mavlink_exits(refuses_unknown_key 2
    "--set altitude=5: unknown key 'altitude' \\(did you mean 'altitude_m'\\?\\)" --set altitude=5)
  aloft_mavlink_exits(refuses_missing_config 2 "none.yaml: cannot open: no such file"
                      --config ${CMAKE_CURRENT_BINARY_DIR}/none.yaml)
  aloft_mavlink_exits(refuses_bad_link_spec 2
    "--link: expected udp:HOST:PORT, udpout:HOST:PORT or serial:DEVICE\\[:BAUD\\], got 'tcp:1.2.3.4:5'"
    --link tcp:1.2.3.4:5)
  aloft_mavlink_exits(refuses_bad_link_port 2
    "--link: the port of 'udp:0.0.0.0:99999' is not a number from 1 to 65535"
    --link udp:0.0.0.0:99999)
  aloft_mavlink_exits(refuses_nan_time_scale 2 "--time-scale: 'nan' is not a finite number"
                      --time-scale nan)
  # A well-formed spec that does not open (no such tty) is exit 1, as LCM that does not start.
  aloft_mavlink_exits(cannot_open_link 1 "cannot open the MAVLink link"
                      --link serial:/nonexistent/tty --lcm-url "udpm://239.255.76.67:7769?ttl=0")
  # The shipped config is read back without an error (a running bridge would stop at the link).
  aloft_mavlink_exits(reads_the_shipped_config 1 "cannot open the MAVLink link"
                      --config ${PROJECT_SOURCE_DIR}/config/aloft-mavlink.yaml
                      --link serial:/nonexistent/tty --lcm-url "udpm://239.255.76.67:7769?ttl=0")
endif()
