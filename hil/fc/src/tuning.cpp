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
  // on τ ≈ 50 ms motors) leaves room for a velocity loop of ≈ 3 rad/s with
  // the integrator corner a decade lower. Step responses: perch-hil-step-responses.
  // In paper-x8 (100 runs) the horizontal error at 1 m height falls from
  // p95 9.4 cm to 5.5 cm.
  p.position.posxy_p = 1.5;
  p.position.velxy.kp = 3.0;
  p.position.velxy.ki = 1.5;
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
  return p;
}

}  // namespace perch::fc
