# A short world for the `tools/aloft demo` ctests (tools/demo/CMakeLists.txt): a 40 s mission in
# 100 m × 100 m, one observation target near the start and one finish area, no obstacles. At
# --rate 20 an episode takes two seconds or so, and it ends off the 1 Hz score's beat (by the
# finish) or on it (at duration_s): either way the final ALOFT_SCORE comes after the last
# vehicle state, which the monitor's final line must wait for.
aloft_scenario: 1
name: demo-short
seed: 1
duration_s: 40
world: {min: [0, 0], max: [100, 100]}
agent: {start: [10, 10], speed: 8.0}
finish_areas:
  - {min: [60, 60], max: [80, 80], reward: 20}
agents:
  - {id: t1, kind: target, motion: free, prior: {mean: [40, 40], sigma: 10},
     truth: {position: [42, 38]}}
