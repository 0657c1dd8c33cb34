# Every .cpp of lib/config belongs to libaloft.
file(GLOB ALOFT_CONFIG_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_CONFIG_SOURCES})
