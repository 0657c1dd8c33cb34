# The paper's fixed planner (Nyblom, §7, Table 1): every replan at exactly N_pg, d, N_obs, N_pfs,
# N_pps, every T_r tick answered, the calibrated counted model of deliberation. What
# tools/bench/reproduce-paper flies, so that docs/results.md's paper tables reproduce; the
# compute-aware planner users fly is config/default.yaml. Every key is documented in
# config/README.md; change one on a command line with `--set key=value`.

planner:            # problem generation and forward search (docs/model.md §5-7, §10)
  n_pg: 7           # N_pg, points generated per problem; integer 1-1000 (Table 1)
  depth: 1          # d, forward-search depth in actions; integer 1-20 (Table 1; Table 2 varies it)
  n_obs: 8          # N_obs, sampled observation sequences per action; integer 1-10000 (Table 1)
  replan_period_s: 2.0   # T_r, a new problem every T_r seconds; s, > 0, <= 3600 (Table 1)
  n_pfs: 5          # N_pfs, particles per agent in the forward search; integer 1-10000 (Table 1)
  n_pps: 5          # N_pps, particles per agent in point selection; integer 1-10000 (Table 1)
  tau_plan_s: 1.0   # tau_plan, the search's simulation step and classify duration; s, > 0, <= 3600 (§7)
  hill_climb_restarts: 10   # random restarts of point selection's hill climb; integer >= 1 (§5.1)
  diversity_penalty: 20.0   # P_div, penalty near already selected points; utility, 0 to 1e6 (§5.1)
  diversity_radius_m: 30.0  # r_div, reach of the diversity penalty; m, > 0, <= 1e5 (§5.1)
  prune_alpha: 1.1          # alpha_prune, a->c goes when l_ab + l_bc < alpha l_ac; 0 to 1e6 (§5.2)
  prune_rule: shorter_detours  # shorter_detours (also needs both legs shorter than l_ac) | literal (as printed); docs/model.md
  safety_margin_m: 2.0      # clearance of every planned path from no-fly obstacles; m, 0 to 1e5
  classify_duration_s: 1.0  # one classify(ot) action lasts this long (tau_plan); s, > 0, <= 3600 (§7)
  anticipate_deliberation: true  # aloft's: when the agent hovers through charged deliberation, the search expects it (docs/model.md); false: the paper's planner
  # The compute-aware planner (docs/model.md, "Compute-aware planning"): aloft's, not the paper's.
  compute_aware: false      # true: depth, n_obs, n_pfs are the floor the search grows from while it pays; n_pg the most points; plan reuse; T_r ticks may pass
  max_depth: 4              # deepening stops here; integer 1-20 (below depth: no deepening)
  max_n_obs: 8              # N_obs doubles up to this once the depth is at max_depth; integer 1-10000
  max_n_pfs: 20             # N_pfs doubles with N_obs up to this; integer 1-10000
  min_n_pg: 2               # the fewest points a replan selects when compute is dear; integer 1-1000
  deliberation_budget_s: 2.0  # the most one replan may think beyond its floor, in its time model (counted s, or the clock's); s, > 0, <= 3600
  hover_price_per_s: 0.2    # points a second of hovering deliberation costs beyond c_t and the danger rate there; 0 to 1e6
  flying_price_per_s: 0.02  # points a second of deliberation costs while the previous plan is flown; 0 to 1e6
  value_change_prior: 3.0   # expected change of a root gap (points) before one is measured: the median of d1 -> d2; 0 to 1e6
  replan_worth: 1.0         # the most one replan's thought is worth (points): selection spends <= half of it / price; > 0, <= 1e6
  max_skipped_replans: 3    # T_r ticks in a row that may pass without a replan when replans do not pay; integer 0-1000
  reuse_plan: true          # the plan being flown is a candidate of the next replan (its next node a problem node)
  one_point_per_finish_area: false  # the paper's selection: every point inside an area scores its R_fa; true: aloft's (docs/model.md)

filter:             # the particle filter of each external agent (the paper's §4)
  particles: 500    # N, particles per agent; integer 1-5000 (the paper's figure)
  resample_fraction: 0.5  # resample when ESS < fraction * N; 0 < f <= 1 (N/2 in §4)
  max_prior_redraws: 32   # redraws of a free prior draw outside the world or in a no-fly zone; integer >= 0
  regularise: true  # shrinkage kernel after resampling; false is the plain SIR filter of §4 (docs/model.md)

simulated_dynamics: # how deliberation time is charged in the bench (docs/model.md §9; the paper's SD)
  sd: counted       # off (deliberation is free) | counted (the paper's SD = yes) | measured (CPU time)
  # counted model: an operation costs a fixed part plus a part per particle it touches (all
  # agents); s, each 0 to 1000. This machine's costs (aloft-bench --fit-costs) x 1000 (utility) and
  # x 6000 (simulation), where the paper's Table 2 shape appears (docs/results.md, Calibration).
  utility_evaluation_cost_s: 1.149e-4   # per point-utility evaluation
  utility_particle_cost_s: 3.452e-6     # per particle of a point-utility evaluation
  simulation_step_cost_s: 1.152e-3      # per forward-search simulation step
  simulation_particle_cost_s: 2.788e-4  # per particle of a simulation step
  cost_scale: 1.0   # every unit cost above x this: the modelled computer's slowdown (0.01 = 100x faster); 0 to 1e6
  plan_while_flying: false  # false: hover while deliberating (the paper); true: keep flying the plan

execution:          # the executor (docs/model.md §8)
  arrival_tolerance_m: 1.0  # a waypoint is passed, a flight complete, within this distance; m, > 0, <= 1e5
  camera_directions: 36     # candidate camera headings, evenly spaced (§6.3); integer 1-3600
  continue_sequence: false  # true: go on with the plan's next action while a replan is asked for

daemon:             # aloftd's threads and I/O (docs/architecture.md)
  estimator_rate_hz: 10.0   # estimator thread's fixed rate, the sensor's 10 Hz; Hz, 0.1 to 1000
  executor_rate_hz: 20.0    # executor thread's fixed rate; Hz, 0.1 to 50
  planner_deadline_s: 0.5   # the anytime planner's budget per replanning; s, > 0, <= 2, keep well under T_r
  vehicle_stale_s: 0.5      # no vehicle state for this long: failsafe (hover); s, > 0, <= 3600
  plan_stale_s: 5.0         # no new plan for this long (2.5 T_r): failsafe; s, > 0, <= 3600
  hover_while_planning: false  # false: keep flying the last plan while planning; true: hover from snapshot to plan (the paper)
  lcm_url: ""       # LCM provider URL; empty: LCM's default (LCM_DEFAULT_URL or its built-in)
  channels:         # LCM channel names (docs/architecture.md); non-empty printable ASCII, no spaces
    mission: ALOFT_MISSION
    vehicle_state: ALOFT_VEHICLE_STATE
    detections: ALOFT_DETECTIONS
    classification: ALOFT_CLASSIFICATION
    command: ALOFT_COMMAND
    belief: ALOFT_BELIEF
    plan: ALOFT_PLAN
    status: ALOFT_STATUS
    score: ALOFT_SCORE
    mavlink_status: ALOFT_MAVLINK_STATUS  # aloft-mavlink's health (config/aloft-mavlink.yaml); aloftd neither sends nor reads it
