# harbour: a quay with warehouses, a crane exclusion zone and a patrol boat to follow.
# Exercises: every sensor key set away from its default, an obstacle the UAV may overfly but not
# see through (a container stack: no_fly false, blocks_sight true), a followed target (a danger
# with negative c_max: its cost is a reward near it), two observation targets (one slow, one on
# the quay road), block-style YAML throughout, a non-default seed and a shorter episode.
aloft_scenario: 1
name: harbour
seed: 20260713
duration_s: 240

world:
  min: [0, 0]
  max: [200, 200]

agent:
  start: [15, 185]
  speed: 7.5
  camera_range: 55
  camera_fov_deg: 75

costs:
  time_per_s: 0.25

sensor:
  rate_hz: 10
  p_max: 0.95
  alpha: 0.08
  epsilon: 0.02
  beta: 0.15
  gamma: 0.85

obstacles:
  # Warehouses along the quay.
  - polygon: [[20, 120], [60, 120], [60, 150], [20, 150]]
  - polygon: [[75, 120], [120, 120], [120, 140], [100, 140], [100, 155], [75, 155]]
  # Container stack: overflown, but nothing behind it is seen.
  - polygon: [[135, 125], [165, 125], [165, 145], [135, 145]]
    no_fly: false
    blocks_sight: true
  # Crane exclusion zone over the water's edge: no flight, open to the camera.
  - polygon: [[140, 90], [185, 90], [185, 110], [140, 110]]
    no_fly: true
    blocks_sight: false
  # Breakwater tower.
  - polygon: [[60, 30], [75, 25], [80, 40], [65, 45]]

finish_areas:
  - min: [5, 5]
    max: [25, 25]
    reward: 25
  - min: [170, 170]
    max: [195, 195]
    reward: 35

roads:
  nodes:
    gate: [0, 110]
    quay_west: [65, 110]
    quay_east: [130, 110]
    pier: [130, 60]
    office: [65, 180]
  links:
    - [gate, quay_west]
    - [quay_west, quay_east]
    - [quay_east, pier]
    - [quay_west, office]

agents:
  - id: patrol_boat
    kind: danger
    motion: free
    max_speed: 2.5
    c_max: -3          # followed: staying near it pays
    cost_radius: 45
    prior: {mean: [100, 60], sigma: 25}
    truth: {position: [110, 55], velocity: [-0.8, 0.2]}
  - id: guard
    kind: danger
    motion: road
    max_speed: 1.5
    c_max: 6
    cost_radius: 30
    prior: {mean: [65, 110], sigma: 10}
    truth: {position: [70, 110], velocity: [1.0, 0.0]}
  - id: trawler
    kind: target
    motion: free
    max_speed: 0.8
    accel_sigma: 0.2
    reward: 60
    classification_radius: 45
    lambda_max: 0.4
    prior: {mean: [40, 60], sigma: 12}
    truth: {position: [35, 65]}
  - id: truck
    kind: target
    motion: road
    reward: 40
    prior: {mean: [130, 80], sigma: 15}
    truth: {position: [130, 85], velocity: [0.0, -1.0]}
