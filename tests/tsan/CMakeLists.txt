# Proof that ThreadSanitizer still sees races in aloft's LCM handlers with tests/tsan.supp in force
# (`tools/aloft test --tsan` runs it): a program with a race on purpose in a handler, which must
# be reported. It fails if a suppression ever hides handler code again (race:liblcm.so.1 did).
add_executable(lcm_handler_race lcm_handler_race.cpp)
target_link_libraries(lcm_handler_race PRIVATE aloft_options PkgConfig::LCM Threads::Threads)
add_test(NAME tsan_sees_a_race_in_an_lcm_handler
  COMMAND lcm_handler_race "udpm://239.255.76.67:7799?ttl=0")
set_tests_properties(tsan_sees_a_race_in_an_lcm_handler PROPERTIES
  LABELS unit
  ENVIRONMENT "TSAN_OPTIONS=halt_on_error=0:exitcode=0:suppressions=${PROJECT_SOURCE_DIR}/tests/tsan.supp"
  PASS_REGULAR_EXPRESSION "WARNING: ThreadSanitizer: data race.*Counter::on_message")
