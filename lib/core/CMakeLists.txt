# lib/core: Rng, and the file checks and YAML toolkit the two readers (world, config) share, and
# keyed_config, the key table both configurations (aloftd's, aloft-mavlink's) are read through.
aloft_add_part(core)
target_link_libraries(aloft_core PRIVATE yaml-cpp)
