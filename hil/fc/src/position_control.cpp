// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/position_control.hpp"

#include <cmath>

namespace perch::fc {

PositionControl::PositionControl(const PositionParams& p)
    : p_(p), vel_n_(p.velxy), vel_e_(p.velxy), acc_z_(p.accz), thr_hover_(p.thr_hover) {}

Eigen::Vector2d PositionControl::update_xy(const std::optional<Eigen::Vector2d>& pos_target,
                                           const Eigen::Vector2d& vel_ff,
                                           const Eigen::Vector2d& pos, const Eigen::Vector2d& vel,
                                           double dt_s, const Eigen::Vector2d& accel_ff) {
  Eigen::Vector2d v_tgt = vel_ff;
  if (pos_target) {
    const Eigen::Vector2d e = *pos_target - pos;
    const double d = e.norm();
    if (d > 1e-9) v_tgt += e / d * sqrt_controller(d, p_.posxy_p, p_.accel_xy_mps2, dt_s);
  }
  if (v_tgt.norm() > p_.speed_xy_mps) v_tgt *= p_.speed_xy_mps / v_tgt.norm();
  vel_target_ne_ = v_tgt;
  const int lim = xy_limited_ ? 1 : 0;
  auto sign = [](double x) { return x > 0 ? 1 : -1; };
  Eigen::Vector2d a(vel_n_.update(v_tgt.x(), vel.x(), dt_s, lim * sign(v_tgt.x() - vel.x())),
                    vel_e_.update(v_tgt.y(), vel.y(), dt_s, lim * sign(v_tgt.y() - vel.y())));
  a += accel_ff;
  const double a_max = 9.80665 * std::tan(p_.lean_max_rad);
  xy_limited_ = a.norm() > a_max;
  if (xy_limited_) a *= a_max / a.norm();
  return a;
}

double PositionControl::update_z(const std::optional<double>& pos_target_d, double vel_ff_d,
                                 double pos_d, double vel_d, double accel_d, double dt_s,
                                 bool lower_limited, bool upper_limited) {
  double v = vel_ff_d;
  if (pos_target_d) v += sqrt_controller(*pos_target_d - pos_d, p_.posz_p, p_.accel_z_mps2, dt_s);
  v = constrain(v, -p_.speed_up_mps, p_.speed_dn_mps);
  vel_target_d_ = v;
  accel_target_d_ = p_.velz_p * (v - vel_d);
  // The acceleration loop works "up": thrust raises upward acceleration.
  const int limit = upper_limited ? 1 : (lower_limited ? -1 : 0);
  return thr_hover_ + acc_z_.update(-accel_target_d_, -accel_d, dt_s, limit);
}

void PositionControl::learn_hover(double throttle, double vel_down_mps, double dt_s) {
  if (!p_.hover_learn || std::abs(vel_down_mps) > 0.25) return;
  thr_hover_ += (throttle - thr_hover_) * dt_s / (p_.hover_learn_tau_s + dt_s);
  thr_hover_ = constrain(thr_hover_, 0.125, 0.6875);  // ArduCopter's learning limits
}

void PositionControl::set_velxy_gains(const PidGains& g) {
  p_.velxy = g;
  vel_n_.gains() = g;
  vel_e_.gains() = g;
}

void PositionControl::reset_xy() {
  vel_n_.reset();
  vel_e_.reset();
  xy_limited_ = false;
}

void PositionControl::reset_z(double throttle_now) {
  acc_z_.reset(throttle_now - thr_hover_);
}

}  // namespace perch::fc
