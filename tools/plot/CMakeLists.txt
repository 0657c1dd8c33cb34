# aloft-plot: pictures with Cairo (PNG, SVG, PDF). aloft_plot_core holds the drawing code, which
# aloft-plot and its tests share.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(aloft_plot_core STATIC canvas.cpp episode_picture.cpp log_reading.cpp problem_picture.cpp
                                   sweep_picture.cpp world_picture.cpp)
target_include_directories(aloft_plot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_plot_core PUBLIC aloft aloft_bench_core aloft_bridge aloft_bus
                                             PkgConfig::CAIRO
                                      PRIVATE aloft_options)

add_executable(aloft-plot main.cpp)
target_link_libraries(aloft-plot PRIVATE aloft_plot_core aloft_options aloft_cli)
set_target_properties(aloft-plot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/plot)
install(TARGETS aloft-plot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

include(GoogleTest)
add_executable(aloft_plot_test world_picture_test.cpp sweep_picture_test.cpp
                               problem_picture_test.cpp episode_picture_test.cpp)
target_link_libraries(aloft_plot_test PRIVATE aloft_plot_core aloft_options GTest::gtest_main)
target_compile_definitions(aloft_plot_test PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PLOT_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test-output)
gtest_discover_tests(aloft_plot_test PROPERTIES LABELS unit)

# aloft_plot_cli(NAME EXIT STDERR_REGEX ARGS...): aloft-plot run as a user would, its exit status
# and stderr checked.
set(PLOT_OUT ${CMAKE_CURRENT_BINARY_DIR}/test-output)
set(SCENARIOS ${PROJECT_SOURCE_DIR}/config/scenarios)
function(aloft_plot_cli name exit_status stderr_regex)
  string(REPLACE ";" "\\;" args "${ARGN}")  # keep the list one -DARGS value
  add_test(NAME aloft_plot_${name}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-plot> "-DARGS=${ARGN}"
            -DEXPECTED_EXIT=${exit_status} "-DEXPECTED_STDERR=${stderr_regex}"
            -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
  set_tests_properties(aloft_plot_${name} PROPERTIES LABELS tool)
endfunction()

aloft_plot_cli(world_svg 0 "wrote .*cli-world.svg" world ${SCENARIOS}/harbour.yaml -o ${PLOT_OUT}/cli-world.svg)
aloft_plot_cli(problem_pdf 0 "wrote .*cli-problem.pdf"
               problem ${SCENARIOS}/default.yaml --seed 3 --at 2 -o ${PLOT_OUT}/cli-problem.pdf)
aloft_plot_cli(episode_png 0 "wrote .*cli-episode.png"
               episode random:4 --seed 4 --width 1200 --height 800 -o ${PLOT_OUT}/cli-episode.png)
aloft_plot_cli(bad_format 2 "x.gif: the picture's format comes from its extension"
               world ${SCENARIOS}/default.yaml -o x.gif)
aloft_plot_cli(problem_after_the_end 2 "--at 400: a replan's time is from 0 to before the mission's end \\(300 s\\)"
               problem ${SCENARIOS}/default.yaml --at 400 -o ${PLOT_OUT}/late.svg)
aloft_plot_cli(missing_scenario 2 "nonexistent.yaml: cannot open" world /nonexistent.yaml)
aloft_plot_cli(missing_log 2 "none.lcmlog: cannot open: no such file" episode --log ${PLOT_OUT}/none.lcmlog)
# Logs that are not regular files are refused before liblcm opens them (a FIFO blocked it for
# ever, /dev/zero was scanned for ever), and an event claiming 2 GiB of data is reported by file
# and event, not handed to liblcm's reader (which crashed on it): issue 15.
set(PLOT_FIFO ${PLOT_OUT}/log.fifo)
if(NOT EXISTS ${PLOT_FIFO})
  execute_process(COMMAND mkfifo ${PLOT_FIFO})
endif()
# sync EDA1DA01, event 0, utime 0, an 11-byte channel, 0x7fffffff bytes of data; then the channel
# and 64 bytes.
execute_process(COMMAND printf "\\355\\241\\332\\001\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\0\\013\\177\\377\\377\\377ALOFT_SCORE%064d" 0
                OUTPUT_FILE ${PLOT_OUT}/two-gib.lcmlog)
aloft_plot_cli(fifo_log 2 "log.fifo: cannot read: is a FIFO" episode --log ${PLOT_FIFO})
aloft_plot_cli(dev_zero_log 2 "/dev/zero: cannot read: is a character device" episode --log /dev/zero)
aloft_plot_cli(directory_log 2 "test-output: cannot read: is a directory" episode --log ${PLOT_OUT})
aloft_plot_cli(two_gib_event 2
               "two-gib.lcmlog: no valid ALOFT_MISSION.*its event 1 claims 11 \\+ 2147483647 bytes"
               episode --log ${PLOT_OUT}/two-gib.lcmlog)
aloft_plot_cli(fifo_scenario 2 "log.fifo: cannot read: is a FIFO" world ${PLOT_FIFO})
aloft_plot_cli(missing_csv 2 "none.csv" sweep ${PLOT_OUT}/none.csv)
aloft_plot_cli(tiny_picture 2 "--width: Value 10 not in range" world ${SCENARIOS}/default.yaml --width 10
               -o ${PLOT_OUT}/tiny.png)

# A real sweep from aloft-bench (2 × 2 configurations, 2 short worlds each) for the sweep pictures.
add_test(NAME aloft_plot_sweep_csv
  COMMAND aloft-bench --worlds 2 --duration 30 --sweep depth=1,2 --sweep n_obs=1,2 --quiet
          --csv ${PLOT_OUT}/cli-sweep.csv)
set_tests_properties(aloft_plot_sweep_csv PROPERTIES LABELS tool FIXTURES_SETUP plot_sweep_csv)
aloft_plot_cli(sweep_heat_map 0 "wrote .*cli-sweep.png" sweep ${PLOT_OUT}/cli-sweep.csv -o ${PLOT_OUT}/cli-sweep.png)
aloft_plot_cli(sweep_lines 0 "wrote .*cli-sweep-lines.svg"
               sweep ${PLOT_OUT}/cli-sweep.csv --lines-over n_obs -o ${PLOT_OUT}/cli-sweep-lines.svg)
aloft_plot_cli(sweep_bad_key 2 "--lines-over n_pfs: the sweep's keys are depth, n_obs"
               sweep ${PLOT_OUT}/cli-sweep.csv --lines-over n_pfs -o ${PLOT_OUT}/bad.png)
set_tests_properties(aloft_plot_sweep_heat_map aloft_plot_sweep_lines aloft_plot_sweep_bad_key
                     PROPERTIES FIXTURES_REQUIRED plot_sweep_csv)
