add_subdirectory(sim)
add_subdirectory(bench)
add_subdirectory(demo)
add_subdirectory(plot)
if(ALOFT_BUILD_BENCHMARKS)
  add_subdirectory(microbench)
endif()
# aloft-pathbench: the path planner against OMPL's PRM; built only where libompl-dev is installed.
add_subdirectory(pathbench)
