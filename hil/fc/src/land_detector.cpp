// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/land_detector.hpp"

#include "perch/fc/control_math.hpp"

namespace perch::fc {

bool LandDetector::update(bool lower, const Eigen::Vector3d& accel, const Eigen::Vector3d& rate,
                          double vel_down, double dt_s) {
  accel_f_ += (accel - accel_f_) * lowpass_alpha(p_.accel_filter_hz, dt_s);
  if (landed_) return true;
  const bool candidate = lower && accel_f_.norm() < p_.accel_max_mps2 &&
                         rate.norm() < p_.rate_max_radps && vel_down < p_.descent_max_mps;
  timer_s_ = candidate ? timer_s_ + dt_s : 0.0;
  maybe_ = timer_s_ >= p_.trigger_s / 5;
  if (timer_s_ >= p_.trigger_s) landed_ = true;
  return landed_;
}

void LandDetector::set_landed(bool landed) {
  landed_ = landed;
  maybe_ = landed;
  timer_s_ = 0;
}

}  // namespace perch::fc
