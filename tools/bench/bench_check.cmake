# The ctests of aloft-bench that need more than one run or a look inside its files (ctest's
# PASS_REGULAR_EXPRESSION cannot test exit statuses, files or several runs). Run as
#   cmake -DPROGRAM=aloft-bench -DMODE=... -DWORK=dir "-DARGS=a;b;..." [...] -P bench_check.cmake
# MODE outputs: ARGS run with --csv and --json; the CSV's header and EXPECTED_ROWS rows, the last
#               stdout line's JSON keys (worlds = EXPECTED_WORLDS).
# MODE jobs:    ARGS with --jobs 1 and --jobs 2 write byte-identical CSVs.
# MODE shards:  ARGS unsharded vs --shard 0/2 and 1/2 then --merge: same stdout, same CSV.
cmake_minimum_required(VERSION 3.25)

function(run_bench out_var)
  execute_process(COMMAND ${PROGRAM} ${ARGN}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${PROGRAM} ${ARGN}: exit '${status}'\nstdout: ${out}\nstderr: ${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

function(require_same_file a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${a} ${b} RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    file(READ ${a} text_a)
    file(READ ${b} text_b)
    message(FATAL_ERROR "${a} and ${b} differ:\n${text_a}\n---\n${text_b}")
  endif()
endfunction()

file(MAKE_DIRECTORY ${WORK})

if(MODE STREQUAL "outputs")
  run_bench(out ${ARGS} --csv ${WORK}/run.csv --json)
  file(STRINGS ${WORK}/run.csv lines)
  list(LENGTH lines count)
  math(EXPR rows "${count} - 1")
  if(NOT rows EQUAL EXPECTED_ROWS)
    message(FATAL_ERROR "expected ${EXPECTED_ROWS} CSV rows, got ${rows}")
  endif()
  list(GET lines 0 header)
  foreach(column episode config_id config planner planner.n_pg planner.depth planner.n_obs
                 planner.replan_period_s planner.n_pfs planner.n_pps planner.tau_plan_s
                 simulated_dynamics.sd world seed value time_cost danger_cost
                 classification_reward finish_reward finished classified plans mean_plan_ms
                 mean_depth utility_evaluations simulation_steps)
    string(REPLACE "," ";" columns "${header}")
    list(FIND columns ${column} at)
    if(at LESS 0)
      message(FATAL_ERROR "the CSV header lacks '${column}': ${header}")
    endif()
  endforeach()
  string(STRIP "${out}" out)
  string(REGEX REPLACE ".*\n" "" last "${out}")
  foreach(key worlds mean_value ci95 mean_plan_ms mean_depth)
    string(JSON value ERROR_VARIABLE json_error GET "${last}" ${key})
    if(json_error)
      message(FATAL_ERROR "last line '${last}': ${json_error}")
    endif()
  endforeach()
  string(JSON worlds GET "${last}" worlds)
  if(NOT worlds EQUAL EXPECTED_WORLDS)
    message(FATAL_ERROR "JSON worlds = ${worlds}, expected ${EXPECTED_WORLDS}")
  endif()
  if(NOT out MATCHES "\\| config \\| worlds \\| mean value \\| 95 % CI \\| mean plan ms \\| mean depth \\|")
    message(FATAL_ERROR "no Markdown header in:\n${out}")
  endif()
elseif(MODE STREQUAL "jobs")
  run_bench(out1 ${ARGS} --jobs 1 --csv ${WORK}/jobs1.csv)
  run_bench(out2 ${ARGS} --jobs 2 --csv ${WORK}/jobs2.csv)
  require_same_file(${WORK}/jobs1.csv ${WORK}/jobs2.csv)
  if(NOT out1 STREQUAL out2)
    message(FATAL_ERROR "stdout differs:\n${out1}\n---\n${out2}")
  endif()
elseif(MODE STREQUAL "shards")
  run_bench(whole ${ARGS} --csv ${WORK}/whole.csv --json)
  run_bench(part0 ${ARGS} --shard 0/2 --csv ${WORK}/shard0.csv)
  run_bench(part1 ${ARGS} --shard 1/2 --csv ${WORK}/shard1.csv)
  run_bench(merged --merge ${WORK}/shard1.csv ${WORK}/shard0.csv --csv ${WORK}/merged.csv --json)
  if(NOT whole STREQUAL merged)
    message(FATAL_ERROR "the merged summary differs:\n${whole}\n---\n${merged}")
  endif()
  require_same_file(${WORK}/whole.csv ${WORK}/merged.csv)
else()
  message(FATAL_ERROR "unknown MODE '${MODE}'")
endif()
