add_subdirectory(sim)
if(ALOFT_BUILD_BENCHMARKS)
  add_subdirectory(microbench)
endif()
