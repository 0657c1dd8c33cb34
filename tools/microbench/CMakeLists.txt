# aloft-microbench (Google Benchmark): one bm_<part>.cpp per part of libaloft, globbed, so a part
# adds its benchmarks by adding a file. bench_worlds.* holds the shared random-world fixtures.
file(GLOB ALOFT_MICROBENCH_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/bm_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(aloft-microbench main.cpp ${ALOFT_MICROBENCH_SOURCES})
target_link_libraries(aloft-microbench PRIVATE aloft aloft_bus aloft_mavlink aloft_options aloft_cli
                                               benchmark::benchmark)
target_include_directories(aloft-microbench PRIVATE ${PROJECT_SOURCE_DIR}/tools/common)
set_target_properties(aloft-microbench PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/microbench)
# bm_scale.cpp also replans the shipped config/scenarios/large-*.yaml.
target_compile_definitions(aloft-microbench PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
