# One GoogleTest binary per *_test.cpp, named after the file; tests sit beside their subject's name
# (belief_filter_test.cpp tests lib/belief/filter.*).
include(GoogleTest)
file(GLOB ALOFT_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS ALOFT_UNIT_TEST_SOURCES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # support/
  target_link_libraries(${name} PRIVATE aloft aloft_bridge aloftd_core aloftd_loops aloft_bus
                                        aloft_mavlink aloft_mavlink_link
                                        aloft_lcmtypes aloft_cli aloft_options GTest::gtest_main)
  # aloft-mavlink's pure parts (tools/mavlink).
  if(name MATCHES "^mavlink_bridge_")
    target_link_libraries(${name} PRIVATE aloft_mavlink_bridge)
  endif()
  target_compile_definitions(${name} PRIVATE
    ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ALOFT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
endforeach()

# aloft-sim's PX4 emulation (tools/sim/px4_emulation.*) is pure: its source is built into its test
# here, so that it is tested in every build, the sanitizers' (without the tools) included.
target_sources(sim_px4_emulation_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/sim/px4_emulation.cpp)
target_include_directories(sim_px4_emulation_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/sim
                                                          ${PROJECT_SOURCE_DIR}/mavlink)
# aloft-sim's step schedule (tools/sim/step_schedule.hpp) is header-only and pure too.
target_include_directories(sim_step_schedule_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/sim)
