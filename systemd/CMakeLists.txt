# The unit files, configured twice here: with the configured install paths (what the security
# test rates), and with this build's paths for `systemd-analyze verify`, which checks that
# ExecStart's program exists. What `cmake --install` installs is configured once more then, with
# the prefix of that install (cmake/AloftInstallPaths.cmake).
include(GNUInstallDirs)
foreach(unit IN ITEMS aloftd aloft-sim aloft-mavlink)
  set(ALOFT_UNIT_BINDIR ${CMAKE_INSTALL_FULL_BINDIR})
  set(ALOFT_UNIT_CONFDIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/aloft)
  set(ALOFT_UNIT_SCENARIODIR ${CMAKE_INSTALL_FULL_DATADIR}/aloft/scenarios)
  configure_file(${unit}.service.in ${CMAKE_CURRENT_BINARY_DIR}/${unit}.service @ONLY)

  set(ALOFT_UNIT_BINDIR ${CMAKE_BINARY_DIR}/verify-bin)
  set(ALOFT_UNIT_CONFDIR ${PROJECT_SOURCE_DIR}/config)
  set(ALOFT_UNIT_SCENARIODIR ${PROJECT_SOURCE_DIR}/config/scenarios)
  configure_file(${unit}.service.in ${CMAKE_CURRENT_BINARY_DIR}/verify/${unit}.service @ONLY)
endforeach()

# verify-bin/ holds links to the built programs, so the verify copies name real executables.
add_custom_target(aloft_units_verify_bin ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/verify-bin
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:aloftd> ${CMAKE_BINARY_DIR}/verify-bin/aloftd
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:aloft-sim> ${CMAKE_BINARY_DIR}/verify-bin/aloft-sim
  COMMAND ${CMAKE_COMMAND} -E create_symlink $<TARGET_FILE:aloft-mavlink> ${CMAKE_BINARY_DIR}/verify-bin/aloft-mavlink
  DEPENDS aloftd aloft-sim aloft-mavlink)
find_program(SYSTEMD_ANALYZE systemd-analyze)
if(SYSTEMD_ANALYZE)
  add_test(NAME systemd_units_verify
    COMMAND ${SYSTEMD_ANALYZE} verify ${CMAKE_CURRENT_BINARY_DIR}/verify/aloftd.service
            ${CMAKE_CURRENT_BINARY_DIR}/verify/aloft-sim.service
            ${CMAKE_CURRENT_BINARY_DIR}/verify/aloft-mavlink.service)
  set_tests_properties(systemd_units_verify PROPERTIES LABELS tool)
  # The installed units' sandboxes: `systemd-analyze security` must rate each at most 2.0 of 10
  # (--threshold counts tenths; it exits non-zero above). systemd/README.md justifies what is left.
  add_test(NAME systemd_units_security
    COMMAND ${CMAKE_COMMAND} -DSYSTEMD_ANALYZE=${SYSTEMD_ANALYZE} -DTHRESHOLD=20
            "-DUNITS=${CMAKE_CURRENT_BINARY_DIR}/aloftd.service;${CMAKE_CURRENT_BINARY_DIR}/aloft-sim.service;${CMAKE_CURRENT_BINARY_DIR}/aloft-mavlink.service"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/security_check.cmake)
  set_tests_properties(systemd_units_security PROPERTIES LABELS tool)
endif()
# The units run, sandbox and all, under a systemd booted in namespaces of its own (try-units.sh:
# root only, skipped elsewhere): a signed episode flown, aloftd's seccomp filter, empty capability
# set and memory cap in force, the watchdog fed, exit 0 on stop.
if(EXISTS /lib/systemd/systemd)
  add_test(NAME systemd_units_run_sandboxed
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/try-units.sh ${CMAKE_BINARY_DIR} default
            ${CMAKE_CURRENT_BINARY_DIR}/try-units)
  set_tests_properties(systemd_units_run_sandboxed PROPERTIES LABELS tool RUN_SERIAL TRUE
                       TIMEOUT 360 SKIP_RETURN_CODE 77)
endif()
