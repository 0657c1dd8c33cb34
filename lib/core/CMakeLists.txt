# lib/core: Rng, and the file checks and YAML toolkit the two readers (world, config) share.
aloft_add_part(core)
target_link_libraries(aloft_core PRIVATE yaml-cpp)
