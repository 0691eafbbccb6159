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
speeds: {transit_mps: 1.0, search_mps: 0.4, approach_mps: 0.25}
# GPS-grade navigation (1 m bias, 1-sigma per axis; the HIL world's
# conditions): the pad lies farther than r from where the vehicle believes
# with probability exp(-r^2/2): 7 % beyond 2.3 m (the old +-1.5 m square plus
# the footprint; beam-two-uav seed 1 run 15 missed every location at 2.5 m),
# 0.4 % beyond 3.4 m, which the +-2.5 m square plus the footprint covers. The
# camera sees 2.3 m x 1.7 m at 2 m, so 1 m lanes still overlap; about 60 s
# at 0.4 m/s.
search:
  pattern: expanding_square   # around the approximate position
  half_width_m: 2.5
  lane_spacing_m: 1.0         # under the camera footprint at 2 m
detections_to_confirm: 3
setpoint_period_s: 0.1
time_limits_s:
  preflight: 30
  arm: 15
  takeoff: 20
  transit: 30
  search: 90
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
