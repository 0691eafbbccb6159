# Pad for beam location 1 (format: companion/config/README.md). Four 80 mm
# tag36h11 tags around the landing point M (pad frame: x along the beam =
# north, y across it, z into the surface), so they stay in view beside a
# landed QAV210 (the registration sees them) and fit on the 305 mm wide
# beam, and a 50 mm tag for the last 0.4 m of the descent (the corner tags
# span +-0.14 m and leave the camera's view below about 0.4 m). The 50 mm
# tag sits 30 mm ahead of M along x, under the QAV210's camera (30 mm
# forward of its CG) when the vehicle lands aligned with the pad, so that it
# stays in view as long as the vehicle is within a few cm of M: on M it left
# the view up to 0.33 m above the pad, and the rest of the descent went on
# blind (hil/MISSIONS.md). The landed vehicle covers it. Ids 10..14 belong to this location only.
name: beam-l1
family: tag36h11
tags:
  - {id: 10, side_m: 0.08, centre_m: [0.10, 0.10], yaw_deg: 0}
  - {id: 11, side_m: 0.08, centre_m: [0.10, -0.10], yaw_deg: 0}
  - {id: 12, side_m: 0.08, centre_m: [-0.10, -0.10], yaw_deg: 0}
  - {id: 13, side_m: 0.08, centre_m: [-0.10, 0.10], yaw_deg: 0}
  - {id: 14, side_m: 0.05, centre_m: [0.03, 0.0], yaw_deg: 0}
