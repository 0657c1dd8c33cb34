# Every .cpp of lib/world belongs to libaloft.
file(GLOB ALOFT_WORLD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_WORLD_SOURCES})
