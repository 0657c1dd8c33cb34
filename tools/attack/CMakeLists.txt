# aloft-attack: a hostile publisher, for the attack tests and figures of docs/reliability.md.
add_executable(aloft-attack main.cpp attacks.cpp)
target_link_libraries(aloft-attack PRIVATE aloft aloft_bridge aloft_options aloft_cli)
set_target_properties(aloft-attack PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tools/attack)
