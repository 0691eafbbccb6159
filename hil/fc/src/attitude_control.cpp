// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/attitude_control.hpp"

#include <cmath>

namespace perch::fc {

AttitudeControl::AttitudeControl(const AttitudeParams& p)
    : p_(p), roll_(p.rat_rll), pitch_(p.rat_pit), yaw_(p.rat_yaw) {}

Eigen::Vector3d AttitudeControl::rate_target(const Eigen::Quaterniond& q_ned_body,
                                             const Eigen::Quaterniond& q_target,
                                             const Eigen::Vector3d& ff_rate_body_radps,
                                             double dt_s) const {
  Eigen::Quaterniond qe = q_ned_body.conjugate() * q_target;
  if (qe.w() < 0) qe.coeffs() *= -1;  // shortest way round
  const Eigen::AngleAxisd aa(qe);
  const Eigen::Vector3d e = aa.angle() * aa.axis();
  Eigen::Vector3d r;
  r.x() = sqrt_controller(e.x(), p_.ang_rll_p, p_.accel_r_max_radss, dt_s);
  r.y() = sqrt_controller(e.y(), p_.ang_pit_p, p_.accel_p_max_radss, dt_s);
  r.z() = sqrt_controller(e.z(), p_.ang_yaw_p, p_.accel_y_max_radss, dt_s);
  r += ff_rate_body_radps;
  r.x() = constrain(r.x(), -p_.rate_rp_max_rads, p_.rate_rp_max_rads);
  r.y() = constrain(r.y(), -p_.rate_rp_max_rads, p_.rate_rp_max_rads);
  r.z() = constrain(r.z(), -p_.rate_y_max_rads, p_.rate_y_max_rads);
  return r;
}

RateDemand AttitudeControl::rate_control(const Eigen::Vector3d& target, const Eigen::Vector3d& gyro,
                                         const MixerLimits& lim, double dt_s) {
  gyro_f_ += (gyro - gyro_f_) * lowpass_alpha(p_.gyro_filter_hz, dt_s);
  // The mixer reports saturation without a sign; freeze integration in the
  // direction of the current output then (sign of the last command).
  auto sign_of = [](double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); };
  RateDemand d;
  const int rp_limit = lim.roll_pitch ? 1 : 0;
  d.roll = roll_.update(target.x(), gyro_f_.x(), dt_s,
                        rp_limit * sign_of(roll_.integrator() + roll_.p_term()));
  d.pitch = pitch_.update(target.y(), gyro_f_.y(), dt_s,
                          rp_limit * sign_of(pitch_.integrator() + pitch_.p_term()));
  d.yaw = yaw_.update(target.z(), gyro_f_.z(), dt_s,
                      (lim.yaw ? 1 : 0) * sign_of(yaw_.integrator() + yaw_.p_term()));
  return d;
}

void AttitudeControl::reset() {
  roll_.reset();
  pitch_.reset();
  yaw_.reset();
}

Eigen::Quaterniond attitude_for_accel(const Eigen::Vector2d& a_ne, double yaw_rad,
                                      double lean_max_rad) {
  const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  const double a_fwd = c * a_ne.x() + s * a_ne.y();
  const double a_right = -s * a_ne.x() + c * a_ne.y();
  constexpr double g = 9.80665;
  double pitch = std::atan2(-a_fwd, g);
  double roll = std::atan2(a_right * std::cos(pitch), g);
  // Limit the total lean, keeping the direction.
  const double lean = std::acos(constrain(std::cos(roll) * std::cos(pitch), -1, 1));
  if (lean > lean_max_rad && lean > 0) {
    const double k = lean_max_rad / lean;
    roll *= k;
    pitch *= k;
  }
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

}  // namespace perch::fc
