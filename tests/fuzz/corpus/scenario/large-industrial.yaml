# large-industrial: a 1 km × 1 km industrial park at night, 16 agents.
# What it is for: judging the planner at scale on a world it was NOT tuned on (issue 13, part 5).
# The planner's parameters were chosen on the 200 m shipped worlds and the random family; this
# file, large-port.yaml and large-town.yaml were written afterwards; only the compute-aware
# planner's floor (one particle, two points) saw four of their episodes, and the experiments that
# found one point per finish area flew all three (docs/results.md, "What was tried and dropped"). 16 agents: 9 dangers (one followed: an inspector to shadow) and 7 observation
# targets; 8 on the roads, 8 free.
# Exercises: a ring road with a cross and two service lanes (22 nodes) with a dead-end dock, big halls that block
# sight for a long way, U- and L-shaped buildings whose yards hold targets, a chemical plant and
# a substation as no-fly zones the camera sees into, rail wagons the UAV may overfly but not see
# through, two cooling towers, counter-drone dangers with a wide cost radius, a gate guard beside
# the start, three finish areas in three corners, a fast UAV with a wide camera and a higher time
# cost than the port's.
aloft_scenario: 1
name: large-industrial
seed: 13002
duration_s: 600          # a corner-to-corner finish (≈ 1.3 km with detours) takes ≈ 110 s at 12 m/s
world: {min: [0, 0], max: [1000, 1000]}
agent: {start: [500, 40], speed: 12, camera_range: 80, camera_fov_deg: 100}
costs: {time_per_s: 0.15}

obstacles:
  # South-west quarter (ring x 100–500, y 100–500; service lane x = 300).
  - {polygon: [[130, 130], [270, 130], [270, 300], [130, 300]]}                       # factory A
  - {polygon: [[130, 330], [270, 330], [270, 470], [230, 470], [230, 370], [170, 370],
               [170, 470], [130, 470]]}                                                # U: loading yard
  - {polygon: [[330, 130], [470, 130], [470, 260], [400, 260], [400, 200], [330, 200]]}  # L: plant C
  - {polygon: [[380, 330], [440, 330], [440, 420], [380, 420]]}                        # office tower
  # South-east quarter (service lane x = 700).
  - {polygon: [[530, 130], [670, 130], [670, 260], [530, 260]], no_fly: true, blocks_sight: false}  # chemical plant
  - {polygon: [[588, 370], [612, 370], [630, 388], [630, 412], [612, 430], [588, 430],
               [570, 412], [570, 388]]}                                                # distillation column
  - {polygon: [[730, 130], [870, 130], [870, 230], [730, 230]]}                        # warehouse D
  - {polygon: [[730, 270], [870, 270], [870, 470], [800, 470], [800, 340], [730, 340]]}  # L: warehouse E
  # North-west quarter: a logistics hall and a rail yard.
  - {polygon: [[140, 560], [460, 560], [460, 700], [140, 700]]}                        # logistics hall
  - {polygon: [[140, 740], [460, 740], [460, 770], [140, 770]], no_fly: false, blocks_sight: true}  # wagons
  - {polygon: [[140, 800], [460, 800], [460, 830], [140, 830]], no_fly: false, blocks_sight: true}  # wagons
  # North-east quarter: the power station.
  - {polygon: [[560, 560], [680, 560], [680, 680], [560, 680]]}                        # turbine hall
  - {polygon: [[744, 580], [776, 580], [800, 604], [800, 636], [776, 660], [744, 660],
               [720, 636], [720, 604]]}                                                # cooling tower
  - {polygon: [[744, 720], [776, 720], [800, 744], [800, 776], [776, 800], [744, 800],
               [720, 776], [720, 744]]}                                                # cooling tower
  - {polygon: [[560, 720], [680, 720], [680, 860], [560, 860]], no_fly: true, blocks_sight: false}  # substation
  - {polygon: [[830, 830], [860, 830], [860, 860], [830, 860]]}                        # chimney
  # Outside the ring: a pumping station on the canal (west) and a storage shed (east).
  - {polygon: [[20, 300], [70, 300], [70, 400], [20, 400]]}
  - {polygon: [[930, 420], [985, 420], [985, 520], [930, 520]]}

finish_areas:
  - {min: [20, 20], max: [80, 80], reward: 100}        # south-west car park
  - {min: [920, 920], max: [980, 980], reward: 140}    # north-east helipad, past the power station
  - {min: [20, 920], max: [80, 980], reward: 90}       # north-west field

