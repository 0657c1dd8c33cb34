# Every .cpp of lib/planning belongs to libaloft.
file(GLOB ALOFT_PLANNING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_PLANNING_SOURCES})
