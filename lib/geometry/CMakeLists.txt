# Every .cpp of lib/geometry belongs to libaloft.
file(GLOB ALOFT_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_GEOMETRY_SOURCES})
