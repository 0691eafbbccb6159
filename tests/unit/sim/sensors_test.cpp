// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include <gtest/gtest.h>

#include "perch/sim/battery.hpp"
#include "perch/sim/imu.hpp"
#include "perch/sim/nav.hpp"
#include "perch/sim/presets.hpp"
#include "perch/sim/rangefinder.hpp"

namespace perch::sim {
namespace {

TEST(Imu, StationaryNoiseMatchesDensityAndBiasIsConstantish) {
  ImuConfig cfg;
  cfg.vibration_accel_sigma_mps2 = 0.3;
  Imu imu(cfg, Rng(5));
  const Eigen::Vector3d bg = imu.gyro_bias_radps();
  const int n = 40000;
  Eigen::Vector3d s = Eigen::Vector3d::Zero(), s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d as2 = Eigen::Vector3d::Zero();
  const Eigen::Vector3d f(0, 0, -kGravity_mps2);
  for (int i = 0; i < n; ++i) {
    const ImuSample x = imu.sample(i * 2500, 0.0025, Eigen::Vector3d::Zero(), f, false);
    s += x.gyro_body_radps;
    s2 += x.gyro_body_radps.cwiseProduct(x.gyro_body_radps);
    const Eigen::Vector3d da = x.accel_body_mps2 - f - imu.accel_bias_mps2();
    as2 += da.cwiseProduct(da);
  }
  const Eigen::Vector3d mean = s / n;
  const double expected_sigma = cfg.gyro_noise_density_radps_rthz * std::sqrt(200.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], bg[i], 5 * expected_sigma / std::sqrt(n) + 1e-4);
    EXPECT_NEAR(std::sqrt(s2[i] / n - mean[i] * mean[i]), expected_sigma, 0.1 * expected_sigma);
    // Motors stopped: no vibration, only the white noise.
    EXPECT_NEAR(std::sqrt(as2[i] / n), cfg.accel_noise_density_mps2_rthz * std::sqrt(200.0), 0.01);
  }
  EXPECT_LT((imu.gyro_bias_radps() - bg).norm(), 1e-3);
}

TEST(Nav, ErrorsAreBoundedAndTimeCorrelated) {
  NavConfig cfg;
  NavFilter nav(cfg, Rng(11));
  Imu imu(ImuConfig{}, Rng(12));
  RigidBodyState truth;
  truth.pos_ned_m = {3, 4, -5};
  const Eigen::Vector3d f(0, 0, -kGravity_mps2);
  double max_step = 0, vel_sq = 0;
  Eigen::Vector3d prev = Eigen::Vector3d::Zero();
  const int n = 400 * 600;  // ten minutes
  for (int i = 0; i < n; ++i) {
    const ImuSample s = imu.sample(i * 2500, 0.0025, Eigen::Vector3d::Zero(), f, true);
    const NavSolution out = nav.update(i * 2500, 0.0025, truth, s, imu.gyro_bias_radps());
    const Eigen::Vector3d err = out.pos_ned_m - truth.pos_ned_m;
    if (i > 0) max_step = std::max(max_step, (err - prev).norm());
    prev = err;
    vel_sq += (out.vel_ned_mps - truth.vel_ned_mps).squaredNorm();
    // Rates are bias-corrected: only noise and the small residual remain.
    ASSERT_LT(out.rate_body_radps.norm(), 0.02);
    ASSERT_NEAR(out.accel_ned_mps2.z(), 0.0, 2.0);
  }
  // Position error moves smoothly (GPS-grade random walk, not white noise).
  EXPECT_LT(max_step, 2e-4);  // smooth: < 8 cm/s apparent speed
  EXPECT_LT(std::sqrt(vel_sq / n), 3 * std::sqrt(3.0) * cfg.vel_h_sigma_mps);
  EXPECT_LT(nav.pos_error_ned_m().head<2>().norm(), 5 * cfg.pos_h_sigma_m);
}

TEST(Rangefinder, MeasuresSlantRangeAndGoesInvalidWhenTilted) {
  RangefinderConfig cfg;
  cfg.enabled = true;
  cfg.noise_sigma_m = 0.0;
  Rangefinder rf(cfg, Rng(1));
  RigidBodyState s;
  s.pos_ned_m = {0, 0, -4};
  s.q_ned_body = quat_from_euler_rad(0.3, 0, 0);
  const auto r = rf.update(0, s, Terrain{});
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->distance_m, 4 / std::cos(0.3), 1e-9);
  EXPECT_FALSE(rf.update(1000, s, Terrain{}).has_value());  // not due yet (20 Hz)
  s.q_ned_body = quat_from_euler_rad(0.6, 0, 0);
  EXPECT_FALSE(rf.update(100000, s, Terrain{}).has_value());  // beyond max tilt
}

}  // namespace
}  // namespace perch::sim

namespace perch::sim {
namespace {

TEST(Battery, HoverCurrentIsPlausibleAndChargeIsIntegrated) {
  const Airframe a = preset_x8();
  Battery b(a.battery);
  EXPECT_NEAR(b.state().voltage_v, 16.8, 1e-9);  // 4S full
  const std::vector<double> hover(8, a.mass.mass_kg * kGravity_mps2 / 8);
  for (int i = 0; i < 60 * 400; ++i)
    b.step(0.0025, hover);  // one minute
  // Momentum theory: ≈270 W at hover for the X8, 15–25 A on 4S.
  EXPECT_GT(b.state().current_a, 15.0);
  EXPECT_LT(b.state().current_a, 25.0);
  EXPECT_NEAR(b.state().consumed_mah, b.state().current_a * 1000.0 / 60.0, 5.0);
  EXPECT_LT(b.state().voltage_v,
            16.8 - b.state().current_a * a.battery.internal_resistance_ohm + 1e-6);
  EXPECT_GT(b.state().remaining, 0.9);
}

}  // namespace
}  // namespace perch::sim
