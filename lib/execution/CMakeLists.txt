# Every .cpp of lib/execution belongs to libaloft.
file(GLOB ALOFT_EXECUTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_EXECUTION_SOURCES})
