// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/rigid_body.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace perch::sim {
namespace {

TEST(RigidBody, FreeFallMatchesClosedForm) {
  RigidBodyState s;
  s.vel_ned_mps = {1.0, -2.0, -3.0};
  MassProperties m;
  const double h = 0.001;
  for (int i = 0; i < 2000; ++i)
    s = rk4_step(s, m, h, [](const RigidBodyState&) { return Wrench{}; });
  const double t = 2.0;
  EXPECT_NEAR(s.pos_ned_m.x(), 1.0 * t, 1e-9);
  EXPECT_NEAR(s.pos_ned_m.y(), -2.0 * t, 1e-9);
  EXPECT_NEAR(s.pos_ned_m.z(), -3.0 * t + 0.5 * kGravity_mps2 * t * t, 1e-9);
}

TEST(RigidBody, TorqueFreeTumbleConservesMomentumAndEnergy) {
  RigidBodyState s;
  s.rate_body_radps = {0.3, 2.0, 0.1};  // near the unstable intermediate axis
  MassProperties m;
  m.inertia_body_kgm2 = Eigen::Vector3d(0.02, 0.03, 0.05).asDiagonal();
  const auto momentum_ned = [&](const RigidBodyState& x) {
    return Eigen::Vector3d(x.q_ned_body * (m.inertia_body_kgm2 * x.rate_body_radps));
  };
  const auto energy = [&](const RigidBodyState& x) {
    return 0.5 * x.rate_body_radps.dot(m.inertia_body_kgm2 * x.rate_body_radps);
  };
  const Eigen::Vector3d l0 = momentum_ned(s);
  const double e0 = energy(s);
  double max_rate_x = 0;
  for (int i = 0; i < 10000; ++i) {
    s = rk4_step(s, m, 0.001, [](const RigidBodyState&) { return Wrench{}; });
    max_rate_x = std::max(max_rate_x, std::abs(s.rate_body_radps.x()));
  }
  EXPECT_LT((momentum_ned(s) - l0).norm(), 1e-6 * l0.norm());
  EXPECT_NEAR(energy(s), e0, 1e-6 * e0);
  EXPECT_NEAR(s.q_ned_body.norm(), 1.0, 1e-12);
  EXPECT_GT(max_rate_x, 1.0);  // the intermediate-axis flip happened
}

TEST(RigidBody, BodyTorqueSpinsAboutBodyAxis) {
  RigidBodyState s;
  s.q_ned_body = quat_from_euler_rad(0, 0, M_PI / 2);  // nose east
  MassProperties m;
  m.inertia_body_kgm2 = Eigen::Vector3d(0.1, 0.1, 0.2).asDiagonal();
  Wrench w;
  w.torque_body_nm = {0.1, 0, 0};  // roll right
  for (int i = 0; i < 100; ++i)
    s = rk4_step(s, m, 0.001, [&](const RigidBodyState&) { return w; });
  // ω = τ/I t = 0.1 rad/s, φ = ½ τ/I t² = 0.005 rad.
  EXPECT_NEAR(s.rate_body_radps.x(), 0.1, 1e-9);
  const Eigen::Vector3d rpy = euler_rpy_rad(s.q_ned_body);
  EXPECT_NEAR(rpy.x(), 0.005, 1e-6);
  EXPECT_NEAR(rpy.z(), M_PI / 2, 1e-6);
}

TEST(RigidBody, EulerRoundTrip) {
  const Eigen::Vector3d rpy(0.2, -0.3, 2.5);
  EXPECT_LT((euler_rpy_rad(quat_from_euler_rad(rpy.x(), rpy.y(), rpy.z())) - rpy).norm(), 1e-12);
}

}  // namespace
}  // namespace perch::sim
