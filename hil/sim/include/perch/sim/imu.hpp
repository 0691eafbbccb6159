// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// IMU: gyro and accelerometer at a fixed rate (400 Hz) with white noise,
// a residual bias after the flight controller's boot calibration, and a bias
// random walk.
//
//   gyro  = ω̄ + b_g + n_g,   b_g' = w_bg
//   accel = f̄ + b_a + n_a,   b_a' = w_ba      (f = specific force, body FRD)
//
// ω̄, f̄ are the true values averaged over the sample interval (the part's
// digital low-pass). A one-sided noise density N gives a per-sample σ of
// N·sqrt(f_s/2). The bias random walk integrates white noise of density
// N_b: σ_step = N_b·sqrt(Δt). Defaults are an MPU6000 (datasheet noise
// densities); see hil/sim/README.md for every number.
#include <cstdint>

#include <Eigen/Core>

#include "perch/sim/rng.hpp"

namespace perch::sim {

struct ImuConfig {
  double rate_hz = 400.0;
  double gyro_noise_density_radps_rthz = 8.7e-5;  // 0.005 °/s/√Hz
  double accel_noise_density_mps2_rthz = 3.9e-3;  // 400 µg/√Hz
  double gyro_bias_sigma_radps = 8.7e-4;          // 0.05 °/s residual
  double accel_bias_sigma_mps2 = 0.05;            // ≈5 mg residual
  double gyro_bias_walk_radps_rts = 1.0e-5;
  double accel_bias_walk_mps2_rts = 1.0e-4;
  double vibration_accel_sigma_mps2 = 0.3;  // airframe vibration, white
};

struct ImuSample {
  uint64_t time_us = 0;
  Eigen::Vector3d gyro_body_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_body_mps2 = Eigen::Vector3d::Zero();  // specific force
};

class Imu {
 public:
  Imu(const ImuConfig& cfg, Rng rng);

  /// One sample from the interval-averaged truth; `dt_s` is the interval.
  ImuSample sample(uint64_t time_us, double dt_s, const Eigen::Vector3d& rate_body_radps,
                   const Eigen::Vector3d& specific_force_body_mps2, bool motors_spinning);
  const Eigen::Vector3d& gyro_bias_radps() const { return bg_; }
  const Eigen::Vector3d& accel_bias_mps2() const { return ba_; }
  const ImuConfig& config() const { return cfg_; }

 private:
  Eigen::Vector3d normal3();
  ImuConfig cfg_;
  Rng rng_;
  Eigen::Vector3d bg_, ba_;
};

}  // namespace perch::sim
