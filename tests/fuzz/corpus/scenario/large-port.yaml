# large-port: a 1 km × 1 km container port seen from a drone launched off a patrol vessel.
# What it is for: judging the planner at scale on a world it was NOT tuned on (issue 13, part 5).
# The shipped 200 m worlds and the random family are what the planner's parameters were chosen
# on; this file, large-industrial.yaml and large-town.yaml were written afterwards and are only
# flown, except four episodes that the compute-aware planner's floor saw, and the experiments that
# found one point per finish area, which flew all three (docs/results.md, "What was tried and
# dropped"). It is the smallest of the three: 8 agents (5 dangers, one of them
# a tug to be followed, and 3 observation targets; 4 free, 4 on the roads).
# Exercises: distances five times the paper's (the start is ≥ 800 m from every finish area), water
# in the south where boats move freely, piers and a quay road on which the road agents drive,
# moored ships and warehouses (buildings), crane exclusion zones and a naval berth (no flight,
# seen across), a container yard the UAV may overfly but not see through, three finish areas of
# different reward on three sides, a faster UAV with a longer camera.
aloft_scenario: 1
name: large-port
seed: 13001
duration_s: 600          # the longest finish (≈ 900 m) takes ≈ 90 s at 10 m/s; the rest is for targets
world: {min: [0, 0], max: [1000, 1000]}
agent: {start: [480, 60], speed: 10, camera_range: 80, camera_fov_deg: 90}
costs: {time_per_s: 0.1}

obstacles:
  # Warehouses north of the quay road (y = 320); the avenue (x = 500) runs between W2 and W3.
  - {polygon: [[60, 340], [240, 340], [240, 430], [60, 430]]}
  - {polygon: [[350, 340], [470, 340], [470, 420], [350, 420]]}
  - {polygon: [[530, 340], [620, 340], [620, 420], [530, 420]]}
  - {polygon: [[720, 340], [920, 340], [920, 460], [820, 460], [820, 420], [720, 420]]}   # L
  # Container yard: stacks the UAV may overfly, but nothing behind them is seen.
  - {polygon: [[370, 460], [470, 460], [470, 500], [370, 500]], no_fly: false, blocks_sight: true}
  - {polygon: [[530, 460], [630, 460], [630, 500], [530, 500]], no_fly: false, blocks_sight: true}
  - {polygon: [[370, 520], [470, 520], [470, 560], [370, 560]], no_fly: false, blocks_sight: true}
  - {polygon: [[530, 520], [630, 520], [630, 560], [530, 560]], no_fly: false, blocks_sight: true}
  # Ship-to-shore cranes over the quay edge (y = 300) and beside pier B: no flight, open to sight.
  - {polygon: [[400, 270], [470, 270], [470, 310], [400, 310]], no_fly: true, blocks_sight: false}
  - {polygon: [[540, 270], [610, 270], [610, 310], [540, 310]], no_fly: true, blocks_sight: false}
  - {polygon: [[680, 190], [710, 190], [710, 280], [680, 280]], no_fly: true, blocks_sight: false}
  # Moored ships: a container ship west of pier B, a cruise ship west of pier A.
  - {polygon: [[570, 150], [630, 150], [630, 255], [600, 262], [570, 255]]}
  - {polygon: [[250, 130], [300, 130], [300, 280], [275, 290], [250, 280]]}
  # Naval berth in the south-west water: restricted, seen across.
  - {polygon: [[40, 60], [200, 60], [200, 200], [40, 200]], no_fly: true, blocks_sight: false}
  # Lighthouse at the breakwater's end.
  - {polygon: [[895, 140], [905, 140], [912, 147], [912, 157], [905, 164], [895, 164], [888, 157], [888, 147]]}
  # Fuel tank farm east of the tank road (x = 700): four round tanks.
  - {polygon: [[768, 630], [792, 630], [810, 648], [810, 672], [792, 690], [768, 690], [750, 672], [750, 648]]}
  - {polygon: [[848, 630], [872, 630], [890, 648], [890, 672], [872, 690], [848, 690], [830, 672], [830, 648]]}
  - {polygon: [[768, 710], [792, 710], [810, 728], [810, 752], [792, 770], [768, 770], [750, 752], [750, 728]]}
  - {polygon: [[848, 710], [872, 710], [890, 728], [890, 752], [872, 770], [848, 770], [830, 752], [830, 728]]}
  # Port authority (north-west) and customs at the gate.
  - {polygon: [[100, 760], [210, 760], [210, 860], [100, 860]]}
  - {polygon: [[540, 820], [620, 820], [620, 880], [540, 880]]}

