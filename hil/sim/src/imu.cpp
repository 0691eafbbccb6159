// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/imu.hpp"

#include <cmath>

namespace perch::sim {

Imu::Imu(const ImuConfig& cfg, Rng rng) : cfg_(cfg), rng_(rng) {
  bg_ = cfg_.gyro_bias_sigma_radps * normal3();
  ba_ = cfg_.accel_bias_sigma_mps2 * normal3();
}

Eigen::Vector3d Imu::normal3() {
  const double x = rng_.normal();
  const double y = rng_.normal();
  const double z = rng_.normal();
  return {x, y, z};
}

ImuSample Imu::sample(uint64_t time_us, double dt_s, const Eigen::Vector3d& rate_body_radps,
                      const Eigen::Vector3d& specific_force_body_mps2, bool motors_spinning) {
  bg_ += cfg_.gyro_bias_walk_radps_rts * std::sqrt(dt_s) * normal3();
  ba_ += cfg_.accel_bias_walk_mps2_rts * std::sqrt(dt_s) * normal3();
  const double root_bw = std::sqrt(cfg_.rate_hz / 2.0);
  ImuSample s;
  s.time_us = time_us;
  s.gyro_body_radps =
      rate_body_radps + bg_ + cfg_.gyro_noise_density_radps_rthz * root_bw * normal3();
  Eigen::Vector3d accel_noise = cfg_.accel_noise_density_mps2_rthz * root_bw * normal3();
  const Eigen::Vector3d vib = normal3();
  if (motors_spinning) accel_noise += cfg_.vibration_accel_sigma_mps2 * vib;
  s.accel_body_mps2 = specific_force_body_mps2 + ba_ + accel_noise;
  return s;
}

}  // namespace perch::sim
