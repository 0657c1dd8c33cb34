# Runs `PROGRAM ARGS...` (ARGS a ;-list) and requires exit EXPECTED_EXIT and a stderr matching
# the regular expression EXPECTED_STDERR: the bad-input ctests of the programs in tools/ (ctest's
# PASS_REGULAR_EXPRESSION cannot also test the exit status). TIMEOUT: seconds (default 60).
if(NOT DEFINED TIMEOUT)
  set(TIMEOUT 60)
endif()
execute_process(COMMAND ${PROGRAM} ${ARGS}
  RESULT_VARIABLE exit_status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT ${TIMEOUT})
if(NOT exit_status STREQUAL "${EXPECTED_EXIT}")
  message(FATAL_ERROR "expected exit ${EXPECTED_EXIT}, got '${exit_status}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${EXPECTED_STDERR}")
  message(FATAL_ERROR "stderr does not match '${EXPECTED_STDERR}':\n${err}")
endif()
