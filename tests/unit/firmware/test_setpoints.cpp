// SPDX-License-Identifier: BSD-3-Clause
// PID limits, anti-windup and derivative filter; descent cone schedule; yaw.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/fw/controller.hpp"
#include "perch/fw/descent.hpp"
#include "perch/fw/pid.hpp"

namespace perch::fw {
namespace {

TEST(FwHorizontalPid, ProportionalResponseIsRateLimitedAndFeedsForwardTheAcceleration) {
  PidConfig cfg;
  cfg.ki = 0.0f;
  cfg.kd = 0.0f;
  HorizontalPid pid;
  HorizontalCommand c = pid.update({1.0f, 0.0f}, 0.0025f, cfg);
  // Kp e = 1 m/s, but the setpoint may only change by 2 m/s^2 * 2.5 ms.
  EXPECT_NEAR(c.vel_ne_mps.x, 0.005f, 1e-6f);
  EXPECT_NEAR(c.accel_ne_mps2.x, 2.0f, 1e-4f);
  for (int k = 0; k < 400; ++k)
    c = pid.update({1.0f, 0.0f}, 0.0025f, cfg);
  EXPECT_NEAR(c.vel_ne_mps.x, 1.0f, 1e-5f);
  EXPECT_NEAR(c.accel_ne_mps2.x, 0.0f, 1e-3f);
}

TEST(FwHorizontalPid, OutputNormIsLimited) {
  PidConfig cfg;
  HorizontalPid pid;
  HorizontalCommand c;
  for (int k = 0; k < 2000; ++k)
    c = pid.update({30.0f, 40.0f}, 0.0025f, cfg);
  EXPECT_NEAR(norm(c.vel_ne_mps), cfg.out_max_mps, 1e-4f);
  EXPECT_NEAR(c.vel_ne_mps.x / c.vel_ne_mps.y, 0.75f, 1e-4f);  // direction kept
  EXPECT_TRUE(c.saturated);
}

TEST(FwHorizontalPid, IntegralDoesNotWindUpWhileSaturatedAndIsBounded) {
  PidConfig cfg;
  cfg.ki = 1.0f;
  HorizontalPid pid;
  for (int k = 0; k < 4000; ++k)
    pid.update({10.0f, 0.0f}, 0.0025f, cfg);  // saturated 10 s
  EXPECT_NEAR(pid.integral_mps().x, 0.0f, 1e-6f);
  HorizontalPid free_pid;
  for (int k = 0; k < 40000; ++k)
    free_pid.update({0.2f, 0.0f}, 0.0025f, cfg);
  EXPECT_NEAR(free_pid.integral_mps().x, cfg.i_max_mps, 1e-5f);
  HorizontalPid far_pid;  // outside PLND_PID_IZONE: no accumulation
  for (int k = 0; k < 400; ++k)
    far_pid.update({0.31f, 0.0f}, 0.0025f, cfg);
  EXPECT_EQ(far_pid.integral_mps().x, 0.0f);
}

TEST(FwHorizontalPid, DerivativeIsLowPassFiltered) {
  PidConfig cfg;
  cfg.kp = 0.0f;
  cfg.ki = 0.0f;
  cfg.kd = 1.0f;
  cfg.accel_max_mps2 = 1e3f;
  cfg.out_max_mps = 1e3f;
  HorizontalPid pid;
  pid.update({0.0f, 0.0f}, 0.0025f, cfg);
  // A 1 cm step: raw derivative 4 m/s, filtered 5 Hz first order.
  const HorizontalCommand c = pid.update({0.01f, 0.0f}, 0.0025f, cfg);
  const float tau = 1.0f / (2.0f * kPi * 5.0f);
  EXPECT_NEAR(c.vel_ne_mps.x, 4.0f * 0.0025f / (0.0025f + tau), 1e-4f);
  HorizontalCommand later;
  for (int k = 0; k < 400; ++k)
    later = pid.update({0.01f, 0.0f}, 0.0025f, cfg);
  EXPECT_NEAR(later.vel_ne_mps.x, 0.0f, 1e-4f);
}

TEST(FwDescent, HoldsOutsideTheConeAndSlowsNearTheGround) {
  const DescentConfig cfg = descent_config(ParamSet{});
  const float tan20 = std::tan(20.0f * kPi / 180.0f);
  EXPECT_FALSE(descent_rate(0.15f + 5.0f * tan20 + 0.01f, 5.0f, cfg).in_cone);
  EXPECT_EQ(descent_rate(0.15f + 5.0f * tan20 + 0.01f, 5.0f, cfg).vel_d_mps, 0.0f);
  const DescentCommand high = descent_rate(0.15f + 5.0f * tan20 - 0.01f, 5.0f, cfg);
  EXPECT_TRUE(high.in_cone);
  EXPECT_FLOAT_EQ(high.vel_d_mps, 0.6f);
  EXPECT_NEAR(descent_rate(0.0f, 1.0f, cfg).vel_d_mps, 0.4f, 1e-6f);
  EXPECT_NEAR(descent_rate(0.0f, 0.0f, cfg).vel_d_mps, 0.2f, 1e-6f);
  EXPECT_FALSE(descent_rate(0.16f, 0.0f, cfg).in_cone);
}

TEST(FwDescent, YawAlignmentWraps) {
  EXPECT_NEAR(aligned_yaw_rad(3.0f, 0.5f), 3.5f - 2.0f * kPi, 1e-6f);
  EXPECT_NEAR(aligned_yaw_rad(-3.0f, -0.5f), -3.5f + 2.0f * kPi, 1e-6f);
  EXPECT_NEAR(aligned_yaw_rad(0.3f, 0.0f), 0.3f, 1e-6f);
}

// The controller caches what changes only with the parameters, the time step
// or a fusion (PID step constants, the wrapped yaw); each change must show in
// the next tick's setpoints.
TEST(FwSetpointController, CachedConstantsFollowParameterStepAndPadYawChanges) {
  SetpointController c;
  Estimate est;
  est.valid = true;
  est.pos_rel_ne_m = {1.0f, 0.0f};  // far: the slew limit governs
  est.pos_rel_d_m = 5.0f;
  est.has_pad_yaw = true;
  est.pad_yaw_rad = 3.0f;
  EstimatorHealth health;
  health.initialised = true;
  NavSample nav;
  uint64_t t_us = 1000000;
  Setpoints sp;
  auto tick = [&](uint64_t dt_us) {
    t_us += dt_us;
    nav.time_us = t_us;
    health.last_fusion_us = t_us;
    c.update(nav, est, health, &sp);
  };
  for (int k = 0; k < 10; ++k)
    tick(2500);
  ASSERT_EQ(sp.state, TargetState::kTracking);
  EXPECT_NEAR(sp.yaw_rad, 3.0f, 1e-6f);
  // Slew limit 2 m/s^2: the setpoint grows by at most accel_max dt per tick.
  const Vec2f v0 = sp.vel_ne_mps;
  tick(2500);
  EXPECT_NEAR(sp.accel_ne_mps2.x, 2.0f, 1e-3f);
  EXPECT_NEAR(sp.vel_ne_mps.x - v0.x, 0.005f, 1e-6f);
  // A new time step: the constants follow (twice the change per tick).
  const Vec2f v1 = sp.vel_ne_mps;
  tick(5000);
  EXPECT_NEAR(sp.vel_ne_mps.x - v1.x, 0.010f, 1e-6f);
  EXPECT_NEAR(sp.accel_ne_mps2.x, 2.0f, 1e-3f);
  // New parameters: slew limit and yaw offset apply on the next tick.
  ControllerConfig cfg = c.config();
  cfg.pid.accel_max_mps2 = 1.0f;
  cfg.yaw_offset_rad = 0.5f;
  c.configure(cfg);
  const Vec2f v2 = sp.vel_ne_mps;
  tick(5000);
  EXPECT_NEAR(sp.vel_ne_mps.x - v2.x, 0.005f, 1e-6f);
  EXPECT_NEAR(sp.yaw_rad, 3.5f - 2.0f * kPi, 1e-6f);
  // A new pad yaw (a fusion): the wrapped setpoint follows.
  est.pad_yaw_rad = -3.0f;
  tick(5000);
  EXPECT_NEAR(sp.yaw_rad, -2.5f, 1e-6f);
  est.has_pad_yaw = false;
  tick(5000);
  EXPECT_FALSE(sp.yaw_valid);
  EXPECT_EQ(sp.yaw_rad, 0.0f);
  // reset() keeps the configuration.
  c.reset();
  EXPECT_EQ(c.config().pid.accel_max_mps2, 1.0f);
}

// PLND_FOOT_Z: rolled right by 10 degrees (leaning into a wind from the east)
// the feet are h sin(10 deg) west of the CG, so the CG is steered that far
// east of the pad; the first tick (transition path) and the tracking ticks
// (inline path) agree, and the hold point after a loss keeps the offset.
TEST(FwSetpointController, SteersTheLandingGearsFootprintOverThePad) {
  const float roll_rad = 10.0f * kPi / 180.0f;
  const float foot_z_m = 0.2f;
  const float shift_e_m = foot_z_m * std::sin(roll_rad);  // 3.5 cm
  for (const float z : {0.0f, foot_z_m}) {
    ControllerConfig cfg;
    cfg.foot_z_m = z;
    SetpointController c(cfg);
    Estimate est;
    est.valid = true;
    est.pos_rel_ne_m = {0.0f, 0.0f};  // the CG is over the pad
    est.pos_rel_d_m = 3.0f;
    EstimatorHealth health;
    health.initialised = true;
    NavSample nav;
    nav.pos_ned_m = {2.0f, -1.0f, -3.0f};
    nav.q_body_to_ned = {std::cos(roll_rad / 2.0f), std::sin(roll_rad / 2.0f), 0.0f, 0.0f};
    Setpoints sp;
    uint64_t t_us = 1000000;
    for (int k = 0; k < 400; ++k) {
      t_us += 2500;
      nav.time_us = t_us;
      health.last_fusion_us = t_us;
      c.update(nav, est, health, &sp);
      ASSERT_EQ(sp.state, TargetState::kTracking);
      const float expected_e_m = z == 0.0f ? 0.0f : shift_e_m;
      ASSERT_NEAR(sp.pos_ne_m.x, 2.0f, 1e-6f) << "tick " << k;
      ASSERT_NEAR(sp.pos_ne_m.y, -1.0f + expected_e_m, 1e-6f) << "tick " << k;
    }
    if (z == 0.0f) {
      EXPECT_NEAR(norm(sp.vel_ne_mps), 0.0f, 1e-6f);
    } else {
      // Steering east by Kp * shift (PLND_PID_I adds a little after 1 s).
      EXPECT_GT(sp.vel_ne_mps.y, c.config().pid.kp * shift_e_m);
      EXPECT_NEAR(sp.vel_ne_mps.x, 0.0f, 1e-6f);
    }
    // Lost: the hold point is the last footprint target.
    est.valid = false;
    t_us += 2500;
    nav.time_us = t_us;
    c.update(nav, est, health, &sp);
    EXPECT_NEAR(sp.pos_ne_m.y, -1.0f + (z == 0.0f ? 0.0f : shift_e_m), 1e-6f);
  }
}

}  // namespace
}  // namespace perch::fw
