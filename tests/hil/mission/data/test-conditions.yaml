# Flight conditions of the fast HIL mission tests: the QAV210 of
# paper-qav210-beam.yaml in a lighter wind, with the camera at 15 Hz (half
# the frames to render; the failure paths do not depend on the frame rate).
name: test-conditions
description: QAV210, light wind, 15 Hz camera, for the mission tests
vehicle: qav210
seed: 2
wind:
  mean_mps: 1.0
  gust_mps: 1.0
  direction_deg: 300
camera:
  rate_hz: 15
  latency_ms: {mean: 49.3, std: 11.1}
pad:
  pos_ned_m: [0.0, 0.0, -3.0]
start:
  pos_ned_m: [0.0, 1.5, -8.0]
