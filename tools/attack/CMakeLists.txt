# aloft-attack: a hostile publisher, for the attack tests and figures of docs/reliability.md.
add_executable(aloft-attack main.cpp attacks.cpp)
target_link_libraries(aloft-attack PRIVATE aloft aloft_bridge aloft_bus aloft_options aloft_cli)
set_target_properties(aloft-attack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/attack)

include(GoogleTest)
add_executable(aloft_attack_test attacks_test.cpp attacks.cpp)
target_link_libraries(aloft_attack_test PRIVATE aloft aloft_bridge aloft_options GTest::gtest_main)
target_compile_definitions(aloft_attack_test PRIVATE ALOFT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(aloft_attack_test PROPERTIES LABELS unit)
