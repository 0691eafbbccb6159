# One QAV210-class UAV deploys a sensor to three locations on a simply
# supported aluminium beam, 1.825 m span, 0.305 m wide, and returns home.
#
# Site frame (NED, metres): origin at the UAV's home on the ground. The beam
# runs north from its support at north 2.000 m to the one at 3.825 m, centred
# on east 0, top surface 3.0 m above the ground (down = -3.00), as in the
# HIL scenario hil/scenarios/paper-qav210-beam.yaml. The three
# pads are equally spaced along the span, at L/4, L/2 and 3L/4 from the first
# support: north 2.456, 2.913 and 3.369 m. The HIL world must place the beam
# and pads there (pad files: pads/beam-l*.yaml, pad x axis = north).
name: beam-one-uav
home_ned_m: [0.0, 0.0, 0.0]
search_height_m: 5.0          # above home: 2.0 m above the beam
approach_height_m: 1.0        # hover above the pad before aligning and landing
speeds: {transit_mps: 1.0, search_mps: 0.8, approach_mps: 0.25}
# GPS-grade navigation (1 m bias, 1-sigma per axis; the HIL world's
# conditions). The camera (fx 810 px, 640 x 480) sees 1.58 m east x 1.19 m
# north from 2 m, so a 10 cm tag is wholly in view within 0.74 m east and
# 0.55 m north of the camera less its half size. The expanding square runs
# its outermost ring on the +-3 m boundary and leaves no point farther than
# 0.6 lanes from its path (0.40 m with 0.7 m lanes): it finds a pad up to
# about 3.4 m north and 3.6 m east of where the vehicle believes it, missed
# with probability 0.1 % (beam seed 2 run 9's uav1 was 3.6 m off east; the
# +-2.5 m square with 1 m lanes, whose last ring was at +-2 m, missed it,
# and seed 2 run 13's uav2 passed 0.9 m from uav1's top tag). 80 m of path,
# 100 s at 0.8 m/s when the pad is at the far corner; found near the centre
# it takes seconds.
search:
  pattern: expanding_square   # around the approximate position
  half_width_m: 3.0
  lane_spacing_m: 0.7         # 0.6 lanes inside the footprint's 0.55 m, with margin
detections_to_confirm: 3
setpoint_period_s: 0.1
time_limits_s:
  preflight: 30
  arm: 15
  takeoff: 20
  transit: 30
  search: 130
  approach: 20
  align_yaw: 15
  land: 40
  return_home: 60
  link_hold: 5
tolerances: {waypoint_m: 0.2, altitude_m: 0.2, hover_m: 0.10, yaw_deg: 5, settle_s: 1.0}
failsafe:
  location_failed: next_location
  finish: return_home
  land_retries: 2
  target_lost_s: 1.0
  min_visible_height_m: 0.25  # the camera is too close to see the tags below this
  heartbeat_timeout_s: 3.0
  camera_timeout_s: 1.0
  battery_reserve_pct: 30
  ack_timeout_s: 1.5
  command_retries: 3
  disarm_wait_s: 3.0
locations:
  - {name: L1, pad: pads/beam-l1.yaml, approx_ned_m: [2.456, 0.0, -3.00], dwell_s: 30}
  - {name: L2, pad: pads/beam-l2.yaml, approx_ned_m: [2.913, 0.0, -3.00], dwell_s: 30}
  - {name: L3, pad: pads/beam-l3.yaml, approx_ned_m: [3.369, 0.0, -3.00], dwell_s: 30}
