# Pad for beam location 2 (format: companion/config/README.md). Four 80 mm
# tag36h11 tags around the landing point M (pad frame: x along the beam =
# north, y across it, z into the surface), so they stay in view beside a
# landed QAV210 (the registration sees them) and fit on the 305 mm wide
# beam, and a 50 mm tag on M for the last 0.4 m of the descent: the corner
# tags span +-0.14 m, which leaves the camera's view below about 0.4 m
# (the descent then went on blind, drifting up to 4 cm; paper-qav210-beam
# rendered with this pad, 6 runs: worst 4.5 -> 2.2 cm). The landed vehicle
# covers it. Ids 20..24 belong to this location only.
name: beam-l2
family: tag36h11
tags:
  - {id: 20, side_m: 0.08, centre_m: [0.10, 0.10], yaw_deg: 0}
  - {id: 21, side_m: 0.08, centre_m: [0.10, -0.10], yaw_deg: 0}
  - {id: 22, side_m: 0.08, centre_m: [-0.10, -0.10], yaw_deg: 0}
  - {id: 23, side_m: 0.08, centre_m: [-0.10, 0.10], yaw_deg: 0}
  - {id: 24, side_m: 0.05, centre_m: [0.0, 0.0], yaw_deg: 0}
