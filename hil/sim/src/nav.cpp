// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/nav.hpp"

#include <cmath>

namespace perch::sim {

NavFilter::NavFilter(const NavConfig& cfg, Rng rng) : cfg_(cfg), rng_(rng) {
  const double ax = rng_.normal(), ay = rng_.normal(), az = rng_.normal();
  att_err_ = {cfg_.tilt_sigma_rad * ax, cfg_.tilt_sigma_rad * ay, cfg_.yaw_sigma_rad * az};
  const double vx = rng_.normal(), vy = rng_.normal(), vz = rng_.normal();
  vel_err_ = {cfg_.vel_h_sigma_mps * vx, cfg_.vel_h_sigma_mps * vy, cfg_.vel_v_sigma_mps * vz};
  const double px = rng_.normal(), py = rng_.normal(), pz = rng_.normal();
  pos_raw_ = {cfg_.pos_h_sigma_m * px, cfg_.pos_h_sigma_m * py, cfg_.pos_v_sigma_m * pz};
  pos_err_ = pos_raw_;
  const double bx = rng_.normal(), by = rng_.normal(), bz = rng_.normal();
  bias_res_ = cfg_.gyro_bias_residual_radps * Eigen::Vector3d(bx, by, bz);
}

double NavFilter::gm(double x, double dt, double tau, double sigma) {
  const double phi = std::exp(-dt / tau);
  return phi * x + sigma * std::sqrt(1 - phi * phi) * rng_.normal();
}

NavSolution NavFilter::update(uint64_t time_us, double dt_s, const RigidBodyState& truth,
                              const ImuSample& imu, const Eigen::Vector3d& true_gyro_bias_radps) {
  for (int i = 0; i < 2; ++i)
    att_err_[i] = gm(att_err_[i], dt_s, cfg_.tilt_tau_s, cfg_.tilt_sigma_rad);
  att_err_[2] = gm(att_err_[2], dt_s, cfg_.yaw_tau_s, cfg_.yaw_sigma_rad);
  for (int i = 0; i < 2; ++i)
    vel_err_[i] = gm(vel_err_[i], dt_s, cfg_.vel_tau_s, cfg_.vel_h_sigma_mps);
  vel_err_[2] = gm(vel_err_[2], dt_s, cfg_.vel_tau_s, cfg_.vel_v_sigma_mps);
  for (int i = 0; i < 2; ++i)
    pos_raw_[i] = gm(pos_raw_[i], dt_s, cfg_.pos_h_tau_s, cfg_.pos_h_sigma_m);
  pos_raw_[2] = gm(pos_raw_[2], dt_s, cfg_.pos_v_tau_s, cfg_.pos_v_sigma_m);
  pos_err_ += (pos_raw_ - pos_err_) * (1.0 - std::exp(-dt_s / cfg_.pos_smooth_tau_s));

  NavSolution n;
  n.time_us = time_us;
  // Error rotation applied in NED (small angles about N, E, D).
  const Eigen::Quaterniond dq(Eigen::AngleAxisd(
      att_err_.norm(), att_err_.norm() > 0 ? att_err_.normalized() : Eigen::Vector3d::UnitZ()));
  n.q_ned_body = (dq * truth.q_ned_body).normalized();
  n.rate_body_radps = imu.gyro_body_radps - (true_gyro_bias_radps + bias_res_);
  n.vel_ned_mps = truth.vel_ned_mps + vel_err_;
  n.pos_ned_m = truth.pos_ned_m + pos_err_;
  n.accel_ned_mps2 = n.q_ned_body * imu.accel_body_mps2 + Eigen::Vector3d(0, 0, kGravity_mps2);
  return n;
}

}  // namespace perch::sim
