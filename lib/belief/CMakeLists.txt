# Every .cpp of lib/belief belongs to libaloft.
file(GLOB ALOFT_BELIEF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_BELIEF_SOURCES})