roads:
  nodes:
    sw: [100, 100]
    s_lane: [300, 100]
    s: [500, 100]
    s_lane_e: [700, 100]
    se: [900, 100]
    e: [900, 500]
    ne: [900, 900]
    n: [500, 900]
    nw: [100, 900]
    w: [100, 500]
    c: [500, 500]
    w_lane: [300, 500]
    e_lane: [700, 500]
    exit_south: [500, 0]
    dock_w: [100, 720]
    dock_mid: [480, 720]
    dock_e: [700, 700]
    east_spur: [1000, 300]
    canal_bridge: [0, 700]
    yard_gate: [200, 500]
    yard_w: [200, 420]
    stores: [900, 1000]
  links: [[sw, s_lane], [s_lane, s], [s, s_lane_e], [s_lane_e, se], [se, e], [e, ne], [ne, n],
          [n, nw], [nw, dock_w], [dock_w, w], [w, sw],
          [s, c], [w, yard_gate], [yard_gate, w_lane], [w_lane, c], [c, e_lane], [e_lane, e], [c, n],
          [s_lane, w_lane], [s_lane_e, e_lane], [s, exit_south],
          [dock_w, dock_mid], [dock_mid, n], [e_lane, dock_e],
          [se, east_spur], [w, canal_bridge], [yard_gate, yard_w], [ne, stores]]

agents:
  # Dangers: security on the roads, a dog and counter-drone sites off them.
  - {id: security_car_1, kind: danger, motion: road, max_speed: 6, c_max: 6, cost_radius: 45,
     prior: {mean: [500, 300], sigma: 25}, truth: {position: [500, 310], velocity: [0, 3]}}
  - {id: security_car_2, kind: danger, motion: road, max_speed: 6, c_max: 6, cost_radius: 45,
     prior: {mean: [900, 700], sigma: 25}, truth: {position: [900, 690], velocity: [0, -3]}}
  - {id: forklift_patrol, kind: danger, motion: road, max_speed: 2, c_max: 3, cost_radius: 30,
     prior: {mean: [300, 300], sigma: 15}, truth: {position: [300, 290], velocity: [0, -1]}}
  - {id: gate_guard, kind: danger, motion: road, max_speed: 1, c_max: 5, cost_radius: 40,
     prior: {mean: [500, 100], sigma: 10}, truth: {position: [505, 100]}}
  - {id: patrol_van, kind: danger, motion: road, max_speed: 5, c_max: 5, cost_radius: 40,
     prior: {mean: [100, 700], sigma: 30}, truth: {position: [100, 720], velocity: [0, 2]}}
  - {id: guard_dog, kind: danger, motion: free, max_speed: 4, accel_sigma: 1.0, c_max: 4,
     cost_radius: 30, prior: {mean: [300, 720], sigma: 20}, truth: {position: [310, 722]}}
  - {id: counter_drone_west, kind: danger, motion: free, max_speed: 3, c_max: 8, cost_radius: 60,
     prior: {mean: [210, 515], sigma: 30}, truth: {position: [200, 520], velocity: [0.5, 0]}}
  - {id: counter_drone_east, kind: danger, motion: free, max_speed: 3, c_max: 8, cost_radius: 60,
     prior: {mean: [800, 520], sigma: 30}, truth: {position: [815, 525], velocity: [-0.5, 0.2]}}
  - {id: inspector, kind: danger, motion: free, max_speed: 1.5, c_max: -3,   # followed: near pays
     cost_radius: 40, prior: {mean: [620, 450], sigma: 20}, truth: {position: [625, 455]}}
  # Observation targets.
  - {id: delivery_truck, kind: target, motion: road, max_speed: 4, reward: 60,
     prior: {mean: [700, 300], sigma: 30}, truth: {position: [700, 280], velocity: [0, -2]}}
  - {id: tanker, kind: target, motion: road, max_speed: 3, reward: 70, classification_radius: 45,
     prior: {mean: [900, 300], sigma: 20}, truth: {position: [900, 300]}}
  - {id: stolen_car, kind: target, motion: road, max_speed: 5, reward: 90, lambda_max: 0.6,
     prior: {mean: [300, 900], sigma: 40}, truth: {position: [320, 900], velocity: [2, 0]}}
  - {id: worker_group, kind: target, motion: free, max_speed: 1, reward: 40,
     prior: {mean: [410, 470], sigma: 15}, truth: {position: [405, 468]}}
  - {id: intruder, kind: target, motion: free, max_speed: 2, reward: 80, lambda_max: 0.4,
     prior: {mean: [800, 950], sigma: 30}, truth: {position: [780, 940], velocity: [-0.5, 0]}}
  - {id: crate_loader, kind: target, motion: free, max_speed: 1.5, reward: 50,
     classification_radius: 40, prior: {mean: [200, 420], sigma: 12}, truth: {position: [200, 415]}}
  - {id: rail_inspector, kind: target, motion: free, max_speed: 1, accel_sigma: 0.3, reward: 45,
     prior: {mean: [300, 785], sigma: 10}, truth: {position: [310, 785]}}
