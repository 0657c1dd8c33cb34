# aloft-monitor: the live progress line of `tools/aloft demo`.
add_executable(aloft-monitor monitor.cpp)
target_link_libraries(aloft-monitor PRIVATE aloft_lcmtypes aloft_options CLI11::CLI11)
set_target_properties(aloft-monitor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/demo)
install(TARGETS aloft-monitor RUNTIME DESTINATION bin)
