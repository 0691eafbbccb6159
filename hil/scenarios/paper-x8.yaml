# The paper's precision-landing test (Zhou, Lynch, Zekkos, Sec. 5): the X8
# lands 25 times from about 5 m above the pad, outdoors, in a mean wind under
# 5.4 m/s with gusts to 6.7 m/s (taken here at those bounds), with the
# measured 49.3 ± 11.1 ms from shutter to flight controller.
name: paper-x8
description: X8, 25 landings from 5 m, paper wind and vision latency
vehicle: x8
runs: 25
seed: 1
wind:
  mean_mps: 5.4
  gust_mps: 6.7
  direction_deg: 270
camera:
  rate_hz: 30
  latency_ms: {mean: 49.3, std: 11.1}
  drop_rate: 0.0
pad:
  pos_ned_m: [0.0, 0.0, 0.0]
  yaw_deg: 0
start:
  pos_ned_m: [0.0, 0.0, -5.0]
  yaw_deg: 0
  scatter_m: 1.0
# Descent schedule (firmware PLND_*): the X8's error in this wind is made
# in the last metre, so descend at 0.6 m/s down to 1 m and reach the final
# 0.3 m/s at the pad instead of slowing from 2 m to 0.2 m/s: 2 s less of
# gusts near the ground, and a touchdown still soft enough not to kick the
# frame (0.5 m/s makes the first foot's friction impulse tip it downwind).
params:
  PLND_SLOW_ALT: 1.0
  PLND_FINAL_SPD: 0.3
