# A stock ArduCopter (--fc ardupilot) landing on L1 from a start where the pad
# is out of view: take off 1 m east of L1 (out of the camera's view from
# 1.2 m above the beam), search from an approximate position 0.9 m east of
# it, then the GUIDED hover over the pad must last until ArduCopter has had
# 2 s of LANDING_TARGETs (acquisition: auto, on for ArduPilot) before LAND.
# The approach is quick (0.6 m/s, settle 0.2 s), so that without the gate
# LAND would start 1.7 s after the first detection, before ArduCopter's 2 s
# (test-stock-ungated.yaml).
name: test-stock
home_ned_m: [2.456, 1.0, 0.0]
search_height_m: 4.2
approach_height_m: 0.8
speeds: {transit_mps: 1.0, search_mps: 0.4, approach_mps: 0.6}
search: {pattern: expanding_square, half_width_m: 0.8, lane_spacing_m: 0.3}
detections_to_confirm: 3
time_limits_s: {preflight: 10, arm: 10, takeoff: 20, transit: 20, search: 40, approach: 15,
                align_yaw: 15, land: 30, return_home: 60, link_hold: 5}
tolerances: {waypoint_m: 0.2, altitude_m: 0.2, hover_m: 0.10, yaw_deg: 5, settle_s: 0.2}
failsafe: {location_failed: next_location, finish: stay_landed, land_retries: 1,
           target_lost_s: 1.0, min_visible_height_m: 0.25, battery_reserve_pct: 30}
locations:
  - {name: L1, pad: ../../../../hil/missions/pads/beam-l1.yaml, approx_ned_m: [2.456, 0.9, -3.00], dwell_s: 1}
