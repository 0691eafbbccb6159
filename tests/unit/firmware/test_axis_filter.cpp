// SPDX-License-Identifier: BSD-3-Clause
// The per-axis Kalman filter: exact composition of the prediction (what makes
// constant-time re-propagation valid) and the Joseph-form update.
#include <gtest/gtest.h>

#include <random>

#include "perch/fw/axis_filter.hpp"

namespace perch::fw {
namespace {

AxisState some_state() {
  AxisState x;
  x.pos_m = 1.5f;
  x.vel_mps = -0.4f;
  x.p_pp_m2 = 0.04f;
  x.p_pv_m2ps = 0.01f;
  x.p_vv_m2ps2 = 0.09f;
  return x;
}

TEST(FwAxisFilter, OneJumpEqualsManyTicks) {
  // Vehicle velocity u(t) = 0.3 + 0.8 t over 0.25 s, 100 ticks of 2.5 ms.
  const float q = 0.09f;
  const float dt = 0.0025f;
  AxisState ticks = some_state();
  float u = 0.3f;
  float displacement = 0.0f;
  for (int k = 0; k < 100; ++k) {
    const float u_next = u + 0.8f * dt;
    const float step_disp = 0.5f * dt * (u + u_next);
    ticks = axis_predict(ticks, AxisInput{dt, u, u_next - u, step_disp}, q);
    displacement += step_disp;
    u = u_next;
  }
  const AxisState jump =
      axis_predict(some_state(), AxisInput{0.25f, 0.3f, u - 0.3f, displacement}, q);
  EXPECT_NEAR(jump.pos_m, ticks.pos_m, 1e-5f);
  EXPECT_NEAR(jump.vel_mps, ticks.vel_mps, 1e-5f);
  EXPECT_NEAR(jump.p_pp_m2, ticks.p_pp_m2, 1e-6f);
  EXPECT_NEAR(jump.p_pv_m2ps, ticks.p_pv_m2ps, 1e-6f);
  EXPECT_NEAR(jump.p_vv_m2ps2, ticks.p_vv_m2ps2, 1e-6f);
}

TEST(FwAxisFilter, StillTargetKeepsRelativePositionMinusVehicleMotion) {
  // Vehicle flies at 2 m/s for 0.5 s towards the target: relative position
  // shrinks by 1 m, relative velocity stays -2 m/s.
  AxisState x = axis_init(3.0f, 0.01f, -2.0f, 0.0f);
  x = axis_predict(x, AxisInput{0.5f, 2.0f, 0.0f, 1.0f}, 0.0f);
  EXPECT_NEAR(x.pos_m, 2.0f, 1e-6f);
  EXPECT_NEAR(x.vel_mps, -2.0f, 1e-6f);
}

TEST(FwAxisFilter, JosephUpdateMatchesOptimalFormAndReducesVariance) {
  const AxisState x = some_state();
  const float r = 0.0025f;
  const AxisInnovation i = axis_innovation(x, 1.62f, r);
  EXPECT_NEAR(i.innovation_m, 0.12f, 1e-6f);
  EXPECT_NEAR(i.variance_m2, 0.0425f, 1e-7f);
  EXPECT_NEAR(i.nis, 0.12f * 0.12f / 0.0425f, 1e-5f);
  const AxisState y = axis_update(x, i, r);
  // With the optimal gain, Joseph equals P - K S K'.
  const float s = i.variance_m2;
  EXPECT_NEAR(y.p_pp_m2, x.p_pp_m2 - x.p_pp_m2 * x.p_pp_m2 / s, 1e-7f);
  EXPECT_NEAR(y.p_pv_m2ps, x.p_pv_m2ps - x.p_pp_m2 * x.p_pv_m2ps / s, 1e-7f);
  EXPECT_NEAR(y.p_vv_m2ps2, x.p_vv_m2ps2 - x.p_pv_m2ps * x.p_pv_m2ps / s, 1e-7f);
  EXPECT_LT(y.p_pp_m2, x.p_pp_m2);
  EXPECT_NEAR(y.pos_m, x.pos_m + x.p_pp_m2 / s * 0.12f, 1e-6f);
}

TEST(FwAxisFilter, CovarianceStaysPositiveOverLongRandomRuns) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> dt(0.001f, 0.2f);
  std::uniform_real_distribution<float> r_m2(1e-6f, 1.0f);
  AxisState x = axis_init(0.0f, 1e-4f, 0.0f, 1.0f);
  for (int k = 0; k < 200000; ++k) {
    x = axis_predict(x, AxisInput{dt(rng), 0.0f, 0.0f, 0.0f}, 1e-4f);
    const float r = r_m2(rng);
    x = axis_update(x, axis_innovation(x, 0.0f, r), r);
    ASSERT_GT(x.p_pp_m2, 0.0f) << "step " << k;
    ASSERT_GT(x.p_vv_m2ps2, 0.0f) << "step " << k;
    ASSERT_GE(x.p_pp_m2 * x.p_vv_m2ps2 - x.p_pv_m2ps * x.p_pv_m2ps, -1e-12f) << "step " << k;
  }
}

}  // namespace
}  // namespace perch::fw
