# crossroads: a town grid where most agents drive.
# Exercises: a nine-node road grid with a diagonal and a dead end, two road dangers and a road
# target, one free danger, three finish areas, a faster UAV with a wide camera, a higher time
# cost, agents whose truth starts off the road (the simulator projects them) and priors left at
# the default sigma.
aloft_scenario: 1
name: crossroads
seed: 42
duration_s: 360
world: {min: [0, 0], max: [200, 200]}
agent: {start: [100, 5], speed: 10, camera_range: 70, camera_fov_deg: 120}
costs: {time_per_s: 0.3}

obstacles:
  # Four blocks between the streets.
  - {polygon: [[20, 20], [80, 20], [80, 80], [20, 80]]}
  - {polygon: [[120, 20], [180, 20], [180, 80], [120, 80]]}
  - {polygon: [[20, 120], [80, 120], [80, 180], [20, 180]]}
  - {polygon: [[120, 120], [180, 120], [150, 150], [180, 180], [120, 180]]}   # notched
  # A school yard in the north-east block's notch: no flight, the camera sees in.
  - {polygon: [[165, 140], [185, 140], [185, 160], [165, 160]], no_fly: true, blocks_sight: false}

finish_areas:
  - {min: [185, 185], max: [200, 200], reward: 40}
  - {min: [0, 185], max: [15, 200], reward: 20}
  - {min: [90, 185], max: [110, 200], reward: 15}

roads:
  nodes:
    sw: [10, 10]
    s: [100, 10]
    se: [190, 10]
    w: [10, 100]
    c: [100, 100]
    e: [190, 100]
    nw: [10, 190]
    n: [100, 190]
    ne: [190, 190]
    dead_end: [100, 150]
  links: [[sw, s], [s, se], [w, c], [c, e], [nw, n], [n, ne],
          [sw, w], [w, nw], [s, c], [se, e], [e, ne], [c, dead_end]]

agents:
  - {id: patrol_a, kind: danger, motion: road, c_max: 5, cost_radius: 40,
     prior: {mean: [100, 100]}, truth: {position: [104, 98], velocity: [2, 0]}}
  - {id: patrol_b, kind: danger, motion: road, max_speed: 4, c_max: 3, cost_radius: 50,
     prior: {mean: [10, 150]}, truth: {position: [12, 145], velocity: [0, -1.5]}}
  - {id: drone_hunter, kind: danger, motion: free, max_speed: 3, accel_sigma: 0.7, c_max: 8,
     cost_radius: 30, prior: {mean: [100, 60], sigma: 30}, truth: {position: [95, 55]}}
  - {id: van, kind: target, motion: road, max_speed: 3, reward: 70, classification_radius: 40,
     lambda_max: 0.6, prior: {mean: [190, 60], sigma: 20}, truth: {position: [190, 50]}}
