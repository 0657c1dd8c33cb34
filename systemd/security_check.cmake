# ctest systemd_units_security: `systemd-analyze security --offline=true` on each unit in UNITS,
# failing when one is rated above THRESHOLD tenths; prints each unit's rating and, for a unit that
# fails, every exposure the analyzer found.
foreach(unit IN LISTS UNITS)
  execute_process(COMMAND ${SYSTEMD_ANALYZE} security --offline=true --threshold=${THRESHOLD}
                          --no-pager ${unit}
                  RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE errors)
  string(REGEX MATCH "Overall exposure level for [^:]*: [0-9.]+ [A-Z]+" rating "${report}")
  if(NOT rating)
    message(FATAL_ERROR "${unit}: systemd-analyze security gave no rating (status ${status}):\n${errors}${report}")
  endif()
  message(STATUS "${rating}")
  if(NOT status EQUAL 0)
    math(EXPR whole "${THRESHOLD} / 10")
    math(EXPR tenths "${THRESHOLD} % 10")
    message(FATAL_ERROR "${unit}: exposure above ${whole}.${tenths} (systemd/README.md lists what "
                        "each remaining exposure is for):\n${report}${errors}")
  endif()
endforeach()
