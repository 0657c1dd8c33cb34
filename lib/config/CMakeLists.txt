# lib/config: AloftConfig, its YAML parser and overrides, and the options it gives the parts.
aloft_add_part(config)
target_link_libraries(aloft_config PRIVATE yaml-cpp)
