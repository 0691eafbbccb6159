// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Airframe presets from the paper's two vehicles. Every number and its
// source or rationale is in hil/sim/README.md ("Presets").
//
// Rotor order and spin follow ArduCopter's motor tables, so a flight
// controller's mixer with the same frame type drives them directly:
//   QUAD X:   1 front-right CCW, 2 rear-left CCW, 3 front-left CW, 4 rear-right CW
//   OCTA-QUAD X (X8, coaxial): 1..4 top rotors, 5..8 bottom rotors on the
//             same arms (front-right, front-left, rear-left, rear-right) with
//             opposite spin to the rotor above.
#include "perch/sim/vehicle.hpp"

namespace perch::sim {

enum class FrameType { quad_x, octa_quad_x };

/// Arm angle from the nose (deg, clockwise) and spin of each rotor in order.
struct RotorLayoutEntry {
  double angle_deg;
  Spin spin;
  bool lower;  // bottom rotor of a coaxial pair
};
std::vector<RotorLayoutEntry> rotor_layout(FrameType t);

/// 3DR X8-class coaxial octocopter with camera and sensor payload.
Airframe preset_x8();
/// Lumenier QAV210-class quadcopter carrying the sensor (≈1.1 kg in total).
Airframe preset_qav210();

}  // namespace perch::sim
