// SPDX-License-Identifier: BSD-3-Clause
// Synthetic flights with known truth for the estimator and controller tests.
//
// The vehicle flies a Lissajous pattern (up to 2 m/s and about 25 degrees of
// tilt: its attitude is the one that produces its acceleration), 5 m above a
// pad at the origin. The camera, at the configured lever arm, sees the pad at
// 30 Hz with noise sigma = max(floor, frac * distance) per body axis; each
// frame reaches the flight controller after a latency drawn uniformly from
// [lat_min, lat_max], in capture order (a companion pipeline is sequential).
// Truth is computed in double precision from closed-form trajectories.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "perch/fw/estimator.hpp"

namespace perch::fw::test {

struct SyntheticConfig {
  double duration_s = 30.0;
  double tick_s = 0.0025;
  double obs_rate_hz = 30.0;
  double latency_min_s = 0.020;
  double latency_max_s = 0.150;
  bool zero_latency = false;  // deliver at the first tick after capture
  double noise_frac = 0.02;
  double noise_min_m = 0.02;
  double outlier_probability = 0.0;
  double outlier_m = 1.0;
  double target_accel_nd = 0.0;  // target random walk, m/s^2/sqrt(Hz)
  double jump_at_s = -1.0;       // the pad moves by jump_m north at this time
  double jump_m = 2.0;
  double blackout_from_s = -1.0;  // no frames captured in [from, to)
  double blackout_to_s = -1.0;
  double amplitude_scale = 1.0;  // 1: up to ~2 m/s and ~25 degrees
  Vec3f cam_pos_body_m{0.1f, 0.0f, 0.05f};
  uint32_t seed = 1;
};

struct SyntheticTick {
  NavSample nav;
  std::vector<Observation> arrivals;  // observations arriving in this tick
  std::vector<bool> arrival_is_outlier;
  double truth_rel_n_m = 0.0;
  double truth_rel_e_m = 0.0;
  double truth_rel_d_m = 0.0;
  double tilt_rad = 0.0;
  double speed_mps = 0.0;
};

std::vector<SyntheticTick> make_flight(const SyntheticConfig& cfg);

// The attitude (body -> NED) of a multirotor producing acceleration acc_ned
// (m/s^2) at the given yaw: body z along minus the specific force.
Quatf attitude_for(double acc_n, double acc_e, double acc_d, double yaw_rad);

// Default parameters with the camera lever arm of SyntheticConfig.
ParamSet synthetic_params(const SyntheticConfig& cfg = SyntheticConfig{});

}  // namespace perch::fw::test
