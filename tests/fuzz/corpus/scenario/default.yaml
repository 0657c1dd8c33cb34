# default: the everyday test world, the model's example scenario made richer.
# Exercises: four buildings (one non-convex, one a triangle), a restricted no-fly zone the camera
# sees across (blocks_sight: false), a six-node road network with a branch, a road danger, a free
# danger that starts moving, one observation target and two finish areas of different reward.
# Sensor and cost parameters are left at the defaults of docs/model.md on purpose.
aloft_scenario: 1
name: default
seed: 1
duration_s: 300
world: {min: [0, 0], max: [200, 200]}
agent: {start: [10, 10], speed: 8.0, camera_range: 60, camera_fov_deg: 90}
costs: {time_per_s: 0.2}

obstacles:
  # Buildings: no flight, no sight.
  - {polygon: [[40, 40], [70, 40], [70, 65], [40, 65]]}
  - {polygon: [[110, 30], [150, 30], [150, 45], [125, 45], [125, 70], [110, 70]]}   # L-shaped
  - {polygon: [[40, 120], [65, 115], [70, 145], [45, 150]]}
  - {polygon: [[140, 120], [170, 130], [150, 155]]}
  # A restricted zone: no flight, but the camera sees across it.
  - {polygon: [[20, 160], [50, 160], [50, 185], [20, 185]], no_fly: true, blocks_sight: false}

finish_areas:
  - {min: [170, 170], max: [190, 190], reward: 30}
  - {min: [175, 5], max: [195, 25], reward: 20}

roads:
  nodes:
    west: [0, 95]
    mid: [90, 95]
    depot: [150, 95]
    east: [200, 95]
    north: [90, 200]
    yard: [175, 40]
  links: [[west, mid], [mid, depot], [depot, east], [mid, north], [depot, yard]]

agents:
  - {id: d1, kind: danger, motion: road, max_speed: 3, c_max: 5, cost_radius: 40,
     prior: {mean: [95, 100], sigma: 15}, truth: {position: [100, 95]}}
  - {id: d2, kind: danger, motion: free, max_speed: 2.5, accel_sigma: 0.4, c_max: 4,
     cost_radius: 35, prior: {mean: [120, 130], sigma: 20},
     truth: {position: [125, 135], velocity: [0.5, -0.3]}}
  - {id: t1, kind: target, motion: free, max_speed: 2, reward: 50, classification_radius: 50,
     lambda_max: 0.5, prior: {mean: [160, 70], sigma: 15}, truth: {position: [165, 75]}}
