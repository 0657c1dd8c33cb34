add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(demo)
add_subdirectory(plot)
add_subdirectory(view)
add_subdirectory(attack)
add_subdirectory(mavlink)
if(ALOFT_BUILD_BENCHMARKS)
  add_subdirectory(microbench)
endif()
# aloft-pathbench: the path planner against OMPL's PRM; built only where libompl-dev is installed.
add_subdirectory(pathbench)

# --version of every program (aloftd's too: daemon/ comes first) prints "NAME 0.1.0 (git ...)",
# exactly what this configure wrote to generated/aloft/version.hpp, and exits 0.
foreach(program IN ITEMS aloftd aloft-sim aloft-bench aloft-plot aloft-view aloft-monitor aloft-attack
                        aloft-mavlink aloft-microbench aloft-pathbench)
  if(TARGET ${program})
    add_test(NAME aloft_version_${program}
      COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${program}>
              "-DEXPECTED=${program} ${ALOFT_VERSION_STRING}"
              -P ${PROJECT_SOURCE_DIR}/tools/expect_version.cmake)
    set_tests_properties(aloft_version_${program} PROPERTIES LABELS tool)
  endif()
endforeach()
# tools/aloft --version reads the version from CMakeLists.txt's project() and asks git itself, so
# the commit part is as of now, not as of this configure: only its form is checked.
string(REPLACE "." "\\." version_regex "${PROJECT_VERSION}")
add_test(NAME aloft_version_entry_script
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=${PROJECT_SOURCE_DIR}/tools/aloft
          "-DEXPECTED_REGEX=^aloft ${version_regex}( \\(git [0-9a-zA-Z._-]+\\))?$"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_version.cmake)
set_tests_properties(aloft_version_entry_script PROPERTIES LABELS tool)
# Every C++ file git tracks follows .clang-format (tools/aloft format fixes what this lists).
add_test(NAME source_format COMMAND ${PROJECT_SOURCE_DIR}/tools/aloft format --check)
set_tests_properties(source_format PROPERTIES LABELS tool)
