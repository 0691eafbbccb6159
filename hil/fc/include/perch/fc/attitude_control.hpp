// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Attitude and rate control (ArduCopter AC_AttitudeControl form).
//
// Angle loop: the attitude error is the rotation vector e of
// q_err = q_meas⁻¹ ⊗ q_target (body axes); each axis goes through the
// sqrt controller with its angle P and acceleration limit, plus the
// target's feed-forward body rate, limited to the maximum rates.
// Rate loop: one PID per body axis on the gyro (low-passed at
// INS_GYRO_FILTER), output the normalised roll/pitch/yaw demands of the
// mixer, with anti-windup from the mixer's limit flags.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/fc/control_math.hpp"
#include "perch/fc/mixer.hpp"

namespace perch::fc {

struct AttitudeParams {
  double ang_rll_p = 4.5, ang_pit_p = 4.5, ang_yaw_p = 4.5;  // ATC_ANG_*_P (1/s)
  double accel_r_max_radss = 19.2;                           // ATC_ACCEL_R_MAX 110000 cd/s²
  double accel_p_max_radss = 19.2;                           // ATC_ACCEL_P_MAX
  double accel_y_max_radss = 4.7;                            // ATC_ACCEL_Y_MAX 27000 cd/s²
  double rate_rp_max_rads = 3.5;                             // ≈200 °/s
  double rate_y_max_rads = 1.57;                             // 90 °/s
  PidGains rat_rll{0.135, 0.135, 0.0036, 0, 0.5, 0, 20};
  PidGains rat_pit{0.135, 0.135, 0.0036, 0, 0.5, 0, 20};
  PidGains rat_yaw{0.18, 0.018, 0.0, 0, 0.5, 2.5, 20};
  double gyro_filter_hz = 20;  // INS_GYRO_FILTER
};

struct RateDemand {
  double roll = 0, pitch = 0, yaw = 0;  // mixer units, [−1, 1]
};

class AttitudeControl {
 public:
  explicit AttitudeControl(const AttitudeParams& p);

  /// Angle loop: body-rate target for the attitude target plus a
  /// feed-forward body rate (rad/s).
  Eigen::Vector3d rate_target(const Eigen::Quaterniond& q_ned_body,
                              const Eigen::Quaterniond& q_target,
                              const Eigen::Vector3d& ff_rate_body_radps, double dt_s) const;
  /// Rate loop on the (unfiltered) gyro; filters it internally.
  RateDemand rate_control(const Eigen::Vector3d& rate_target_body_radps,
                          const Eigen::Vector3d& gyro_body_radps, const MixerLimits& last_limits,
                          double dt_s);
  /// Clears integrators (on the ground, at spool-up).
  void reset();
  const Eigen::Vector3d& filtered_gyro_radps() const { return gyro_f_; }
  const AttitudeParams& params() const { return p_; }
  AttitudeParams& params() { return p_; }

 private:
  AttitudeParams p_;
  Pid roll_, pitch_, yaw_;
  Eigen::Vector3d gyro_f_ = Eigen::Vector3d::Zero();
};

/// Attitude for a thrust direction that produces `accel_ned_mps2` (kinematic,
/// gravity excluded) at heading `yaw_rad`, limited to `lean_max_rad`.
Eigen::Quaterniond attitude_for_accel(const Eigen::Vector2d& accel_ne_mps2, double yaw_rad,
                                      double lean_max_rad);

}  // namespace perch::fc
