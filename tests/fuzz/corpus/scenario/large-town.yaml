# large-town: a 1 km × 1 km river town on market day, 32 agents: the largest shipped world.
# What it is for: judging the planner at scale on a world it was NOT tuned on (issue 13, part 5),
# and the heaviest load the daemon is asked to carry (32 filters, the most road links). The
# planner's parameters were chosen on the 200 m shipped worlds and the random family; this file,
# large-port.yaml and large-industrial.yaml were written afterwards; only the compute-aware
# planner's floor (one particle, two points) saw four of their episodes, and the experiments that
# found one point per finish area flew all three (docs/results.md, "What was tried and dropped"). 32 agents: 18 dangers (two of them followed: negative c_max) and 14 observation
# targets; 16 on the roads, 16 free.
# Exercises: a street grid of 30 junctions split by a river (x 400–580) that only two bridges
# cross, so road agents on one bank stay there for a long time; dense old-town blocks (a
# cross-shaped church, U-, L- and T-shaped blocks) that block sight at every corner; a park with
# no buildings; restricted zones the camera sees into (a market-day event area, a school yard, the
# hospital's helipad, a substation); a stadium; many agents close together, so cost discs
# overlap; four exits at the world's edge; three finish areas (two far corners and the river
# landing); the start on the river, in the middle of it all.
aloft_scenario: 1
name: large-town
seed: 13003
duration_s: 720          # the farthest finish (≈ 600 m) takes ≈ 60 s at 10 m/s; the rest is for 14 targets
world: {min: [0, 0], max: [1000, 1000]}
agent: {start: [490, 480], speed: 10, camera_range: 70, camera_fov_deg: 90}
costs: {time_per_s: 0.1}

obstacles:
  # Old town, west bank (streets at x = 60, 220, 380 and y = 60, 260, 460, 660, 860).
  - {polygon: [[80, 80], [200, 80], [200, 150], [80, 150]]}                            # row houses
  - {polygon: [[80, 170], [200, 170], [200, 240], [80, 240]]}                          # row houses
  - {polygon: [[240, 80], [360, 80], [360, 240], [300, 240], [300, 140], [240, 140]]}  # L block
  - {polygon: [[125, 300], [155, 300], [155, 345], [180, 345], [180, 375], [155, 375], [155, 420],
               [125, 420], [125, 375], [100, 375], [100, 345], [125, 345]]}            # church
  - {polygon: [[240, 380], [360, 380], [360, 440], [240, 440]]}                        # town hall
  - {polygon: [[250, 280], [350, 280], [350, 350], [250, 350]], no_fly: true, blocks_sight: false}  # market event
  - {polygon: [[80, 480], [200, 480], [200, 640], [160, 640], [160, 520], [120, 520], [120, 640],
               [80, 640]]}                                                             # U courtyard
  - {polygon: [[240, 480], [360, 480], [360, 550], [240, 550]]}
  - {polygon: [[240, 580], [360, 580], [360, 640], [240, 640]]}
  - {polygon: [[240, 680], [360, 680], [360, 720], [320, 720], [320, 840], [280, 840], [280, 720],
               [240, 720]]}                                                            # T: old brewery
  # (x 60–220, y 660–860 is the park: no buildings.)
  # New town, east bank (streets at x = 600, 780, 940).
  - {polygon: [[620, 80], [760, 80], [760, 240], [620, 240]]}                          # shopping centre
  - {polygon: [[800, 80], [840, 80], [840, 110], [800, 110]]}                          # petrol station
  - {polygon: [[620, 280], [720, 280], [720, 330], [660, 330], [660, 440], [620, 440]]}  # L: school
  - {polygon: [[680, 350], [760, 350], [760, 440], [680, 440]], no_fly: true, blocks_sight: false}  # school yard
  - {polygon: [[800, 280], [920, 280], [920, 380], [800, 380]]}                        # hospital
  - {polygon: [[840, 400], [900, 400], [900, 445], [840, 445]], no_fly: true, blocks_sight: false}  # helipad
  - {polygon: [[620, 480], [680, 480], [680, 550], [620, 550]]}                        # tower block
  - {polygon: [[700, 580], [760, 580], [760, 640], [700, 640]]}                        # tower block
  - {polygon: [[620, 590], [670, 590], [670, 640], [620, 640]]}                        # tower block
  - {polygon: [[833, 495], [887, 495], [925, 533], [925, 587], [887, 625], [833, 625], [795, 587],
               [795, 533]]}                                                            # stadium
  - {polygon: [[620, 680], [760, 680], [760, 760], [620, 760]]}                        # offices
  - {polygon: [[620, 780], [700, 780], [700, 840], [620, 840]]}                        # offices
  - {polygon: [[800, 680], [860, 680], [860, 740], [800, 740]], no_fly: true, blocks_sight: false}  # substation
  - {polygon: [[875, 770], [895, 770], [905, 780], [905, 800], [895, 810], [875, 810], [865, 800],
               [865, 780]]}                                                            # water tower

