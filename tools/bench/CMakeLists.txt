# aloft-bench: lock-step episodes over random worlds or scenarios, a grid of configurations,
# in parallel; CSV per episode, Markdown and JSON summaries (main.cpp --help).
add_library(aloft_bench_core STATIC runner.cpp summary.cpp csv_table.cpp fit_costs.cpp paired.cpp)
target_include_directories(aloft_bench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/tools/common)
target_link_libraries(aloft_bench_core PUBLIC aloft Threads::Threads PRIVATE aloft_options)
add_executable(aloft-bench main.cpp)
target_link_libraries(aloft-bench PRIVATE aloft_bench_core aloft_options aloft_cli)
set_target_properties(aloft-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/bench)
install(TARGETS aloft-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Unit tests of the bench's own code, beside their subjects (fit_costs_test.cpp tests fit_costs.*).
include(GoogleTest)
file(GLOB bench_unit_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(aloft_bench_test ${bench_unit_tests})
target_link_libraries(aloft_bench_test PRIVATE aloft_bench_core aloft_options GTest::gtest_main)
gtest_discover_tests(aloft_bench_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# ctests: tiny runs (4 worlds of 20 s, about 0.1 s each), label `tool`.
set(bench_check ${CMAKE_CURRENT_SOURCE_DIR}/bench_check.cmake)
set(bench_work ${CMAKE_CURRENT_BINARY_DIR}/test-output)
set(bench_tiny --worlds 4 --seed0 3 --duration 20 -q)

add_test(NAME aloft_bench_help COMMAND aloft-bench --help)
set_tests_properties(aloft_bench_help PROPERTIES PASS_REGULAR_EXPRESSION "--worlds N.*--merge CSV")

add_test(NAME aloft_bench_outputs
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> -DMODE=outputs
          -DWORK=${bench_work}/outputs "-DARGS=${bench_tiny};--sweep;n_obs=2,8"
          -DEXPECTED_ROWS=8 -DEXPECTED_WORLDS=4 -P ${bench_check})
add_test(NAME aloft_bench_scenario_repeats
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> -DMODE=outputs
          -DWORK=${bench_work}/scenario
          "-DARGS=--scenario;${PROJECT_SOURCE_DIR}/config/scenarios/harbour.yaml;--repeats;3;--duration;10;-q"
          -DEXPECTED_ROWS=3 -DEXPECTED_WORLDS=3 -P ${bench_check})
add_test(NAME aloft_bench_measured
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> -DMODE=outputs
          -DWORK=${bench_work}/measured "-DARGS=${bench_tiny};--sd;measured;--jobs;2"
          -DEXPECTED_ROWS=4 -DEXPECTED_WORLDS=4 -P ${bench_check})
add_test(NAME aloft_bench_jobs_identical
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> -DMODE=jobs
          -DWORK=${bench_work}/jobs "-DARGS=${bench_tiny};--sweep;depth=1,2" -P ${bench_check})
add_test(NAME aloft_bench_shards_merge
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> -DMODE=shards
          -DWORK=${bench_work}/shards "-DARGS=${bench_tiny};--sweep;planner=aloft,greedy"
          -P ${bench_check})

# Bad input: a clear message and exit 2.
function(aloft_bench_expect name args regex)
  add_test(NAME aloft_bench_${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-bench> "-DARGS=${args}"
            -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=${regex}"
            -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
  set_tests_properties(aloft_bench_${name} PROPERTIES LABELS tool)
endfunction()
aloft_bench_expect(bad_set "--worlds;1;--set;n_ob=2"
  "--set n_ob=2: unknown key 'n_ob' \\(did you mean 'n_obs'\\?\\)")
aloft_bench_expect(bad_value "--worlds;1;--set;depth=zero" "--set depth=zero: planner\\.depth")
aloft_bench_expect(bad_sweep "--worlds;1;--sweep;depth=1,,2" "--sweep depth=1,,2: an empty value")
aloft_bench_expect(unknown_flag "--worlds;1;--bogus" "--bogus")
aloft_bench_expect(bad_shard "--worlds;1;--shard;2/2" "--shard 2/2: expected K/M")
aloft_bench_expect(bad_scenario
  "--scenario;${PROJECT_SOURCE_DIR}/tests/data/scenarios/bad_misspelt_key.yaml"
  "bad_misspelt_key.yaml:9: agents\\[0\\]\\.cost_radus: unknown key")
aloft_bench_expect(merge_missing "--merge;/nonexistent/none.csv" "none.csv: cannot open")
aloft_bench_expect(merge_not_bench_csv "--merge;${PROJECT_SOURCE_DIR}/config/default.yaml"
  "default.yaml")
aloft_bench_expect(csv_unwritable "--worlds;1;--csv;/nonexistent/dir/out.csv"
  "out.csv: cannot open for writing")
aloft_bench_expect(nothing_to_run "-q" "nothing to run")
aloft_bench_expect(fit_costs_missing "--fit-costs;/nonexistent/m.csv" "m.csv: cannot open")
aloft_bench_expect(slowdown_without_fit "--worlds;1;--slowdown;5" "--slowdown requires --fit-costs")
aloft_bench_expect(paired_missing "--paired;/nonexistent/a.csv;/nonexistent/b.csv" "a.csv: cannot open")
aloft_bench_expect(paired_one_file "--paired;/nonexistent/a.csv" "--paired")
aloft_bench_expect(nan_duration "--worlds;1;--duration;nan" "--duration: 'nan' is not a finite number")

set_tests_properties(aloft_bench_help aloft_bench_outputs aloft_bench_scenario_repeats
  aloft_bench_measured aloft_bench_jobs_identical
  aloft_bench_shards_merge PROPERTIES LABELS tool)

# A sweep through a private single-node Slurm (tools/bench/slurm/test_slurm.sh starts and stops
# munged, slurmctld and slurmd on ports 16817-16818): 4 shards + the merge equal the one-machine
# run byte for byte. Skipped (77), saying why, where Slurm cannot start (not root, not installed).
add_test(NAME bench_slurm_array
  COMMAND ${PROJECT_SOURCE_DIR}/tools/bench/slurm/test_slurm.sh $<TARGET_FILE:aloft-bench>
          ${bench_work}/slurm)
set_tests_properties(bench_slurm_array PROPERTIES LABELS tool SKIP_RETURN_CODE 77 TIMEOUT 600
  RESOURCE_LOCK slurm_ports)

# reproduce-paper: its usage, a refused part, and one part on two worlds end to end.
add_test(NAME aloft_reproduce_paper_help COMMAND ${PROJECT_SOURCE_DIR}/tools/bench/reproduce-paper --help)
set_tests_properties(aloft_reproduce_paper_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: tools/bench/reproduce-paper OUT")
add_test(NAME aloft_reproduce_paper_bad_part
  COMMAND ${CMAKE_COMMAND} -E env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/tools/bench/reproduce-paper ${bench_work}/reproduce-bad bogus)
set_tests_properties(aloft_reproduce_paper_bad_part PROPERTIES PASS_REGULAR_EXPRESSION "unknown part 'bogus'")
add_test(NAME aloft_reproduce_paper_table1
  COMMAND ${CMAKE_COMMAND} -E env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR} WORLDS=2 JOBS=1
          ${PROJECT_SOURCE_DIR}/tools/bench/reproduce-paper ${bench_work}/reproduce table1)
set_tests_properties(aloft_reproduce_paper_table1 PROPERTIES
  PASS_REGULAR_EXPRESSION "planner=aloft \\| 2 \\|.*planner=greedy \\| 2 \\|.*planner=oracle \\| 2 \\|")
add_test(NAME aloft_reproduce_paper_scenarios
  COMMAND ${CMAKE_COMMAND} -E env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR} REPEATS=1 JOBS=2
          ${PROJECT_SOURCE_DIR}/tools/bench/reproduce-paper ${bench_work}/reproduce scenarios)
set_tests_properties(aloft_reproduce_paper_scenarios PROPERTIES
  PASS_REGULAR_EXPRESSION "scenario-harbour-off.*planner=greedy \\| 1 \\|")
# compute-aware: its usage, a refused part, and the search and report at one slowdown end to end.
add_test(NAME aloft_compute_aware_help COMMAND ${PROJECT_SOURCE_DIR}/tools/bench/compute-aware --help)
set_tests_properties(aloft_compute_aware_help PROPERTIES PASS_REGULAR_EXPRESSION "usage: tools/bench/compute-aware OUT")
add_test(NAME aloft_compute_aware_bad_part
  COMMAND ${CMAKE_COMMAND} -E env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR}
          ${PROJECT_SOURCE_DIR}/tools/bench/compute-aware ${bench_work}/compute-aware-bad bogus)
set_tests_properties(aloft_compute_aware_bad_part PROPERTIES PASS_REGULAR_EXPRESSION "unknown part 'bogus'")
add_test(NAME aloft_compute_aware_search_report
  COMMAND ${CMAKE_COMMAND} -E env ALOFT_BUILD_DIR=${CMAKE_BINARY_DIR} SLOWDOWNS=3 SEARCH_WORLDS=1
          WORLDS=2 JOBS=2 ${PROJECT_SOURCE_DIR}/tools/bench/compute-aware ${bench_work}/compute-aware
          search report)
set_tests_properties(aloft_compute_aware_search_report PROPERTIES
  PASS_REGULAR_EXPRESSION "cost_scale 3; fixed: depth=.*\\| default \\| 2 \\|.*\\| fixed \\| 2 \\|.*\\| greedy \\| 2 \\|.*pairs")
set_tests_properties(aloft_compute_aware_help aloft_compute_aware_bad_part
  aloft_compute_aware_search_report PROPERTIES LABELS tool)
set_tests_properties(aloft_reproduce_paper_help aloft_reproduce_paper_bad_part
  aloft_reproduce_paper_table1 aloft_reproduce_paper_scenarios PROPERTIES LABELS tool)
