# daemon/: aloftd and its LCM bridge. The bridge (aloft_bridge) converts between libaloft's types
# and the LCM messages, validating what arrives; aloft-sim links it too.
add_library(aloft_bridge STATIC)
file(GLOB ALOFT_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
target_sources(aloft_bridge PRIVATE ${ALOFT_BRIDGE_SOURCES})
target_include_directories(aloft_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_bridge PUBLIC aloft aloft_lcmtypes PRIVATE aloft_options)

# aloftd's own pieces (threads, clocks, health), linked by aloftd and tested in tests/unit.
add_library(aloftd_core STATIC)
file(GLOB ALOFTD_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
target_sources(aloftd_core PRIVATE ${ALOFTD_CORE_SOURCES})
target_include_directories(aloftd_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloftd_core PUBLIC aloft_bridge PRIVATE aloft_options)

# aloftd itself: the threads and the LCM runtime over the core above.
if(ALOFT_BUILD_TOOLS)
  add_executable(aloftd main.cpp daemon.cpp)
  target_link_libraries(aloftd PRIVATE aloftd_core aloft_options CLI11::CLI11 spdlog::spdlog
                                       PkgConfig::SYSTEMD Threads::Threads)
  set_target_properties(aloftd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/daemon)
  install(TARGETS aloftd RUNTIME DESTINATION bin)
endif()
