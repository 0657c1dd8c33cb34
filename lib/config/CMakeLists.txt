# lib/config: AloftConfig, its YAML parser and overrides (core's keyed_config reads the YAML), and
# the options it gives the parts.
aloft_add_part(config)
