# daemon/: aloftd and its LCM bridge. The bridge (aloft_bridge) converts between libaloft's types
# and the LCM messages, validating what arrives; aloft-sim links it too.
add_library(aloft_bridge STATIC)
file(GLOB ALOFT_BRIDGE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bridge/*.cpp)
target_sources(aloft_bridge PRIVATE ${ALOFT_BRIDGE_SOURCES})
target_include_directories(aloft_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_bridge PUBLIC aloft aloft_lcmtypes PRIVATE aloft_options)
