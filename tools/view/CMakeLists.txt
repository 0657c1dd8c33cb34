# aloft-view: the operator's live map (a page served over HTTP by cpp-httplib, fed from LCM or an
# lcm-logger file). aloft_view_core holds everything but main, which the tests share.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
find_package(nlohmann_json REQUIRED GLOBAL)
include(GNUInstallDirs)

add_library(aloft_view_core STATIC view_state.cpp log_replay.cpp hub.cpp)
target_include_directories(aloft_view_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(aloft_view_core PUBLIC aloft aloft_lcmtypes nlohmann_json::nlohmann_json
                                      PRIVATE aloft_lcm_codec aloft_options)

add_executable(aloft-view main.cpp)
target_link_libraries(aloft-view PRIVATE aloft_view_core aloft_bus aloft_options aloft_cli
                                 PkgConfig::HTTPLIB spdlog::spdlog Threads::Threads)
target_compile_definitions(aloft-view PRIVATE
  ALOFT_VIEW_SOURCE_WEB="${CMAKE_CURRENT_SOURCE_DIR}/web"
  ALOFT_VIEW_INSTALL_WEB="${CMAKE_INSTALL_FULL_DATADIR}/aloft/view")
set_target_properties(aloft-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/view)
install(TARGETS aloft-view RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY web/ DESTINATION ${CMAKE_INSTALL_DATADIR}/aloft/view)

include(GoogleTest)
add_executable(aloft_view_test view_state_test.cpp log_replay_test.cpp)
target_link_libraries(aloft_view_test PRIVATE aloft_view_core aloft_lcm_codec aloft_options
                                      GTest::gtest_main)
gtest_discover_tests(aloft_view_test PROPERTIES LABELS unit)
