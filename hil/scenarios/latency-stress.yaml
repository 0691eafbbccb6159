# Three times the paper's vision latency, with a large jitter: the test of
# fusing each observation at its own capture time.
name: latency-stress
description: X8, paper wind, 150 ± 50 ms vision latency
vehicle: x8
runs: 25
seed: 5
wind: {mean_mps: 5.4, gust_mps: 6.7, direction_deg: 270}
camera:
  latency_ms: {mean: 150.0, std: 50.0}
pad: {pos_ned_m: [0.0, 0.0, 0.0], yaw_deg: 0}
start: {pos_ned_m: [0.0, 0.0, -5.0], yaw_deg: 0, scatter_m: 1.0}
# The X8's descent schedule, as in paper-x8 (reasons there).
params:
  PLND_SLOW_ALT: 1.0