finish_areas:
  - {min: [80, 900], max: [150, 970], reward: 100}     # allotments, north-west
  - {min: [860, 900], max: [940, 970], reward: 130}    # sports field, north-east
  - {min: [450, 10], max: [530, 50], reward: 70}       # river landing, south

roads:
  nodes:
    a1: [60, 60]
    b1: [220, 60]
    c1: [380, 60]
    d1: [600, 60]
    e1: [780, 60]
    f1: [940, 60]
    a2: [60, 260]
    b2: [220, 260]
    c2: [380, 260]
    d2: [600, 260]
    e2: [780, 260]
    f2: [940, 260]
    a3: [60, 460]
    b3: [220, 460]
    c3: [380, 460]
    d3: [600, 460]
    e3: [780, 460]
    f3: [940, 460]
    a4: [60, 660]
    b4: [220, 660]
    c4: [380, 660]
    d4: [600, 660]
    e4: [780, 660]
    f4: [940, 660]
    a5: [60, 860]
    b5: [220, 860]
    c5: [380, 860]
    d5: [600, 860]
    e5: [780, 860]
    f5: [940, 860]
    south_exit: [380, 0]
    east_exit: [1000, 460]
    west_exit: [0, 660]
    north_exit: [600, 1000]
  links: [[a1, b1], [b1, c1], [d1, e1], [e1, f1],
          [a2, b2], [b2, c2], [c2, d2], [d2, e2], [e2, f2],          # [c2, d2]: south bridge
          [a3, b3], [b3, c3], [d3, e3], [e3, f3],
          [a4, b4], [b4, c4], [c4, d4], [d4, e4], [e4, f4],          # [c4, d4]: north bridge
          [a5, b5], [b5, c5], [d5, e5], [e5, f5],
          [a1, a2], [a2, a3], [a3, a4], [a4, a5],
          [b1, b2], [b2, b3], [b4, b5],                              # b3–b4 is pedestrian
          [c1, c2], [c2, c3], [c3, c4], [c4, c5],
          [d1, d2], [d2, d3], [d3, d4], [d4, d5],
          [e1, e2], [e2, e3], [e3, e4], [e4, e5],
          [f1, f2], [f2, f3], [f3, f4], [f4, f5],
          [c1, south_exit], [f3, east_exit], [a4, west_exit], [d5, north_exit]]

