# The layering of libaloft (lib/layers.txt, docs/architecture.md) holds.
#
#   layering_check            every include of lib/, each part target's links in this build
#                             (lib/layering-links.txt) and docs/architecture.md's part table
#                             agree with lib/layers.txt (no build of its own: label unit)
#   layering_check_self_test  the check reports a planted violation of each kind
#   layering_build_*          probes outside `all`, built by the test: a source on aloft_geometry
#                             that includes a planning header must not compile, a program on
#                             aloft_world that calls config must not link; the control on
#                             aloft_geometry that includes core must build (label tool)
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(check ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py)
add_test(NAME layering_check
         COMMAND ${Python3_EXECUTABLE} ${check} --source-dir ${PROJECT_SOURCE_DIR}
                 --links ${CMAKE_BINARY_DIR}/lib/layering-links.txt)
add_test(NAME layering_check_self_test
         COMMAND ${Python3_EXECUTABLE} ${check} --source-dir ${PROJECT_SOURCE_DIR} --self-test)
set_tests_properties(layering_check layering_check_self_test PROPERTIES LABELS unit TIMEOUT 60)

# The include probes compile as a source of lib/geometry would: geometry's include path, options.
foreach(probe IN ITEMS lower_include upper_include)
  add_library(layering_probe_${probe} OBJECT EXCLUDE_FROM_ALL probe_${probe}.cpp)
  target_include_directories(layering_probe_${probe} PRIVATE
                             $<TARGET_PROPERTY:aloft_geometry,INCLUDE_DIRECTORIES>)
  target_link_libraries(layering_probe_${probe} PRIVATE aloft_geometry aloft_options)
endforeach()
add_executable(layering_probe_upper_symbol EXCLUDE_FROM_ALL probe_upper_symbol.cpp)
target_link_libraries(layering_probe_upper_symbol PRIVATE aloft_world aloft_options)

function(layering_build_test name target expect regex)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=${target} -DEXPECT=${expect}
            "-DEXPECTED_REGEX=${regex}" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_build.cmake)
  # One build of this tree at a time: two ninjas in one build directory race on its logs.
  set_tests_properties(${name} PROPERTIES LABELS tool TIMEOUT 300 RESOURCE_LOCK aloft_build_tree)
endfunction()
layering_build_test(layering_build_allows_a_lower_include layering_probe_lower_include success "")
# GCC: "aloft/planning/plan.hpp: No such file or directory"; clang: "'aloft/planning/plan.hpp'
# file not found".
layering_build_test(layering_build_refuses_an_upper_include layering_probe_upper_include failure
                    "aloft/planning/plan\\.hpp'?:? (No such file or directory|file not found)")
# GNU ld: "undefined reference to `aloft::config_keys()'"; lld: "undefined symbol:
# aloft::config_keys()".
layering_build_test(layering_link_refuses_an_upper_symbol layering_probe_upper_symbol failure
                    "undefined (reference to .|symbol: )aloft::config_keys\\(\\)")
