# Builds TARGET in BUILD_DIR and passes when the outcome is EXPECT (success or failure); a failure
# must also print a line matching EXPECTED_REGEX, so that a build broken for another reason does
# not pass for the layering's refusal.
#   cmake -DBUILD_DIR=... -DTARGET=... -DEXPECT=failure "-DEXPECTED_REGEX=..." -P expect_build.cmake
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET}
                RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(EXPECT STREQUAL "success")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "${TARGET} should build and did not:\n${output}")
  endif()
  message(STATUS "${TARGET} builds, as it should")
elseif(EXPECT STREQUAL "failure")
  if(result EQUAL 0)
    message(FATAL_ERROR "${TARGET} built, but the layering should have refused it")
  endif()
  if(NOT output MATCHES "${EXPECTED_REGEX}")
    message(FATAL_ERROR "${TARGET} failed, but not with '${EXPECTED_REGEX}':\n${output}")
  endif()
  message(STATUS "${TARGET} is refused, as it should be: ${CMAKE_MATCH_0}")
else()
  message(FATAL_ERROR "EXPECT must be success or failure, not '${EXPECT}'")
endif()
