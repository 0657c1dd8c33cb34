# aloft-plot: pictures with Cairo (PNG, SVG, PDF). aloft_plot_core holds the drawing code, which
# aloft-plot and its tests share.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
add_library(aloft_plot_core STATIC canvas.cpp episode_picture.cpp problem_picture.cpp sweep_picture.cpp
                                   world_picture.cpp)
target_include_directories(aloft_plot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_plot_core PUBLIC aloft aloft_bench_core aloft_bridge PkgConfig::CAIRO
                                      PRIVATE aloft_options)

add_executable(aloft-plot main.cpp)
target_link_libraries(aloft-plot PRIVATE aloft_plot_core aloft_options CLI11::CLI11)
set_target_properties(aloft-plot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/plot)
install(TARGETS aloft-plot RUNTIME DESTINATION bin)

include(GoogleTest)
add_executable(aloft_plot_test world_picture_test.cpp sweep_picture_test.cpp
                               problem_picture_test.cpp episode_picture_test.cpp)
target_link_libraries(aloft_plot_test PRIVATE aloft_plot_core aloft_options GTest::gtest_main)
target_compile_definitions(aloft_plot_test PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           PLOT_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test-output)
gtest_discover_tests(aloft_plot_test PROPERTIES LABELS unit)

add_test(NAME aloft_plot_bad_format
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-plot>
          "-DARGS=world;${PROJECT_SOURCE_DIR}/config/scenarios/default.yaml;-o;x.gif"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=x.gif: the picture's format comes from its extension"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
add_test(NAME aloft_plot_missing_scenario
  COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:aloft-plot> "-DARGS=world;/nonexistent.yaml"
          -DEXPECTED_EXIT=2 "-DEXPECTED_STDERR=nonexistent.yaml: cannot open"
          -P ${PROJECT_SOURCE_DIR}/tools/expect_exit.cmake)
set_tests_properties(aloft_plot_bad_format aloft_plot_missing_scenario PROPERTIES LABELS tool)
