// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/tuning.hpp"

namespace perch::fc {

FcParams params_x8() {
  FcParams p;
  p.frame = FrameClass::octa_quad_x;
  // Heavier, slower rotors (τ ≈ 50 ms) than ArduCopter's default tune.
  p.attitude.rat_rll = {0.09, 0.09, 0.004, 0, 0.5, 0, 20};
  p.attitude.rat_pit = {0.09, 0.09, 0.004, 0, 0.5, 0, 20};
  p.attitude.rat_yaw = {0.6, 0.06, 0.0, 0, 0.5, 2.5, 20};
  p.attitude.ang_rll_p = 4.5;
  p.attitude.ang_pit_p = 4.5;
  p.attitude.ang_yaw_p = 4.5;
  p.position.thr_hover = 0.35;
  // Position loops stiffer than ArduCopter's defaults (PSC_POSXY_P 1,
  // PSC_VELXY_P 2, _I 1): the X8's wind disturbance (rotor drag ≈ 0.8 N per
  // m/s of gust) is what limits precision, and its angle loop (ATC_ANG_P 4.5
  // on τ ≈ 50 ms motors, 10° roll step rise 0.35 s) leaves room for a
  // velocity loop of 4 rad/s with the integrator corner at 0.5 rad/s.
  // perch-hil-step-responses: 2 m step overshoot 1.5 % (4.3 % with 1.5/3/1.5),
  // settle 1.4 s; hover in the paper's wind rms 3.2 cm (4.6 cm).
  // paper-x8 (100 runs): landing error p95 5.3 → 4.3 cm.
  p.position.posxy_p = 2.0;
  p.position.velxy.kp = 4.0;
  p.position.velxy.ki = 2.0;
  return p;
}

FcParams params_qav210() {
  FcParams p;
  p.frame = FrameClass::quad_x;
  // High authority for its inertia: lower rate gains than the default.
  p.attitude.rat_rll = {0.05, 0.05, 0.0012, 0, 0.5, 0, 20};
  p.attitude.rat_pit = {0.055, 0.055, 0.0013, 0, 0.5, 0, 20};
  p.attitude.rat_yaw = {0.25, 0.025, 0.0, 0, 0.5, 2.5, 20};
  p.position.thr_hover = 0.35;
  // ArduCopter's default position loops (1, 2, 1) left this light quad
  // drifting in gusts: 2 m step settle 4.0 s, hover rms 8.1 cm in the
  // paper's wind. Its attitude loop carries the X8's 2, 4, 2: settle 1.4 s,
  // overshoot 2.3 %, hover rms 3.2 cm; paper-qav210-beam (50 runs) landing
  // error p95 6.3 → 3.0 cm.
  p.position.posxy_p = 2.0;
  p.position.velxy.kp = 4.0;
  p.position.velxy.ki = 2.0;
  return p;
}

}  // namespace perch::fc
