// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Navigation solution standing in for the flight controller's EKF.
//
// The simulated flight controller does not run a full EKF; it receives the
// truth corrupted by the errors a GPS-aided 24-state EKF shows in practice,
// each a first-order Gauss–Markov process  x_{k+1} = φ x_k + σ sqrt(1 − φ²) w,
// φ = exp(−Δt/τ), started from its stationary distribution:
//   attitude: small rotation error (roll/pitch σ, yaw σ);
//   velocity: NED error (horizontal σ, vertical σ);
//   position: NED error (GPS-grade horizontal σ with a long τ, baro-grade
//             vertical σ), passed through a first-order smoother of
//             `pos_smooth_tau_s`: an EKF's position error is smooth (it
//             changes through its velocity error), not a per-sample random
//             walk that a position controller would chase.
// Body rates are the gyro minus the EKF's bias estimate (true bias plus a
// small residual), as ArduCopter's rate loop sees them. Acceleration in NED
// is the measured specific force rotated by the estimated attitude plus g.
#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "perch/sim/imu.hpp"
#include "perch/sim/rigid_body.hpp"
#include "perch/sim/rng.hpp"

namespace perch::sim {

struct NavConfig {
  double tilt_sigma_rad = 0.0035;  // 0.2°
  double tilt_tau_s = 30.0;
  double yaw_sigma_rad = 0.017;  // 1°
  double yaw_tau_s = 120.0;
  double vel_h_sigma_mps = 0.03;
  double vel_v_sigma_mps = 0.03;
  double vel_tau_s = 5.0;
  double pos_h_sigma_m = 1.0;
  double pos_h_tau_s = 300.0;
  double pos_v_sigma_m = 0.3;
  double pos_v_tau_s = 60.0;
  double pos_smooth_tau_s = 10.0;
  double gyro_bias_residual_radps = 1.7e-4;  // 0.01 °/s
};

struct NavSolution {
  uint64_t time_us = 0;
  Eigen::Quaterniond q_ned_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_ned_mps2 = Eigen::Vector3d::Zero();  // kinematic, gravity removed
  bool healthy = true;
};

class NavFilter {
 public:
  NavFilter(const NavConfig& cfg, Rng rng);

  NavSolution update(uint64_t time_us, double dt_s, const RigidBodyState& truth,
                     const ImuSample& imu, const Eigen::Vector3d& true_gyro_bias_radps);
  const Eigen::Vector3d& pos_error_ned_m() const { return pos_err_; }
  const Eigen::Vector3d& vel_error_ned_mps() const { return vel_err_; }
  const Eigen::Vector3d& att_error_rad() const { return att_err_; }

 private:
  double gm(double x, double dt, double tau, double sigma);
  NavConfig cfg_;
  Rng rng_;
  Eigen::Vector3d att_err_, vel_err_, pos_raw_, pos_err_, bias_res_;
};

}  // namespace perch::sim
