# ALOFT_FUZZ: the libFuzzer build (clang only; `tools/aloft fuzz` configures it in build-fuzz/).
# Everything compiled after this point — libaloft, the bridge's decoders, the lcm-gen types
# (headers, so compiled into whoever decodes), aloft_bus, aloft_mavlink and the targets in
# tests/fuzz/targets — carries libFuzzer's coverage and comparison hooks and ASan+UBSan; only the
# targets link the fuzzing engine (-fsanitize=fuzzer, in tests/fuzz). Instrumenting the harness alone showed
# libFuzzer 70 coverage points of the scenario loader instead of ~2 100, so it fuzzed blind.
if(ALOFT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ALOFT_FUZZ needs clang (CC=clang CXX=clang++): libFuzzer is clang's")
  endif()
  if(ALOFT_SANITIZE OR ALOFT_SANITIZE_THREAD)
    message(FATAL_ERROR "ALOFT_FUZZ brings ASan+UBSan itself; leave ALOFT_SANITIZE* off")
  endif()
  # Line tables are all a sanitizer's stack needs, and compile in about half the time of -g.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()
