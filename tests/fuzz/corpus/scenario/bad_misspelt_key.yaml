# A scenario with mistakes, for `aloft-sim --check` tests: a misspelt key, a sigma of zero.
aloft_scenario: 1
name: bad
world: {min: [0, 0], max: [200, 200]}
agent: {start: [10, 10]}
agents:
  - id: d1
    kind: danger
    cost_radus: 40
    motion: free
    prior: {mean: [50, 50], sigma: 0}
    truth: {position: [60, 60]}
