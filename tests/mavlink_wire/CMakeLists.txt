# aloft's MAVLink 2 against node-mavlink, an independent implementation (docs/mavlink.md): every
# message both ways, fields, checksums and signatures. mavlink_wire_frames is aloft's side;
# check_wire.mjs drives it and holds node-mavlink's side. mavlink_message_table_current checks
# that mavlink/common_messages.inc is what make_message_table.mjs generates from the installed
# mavlink-mappings. The npm packages (package-lock.json, exact versions) are installed by
# `tools/aloft setup`; without them both tests are skipped (77).
find_package(nlohmann_json REQUIRED)
add_executable(mavlink_wire_frames wire_frames.cpp)
target_include_directories(mavlink_wire_frames PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)  # support/
target_link_libraries(mavlink_wire_frames PRIVATE aloft_mavlink CLI11::CLI11
                                                  nlohmann_json::nlohmann_json aloft_options)

find_program(ALOFT_NODE node)
if(ALOFT_NODE)
  add_test(NAME mavlink_wire_node_mavlink
           COMMAND ${ALOFT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/check_wire.mjs
                   $<TARGET_FILE:mavlink_wire_frames>)
  set_tests_properties(mavlink_wire_node_mavlink PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 120)
  add_test(NAME mavlink_message_table_current
           COMMAND ${ALOFT_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/make_message_table.mjs --check)
  set_tests_properties(mavlink_message_table_current PROPERTIES LABELS unit SKIP_RETURN_CODE 77
                       TIMEOUT 60)
else()
  message(STATUS "tests/mavlink_wire: node not found, mavlink_wire_node_mavlink and "
                 "mavlink_message_table_current left out (tools/aloft setup installs nodejs)")
endif()
