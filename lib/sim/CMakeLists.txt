# Every .cpp of lib/sim belongs to libaloft.
file(GLOB ALOFT_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
target_sources(aloft PRIVATE ${ALOFT_SIM_SOURCES})
