# Robustness tests of the parsers. The mutation test is a plain ctest with a fixed seed; the
# libFuzzer target is built only with clang, for open-ended runs by hand.
add_executable(scenario_mutation_fuzz scenario_mutation_fuzz.cpp)
target_link_libraries(scenario_mutation_fuzz PRIVATE aloft aloft_options)
target_compile_definitions(scenario_mutation_fuzz PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Sanitizers slow parsing about tenfold; fewer mutants keep the CI run within its budget.
if(ALOFT_SANITIZE)
  set(mutants 3000)
else()
  set(mutants 20000)
endif()
add_test(NAME scenario_mutation_fuzz COMMAND scenario_mutation_fuzz ${mutants})
set_tests_properties(scenario_mutation_fuzz PROPERTIES LABELS fuzz TIMEOUT 300)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(scenario_libfuzzer scenario_libfuzzer.cpp)
  target_link_libraries(scenario_libfuzzer PRIVATE aloft aloft_options)
  target_compile_options(scenario_libfuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(scenario_libfuzzer PRIVATE -fsanitize=fuzzer)
endif()