agents:
  # Dangers on the roads (9).
  - {id: police_car_1, kind: danger, motion: road, max_speed: 8, c_max: 6, cost_radius: 45,
     prior: {mean: [220, 400], sigma: 30}, truth: {position: [220, 410], velocity: [0, 4]}}
  - {id: police_car_2, kind: danger, motion: road, max_speed: 8, c_max: 6, cost_radius: 45,
     prior: {mean: [780, 660], sigma: 30}, truth: {position: [770, 660], velocity: [-4, 0]}}
  - {id: police_car_3, kind: danger, motion: road, max_speed: 8, c_max: 6, cost_radius: 45,
     prior: {mean: [600, 260], sigma: 30}, truth: {position: [600, 250], velocity: [0, -4]}}
  - {id: traffic_warden, kind: danger, motion: road, max_speed: 1.5, c_max: 3, cost_radius: 30,
     prior: {mean: [380, 60], sigma: 15}, truth: {position: [370, 60], velocity: [-1, 0]}}
  - {id: security_van, kind: danger, motion: road, max_speed: 5, c_max: 5, cost_radius: 40,
     prior: {mean: [940, 260], sigma: 20}, truth: {position: [940, 270], velocity: [0, 2]}}
  - {id: patrol_moped, kind: danger, motion: road, max_speed: 6, c_max: 4, cost_radius: 35,
     prior: {mean: [60, 660], sigma: 25}, truth: {position: [60, 640], velocity: [0, -3]}}
  - {id: bus, kind: danger, motion: road, max_speed: 5, c_max: 3, cost_radius: 35,
     prior: {mean: [380, 460], sigma: 20}, truth: {position: [380, 470], velocity: [0, 3]}}
  - {id: taxi, kind: danger, motion: road, max_speed: 7, c_max: 3, cost_radius: 35,
     prior: {mean: [220, 860], sigma: 30}, truth: {position: [240, 860], velocity: [3, 0]}}
  - {id: road_works_crew, kind: danger, motion: road, max_speed: 0.5, accel_sigma: 0.1, c_max: 4,
     cost_radius: 40, prior: {mean: [600, 460], sigma: 10}, truth: {position: [600, 455]}}
  # Dangers off the roads (9), two of them followed (negative c_max: being near pays).
  - {id: counter_drone_west, kind: danger, motion: free, max_speed: 3, c_max: 8, cost_radius: 60,
     prior: {mean: [420, 360], sigma: 30}, truth: {position: [425, 350]}}
  - {id: counter_drone_east, kind: danger, motion: free, max_speed: 3, c_max: 8, cost_radius: 60,
     prior: {mean: [560, 800], sigma: 30}, truth: {position: [555, 810]}}
  - {id: river_police_boat, kind: danger, motion: free, max_speed: 4, accel_sigma: 0.8, c_max: 5,
     cost_radius: 50, prior: {mean: [490, 300], sigma: 40},
     truth: {position: [495, 290], velocity: [0, 1.5]}}
  - {id: stadium_security, kind: danger, motion: free, max_speed: 2, c_max: 5, cost_radius: 40,
     prior: {mean: [860, 640], sigma: 15}, truth: {position: [865, 642], velocity: [-0.5, 0]}}
  - {id: guard_dog, kind: danger, motion: free, max_speed: 4, accel_sigma: 1.0, c_max: 4,
     cost_radius: 30, prior: {mean: [140, 760], sigma: 25}, truth: {position: [150, 750]}}
  - {id: protest_crowd, kind: danger, motion: free, max_speed: 0.8, accel_sigma: 0.2, c_max: 3,
     cost_radius: 50, prior: {mean: [300, 365], sigma: 10}, truth: {position: [302, 365]}}
  - {id: medical_helicopter, kind: danger, motion: free, max_speed: 6, accel_sigma: 1.5,
     c_max: 10, cost_radius: 80, prior: {mean: [950, 420], sigma: 40},
     truth: {position: [955, 430], velocity: [0, 2]}}
  - {id: vip_escort, kind: danger, motion: free, max_speed: 1.5, c_max: -3, cost_radius: 40,
     prior: {mean: [500, 900], sigma: 20}, truth: {position: [510, 905], velocity: [0.5, 0]}}
  - {id: detective, kind: danger, motion: free, max_speed: 1.5, c_max: -2, cost_radius: 40,
     prior: {mean: [700, 565], sigma: 15}, truth: {position: [695, 565]}}
  # Observation targets on the roads (7).
  - {id: stolen_van, kind: target, motion: road, max_speed: 5, reward: 80,
     prior: {mean: [600, 860], sigma: 40}, truth: {position: [620, 860], velocity: [3, 0]}}
  - {id: delivery_scooter, kind: target, motion: road, max_speed: 6, reward: 40,
     prior: {mean: [780, 60], sigma: 25}, truth: {position: [780, 80], velocity: [0, 3]}}
  - {id: getaway_car, kind: target, motion: road, max_speed: 8, reward: 120, lambda_max: 0.7,
     prior: {mean: [220, 60], sigma: 50}, truth: {position: [200, 60], velocity: [-4, 0]}}
  - {id: ice_cream_truck, kind: target, motion: road, max_speed: 2, reward: 30,
     prior: {mean: [60, 360], sigma: 20}, truth: {position: [60, 370], velocity: [0, 1]}}
  - {id: suspect_motorbike, kind: target, motion: road, max_speed: 8, reward: 90,
     prior: {mean: [940, 660], sigma: 40}, truth: {position: [940, 680], velocity: [0, 5]}}
  - {id: rubbish_truck, kind: target, motion: road, max_speed: 2, reward: 30,
     prior: {mean: [380, 860], sigma: 20}, truth: {position: [380, 850], velocity: [0, -1]}}
  - {id: tour_coach, kind: target, motion: road, max_speed: 4, reward: 50,
     prior: {mean: [140, 460], sigma: 25}, truth: {position: [150, 460], velocity: [2, 0]}}
  # Observation targets off the roads (7).
  - {id: missing_child, kind: target, motion: free, max_speed: 1, reward: 100, lambda_max: 0.6,
     prior: {mean: [150, 800], sigma: 40}, truth: {position: [170, 790]}}
  - {id: graffiti_tagger, kind: target, motion: free, max_speed: 1.5, reward: 40,
     prior: {mean: [330, 470], sigma: 10}, truth: {position: [335, 469]}}
  - {id: barge, kind: target, motion: free, max_speed: 1.5, accel_sigma: 0.2, reward: 50,
     classification_radius: 60, prior: {mean: [490, 150], sigma: 20},
     truth: {position: [490, 160], velocity: [0, 1]}}
  - {id: street_vendor, kind: target, motion: free, max_speed: 0.5, accel_sigma: 0.2, reward: 30,
     prior: {mean: [235, 300], sigma: 10}, truth: {position: [234, 303]}}
  - {id: shoplifter, kind: target, motion: free, max_speed: 2, reward: 60,
     prior: {mean: [690, 250], sigma: 10}, truth: {position: [685, 251], velocity: [-1, 0]}}
  - {id: dog_walker, kind: target, motion: free, max_speed: 1.2, reward: 30,
     prior: {mean: [300, 950], sigma: 25}, truth: {position: [310, 945]}}
  - {id: drone_operator, kind: target, motion: free, max_speed: 1, reward: 110, lambda_max: 0.4,
     prior: {mean: [960, 900], sigma: 30}, truth: {position: [965, 910]}}