finish_areas:
  - {min: [140, 880], max: [200, 940], reward: 120}    # port authority's helipad
  - {min: [930, 40], max: [980, 90], reward: 150}      # breakwater landing, past the patrol boats
  - {min: [380, 900], max: [450, 960], reward: 80}     # gate car park

roads:
  nodes:
    gate: [500, 1000]
    north_jn: [500, 800]
    yard_jn: [500, 600]
    quay_mid: [500, 320]
    quay_west: [40, 320]
    pier_a_root: [320, 320]
    pier_a_tip: [320, 140]
    pier_b_root: [660, 320]
    pier_b_tip: [660, 170]
    quay_east: [960, 320]
    west_jn: [250, 600]
    office: [250, 800]
    tank_jn: [700, 600]
    tank_north: [700, 800]
    east_gate: [1000, 600]
  links: [[gate, north_jn], [north_jn, yard_jn], [yard_jn, quay_mid],
          [quay_west, pier_a_root], [pier_a_root, quay_mid], [quay_mid, pier_b_root],
          [pier_b_root, quay_east], [pier_a_root, pier_a_tip], [pier_b_root, pier_b_tip],
          [yard_jn, west_jn], [west_jn, office], [office, north_jn],
          [yard_jn, tank_jn], [tank_jn, tank_north], [tank_north, north_jn], [tank_jn, east_gate]]

agents:
  - {id: patrol_boat_west, kind: danger, motion: free, max_speed: 4, accel_sigma: 0.8, c_max: 5,
     cost_radius: 50, prior: {mean: [250, 70], sigma: 40},
     truth: {position: [230, 85], velocity: [1.0, 0.5]}}
  - {id: patrol_boat_east, kind: danger, motion: free, max_speed: 4, accel_sigma: 0.8, c_max: 5,
     cost_radius: 50, prior: {mean: [760, 110], sigma: 40},      # guards the breakwater approach
     truth: {position: [770, 100], velocity: [-0.5, 0.3]}}
  - {id: pilot_tug, kind: danger, motion: free, max_speed: 3, c_max: -2,   # followed: near it pays
     cost_radius: 50, prior: {mean: [480, 200], sigma: 25}, truth: {position: [470, 190]}}
  - {id: harbour_police, kind: danger, motion: road, max_speed: 6, c_max: 6, cost_radius: 45,
     prior: {mean: [500, 700], sigma: 20}, truth: {position: [500, 690], velocity: [0, -3]}}
  - {id: quay_guard, kind: danger, motion: road, max_speed: 1.5, c_max: 4, cost_radius: 35,
     prior: {mean: [640, 320], sigma: 15}, truth: {position: [600, 320], velocity: [1, 0]}}
  - {id: suspect_truck, kind: target, motion: road, max_speed: 5, reward: 80,
     classification_radius: 50, lambda_max: 0.5, prior: {mean: [700, 700], sigma: 30},
     truth: {position: [700, 720], velocity: [0, 2]}}
  - {id: smuggler_skiff, kind: target, motion: free, max_speed: 2, reward: 70,
     prior: {mean: [150, 250], sigma: 30}, truth: {position: [160, 240], velocity: [0.5, 0]}}
  - {id: straddle_carrier, kind: target, motion: road, max_speed: 2, reward: 50,
     classification_radius: 40, prior: {mean: [320, 200], sigma: 20},
     truth: {position: [320, 210], velocity: [0, 1]}}
