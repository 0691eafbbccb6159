// SPDX-License-Identifier: BSD-3-Clause
// Measurement model: rotation with the capture-time attitude, lever arm,
// noise terms, pad yaw; and the per-axis NIS gate.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/fw/estimator.hpp"
#include "perch/fw/measurement.hpp"

namespace perch::fw {
namespace {

Quatf yaw_quat(float yaw) {
  return {std::cos(yaw / 2), 0.0f, 0.0f, std::sin(yaw / 2)};
}

TEST(FwMeasurement, RotatesWithAttitudeAndAddsTheLeverArm) {
  MeasurementConfig cfg;
  cfg.cam_pos_body_m = {0.2f, 0.0f, 0.1f};
  // Vehicle yawed 90 degrees: body x points east.
  const Measurement m = make_measurement({1.0f, 0.0f, 4.0f}, yaw_quat(kPi / 2), 0.0f, cfg);
  EXPECT_NEAR(m.pos_rel_ned_m.x, 0.0f, 1e-6f);
  EXPECT_NEAR(m.pos_rel_ned_m.y, 1.2f, 1e-6f);
  EXPECT_NEAR(m.pos_rel_ned_m.z, 4.1f, 1e-6f);
  EXPECT_NEAR(m.distance_m, std::sqrt(17.0f), 1e-6f);
}

TEST(FwMeasurement, NoiseIsAFractionOfDistanceWithAFloorAndARateTerm) {
  MeasurementConfig cfg;  // 2 %, floor 2 cm
  EXPECT_NEAR(make_measurement({0, 0, 10}, {}, 0.0f, cfg).variance_m2, 0.2f * 0.2f, 1e-7f);
  EXPECT_NEAR(make_measurement({0, 0, 0.5f}, {}, 0.0f, cfg).variance_m2, 0.02f * 0.02f, 1e-9f);
  cfg.noise_rate_s = 0.01f;  // 1 rad/s at 10 m: 0.1 m more, in quadrature
  EXPECT_NEAR(make_measurement({0, 0, 10}, {}, 1.0f, cfg).variance_m2, 0.04f + 0.01f, 1e-6f);
}

TEST(FwMeasurement, PadYawCombinesPadAndVehicleOrientation) {
  // Pad yawed 0.3 rad in NED, vehicle yawed 1.0 rad: in body axes the pad is
  // at -0.7 rad.
  const Quatf q_nb = yaw_quat(-1.0f);
  const Quatf q_pad_body = multiply(q_nb, yaw_quat(0.3f));
  EXPECT_NEAR(pad_yaw_ned_rad(q_pad_body, yaw_quat(1.0f)), 0.3f, 1e-5f);
}

TEST(FwMeasurement, RejectsImpossibleGeometry) {
  Observation o;
  Vec3f p;
  o.pos_body_m = {0, 0, 0};
  EXPECT_FALSE(observation_pos_body(o, &p));
  o.has_position = false;
  o.distance_m = 5.0f;
  o.angle_x_rad = 1.6f;
  EXPECT_FALSE(observation_pos_body(o, &p));
  o.angle_x_rad = 0.1f;
  o.distance_m = -1.0f;
  EXPECT_FALSE(observation_pos_body(o, &p));
}

TEST(FwGate, PerAxisModeRejectsOnOneAxisThatJointModeAccepts) {
  // One axis 3.5 sigma off, the other on: NIS 12.25 + 0 is below the joint
  // gate (13.82) but above the per-axis gate (10.83).
  for (GateMode mode : {GateMode::kJoint, GateMode::kPerAxis}) {
    EstimatorConfig cfg;
    cfg.gate_mode = mode;
    Estimator<> est(cfg);
    NavSample nav;
    for (uint64_t t = 2500; t <= 250000; t += 2500) {
      nav.time_us = t;
      est.push_nav(nav);
    }
    Observation o;
    o.arrival_us = 250000;
    o.has_capture = true;
    o.capture_us = 200000;
    o.pos_body_m = {0.0f, 0.0f, 5.0f};
    ASSERT_EQ(est.observe(o).outcome, FuseOutcome::kInitialised);
    const float s = std::sqrt(est.covariance().var_pos_ne_m2[0] + 0.01f);  // prior + r
    o.capture_us = 200001;  // same instant: no prediction
    o.pos_body_m = {3.5f * s, 0.0f, 5.0f};
    const ObserveResult r = est.observe(o);
    EXPECT_GT(r.innovation[0].nis, 10.83f);  // between the two gates
    EXPECT_LT(r.nis_joint, 13.82f);
    EXPECT_EQ(r.fused(), mode == GateMode::kJoint) << static_cast<int>(mode);
  }
}

}  // namespace
}  // namespace perch::fw
