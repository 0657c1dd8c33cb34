# A config with two mistakes, for load_config_file's located errors.
planner:
  n_obs: 0
simulated_dynamics:
  sd: yes   # the paper's "SD = yes" is spelt counted here
