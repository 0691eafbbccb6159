// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/vehicle.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "perch/sim/presets.hpp"

namespace perch::sim {
namespace {

std::vector<double> all(const Airframe& a, double u) {
  return std::vector<double>(a.rotors.size(), u);
}

TEST(Presets, PaperNumbers) {
  const Airframe x8 = preset_x8();
  EXPECT_EQ(x8.rotors.size(), 8u);
  EXPECT_GE(x8.mass.mass_kg, 2.5);
  EXPECT_LE(x8.mass.mass_kg, 3.0);
  const Airframe q = preset_qav210();
  EXPECT_EQ(q.rotors.size(), 4u);
  EXPECT_NEAR(q.mass.mass_kg, 1.1, 1e-9);
  for (const Airframe& a : {x8, q}) {
    EXPECT_GT(thrust_to_weight(a), 2.0) << a.name;
    EXPECT_LT(thrust_to_weight(a), 4.5) << a.name;
    EXPECT_GT(hover_command(a), 0.3) << a.name;
    EXPECT_LT(hover_command(a), 0.6) << a.name;
  }
  // Camera 9.2 cm above the ground when the X8 has landed.
  Vehicle v(x8, Terrain{}, Vehicle::resting(x8, Terrain{}, 0, 0, 0));
  for (int i = 0; i < 1000; ++i)
    v.step(0.001, all(x8, 0.0), Eigen::Vector3d::Zero());
  EXPECT_NEAR(v.camera_agl_m(), 0.092, 0.0015);
}

TEST(Rotors, ThrustCurveLagAndBalancedTorque) {
  const Airframe a = preset_x8();
  RotorSet r(a.rotors, a.motor);
  EXPECT_DOUBLE_EQ(r.steady_thrust_n(0, 1.0), a.rotors[0].thrust_max_n);
  // One time constant after a step the normalised speed reaches 63 %.
  r.step(a.motor.time_constant_s, all(a, 1.0));
  EXPECT_NEAR(std::sqrt(r.thrust_n(0) / a.rotors[0].thrust_max_n), 1 - std::exp(-1.0), 1e-9);
  for (int i = 0; i < 100; ++i)
    r.step(0.01, all(a, 0.5));
  EXPECT_LT(r.torque_body_nm().norm(), 1e-9);  // equal commands: no net torque
  EXPECT_NEAR(r.total_thrust_n(), 4 * (1 + 0.85) * 10.5 * (0.35 * 0.5 + 0.65 * 0.25), 1e-6);
  r.step(0.01, {1.5, -0.1, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5});
  EXPECT_EQ(r.saturated_commands(), 2u);
}

TEST(Rotors, CcwRotorsYawTheBodyClockwise) {
  const Airframe a = preset_qav210();
  RotorSet r(a.rotors, a.motor);
  std::vector<double> u(4, 0.4);
  for (size_t i = 0; i < 4; ++i)
    if (a.rotors[i].spin == Spin::ccw) u[i] = 0.5;
  for (int i = 0; i < 100; ++i)
    r.step(0.01, u);
  const Eigen::Vector3d tau = r.torque_body_nm();
  EXPECT_GT(tau.z(), 0.0);
  EXPECT_NEAR(tau.x(), 0.0, 1e-9);
  EXPECT_NEAR(tau.y(), 0.0, 1e-9);
}

TEST(Vehicle, OpenLoopHoverAtHoverCommand) {
  for (const Airframe& a : {preset_x8(), preset_qav210()}) {
    RigidBodyState s;
    s.pos_ned_m = {0, 0, -5};
    Vehicle v(a, Terrain{}, s);
    for (int i = 0; i < 2000; ++i)
      v.step(0.0005, all(a, hover_command(a)), Eigen::Vector3d::Zero());
    // The spin-up sinks it a little; at full speed the thrust balances the
    // weight, so the sink rate stays constant (only vertical drag acts).
    const double vz_after_spinup = v.state().vel_ned_mps.z();
    EXPECT_GT(vz_after_spinup, 0.0) << a.name;
    for (int i = 0; i < 2000; ++i)
      v.step(0.0005, all(a, hover_command(a)), Eigen::Vector3d::Zero());
    EXPECT_NEAR(v.state().vel_ned_mps.z(), vz_after_spinup, 0.03) << a.name;
    EXPECT_LE(v.state().vel_ned_mps.z(), vz_after_spinup) << a.name;  // drag only slows it
    EXPECT_NEAR(v.specific_force_body_mps2().z(), -kGravity_mps2, 0.02) << a.name;
    EXPECT_LT(v.state().rate_body_radps.norm(), 1e-9) << a.name;
  }
}

TEST(Vehicle, WindDragPushesDownwindAndRotorDragDominatesAtLowSpeed) {
  const Airframe a = preset_x8();
  RigidBodyState s;
  s.pos_ned_m = {0, 0, -10};
  Vehicle v(a, Terrain{}, s);
  const Eigen::Vector3d wind(0, 3.0, 0);  // blowing toward east
  for (int i = 0; i < 400; ++i)
    v.step(0.0005, all(a, hover_command(a)), wind);
  EXPECT_GT(v.specific_force_body_mps2().y(), 0.0);
  // At 3 m/s: rotor drag k T v ≈ 0.03·27.5·3 ≈ 2.5 N > parasitic ½ρCdA v² ≈ 0.33 N.
  EXPECT_GT(v.specific_force_body_mps2().y() * a.mass.mass_kg, 1.5);
}

TEST(Vehicle, RestsOnGroundWithoutCreeping) {
  const Airframe a = preset_x8();
  Vehicle v(a, Terrain{}, Vehicle::resting(a, Terrain{}, 2, -1, 0.7));
  for (int i = 0; i < 4000; ++i)
    v.step(0.0005, all(a, 0.0), Eigen::Vector3d(3, 0, 0));
  EXPECT_EQ(v.feet_in_contact(), 4);
  EXPECT_NEAR(v.contact_normal_force_n(), a.mass.mass_kg * kGravity_mps2, 0.05);
  EXPECT_LT((v.state().pos_ned_m.head<2>() - Eigen::Vector2d(2, -1)).norm(), 0.002);
  EXPECT_NEAR(v.specific_force_body_mps2().z(), -kGravity_mps2, 0.05);
}

TEST(Vehicle, DropSettlesOnRaisedBeam) {
  const Airframe a = preset_qav210();
  Terrain t;
  t.boxes.push_back({Eigen::Vector2d(0, 0), 0.0, 10.0, 0.305, -3.0});  // beam top 3 m up
  RigidBodyState s = Vehicle::resting(a, t, 0, 0, 0);
  s.pos_ned_m.z() -= 0.3;  // dropped from 30 cm
  Vehicle v(a, t, s);
  double max_up_speed = 0;
  for (int i = 0; i < 6000; ++i) {
    v.step(0.0005, all(a, 0.0), Eigen::Vector3d::Zero());
    max_up_speed = std::max(max_up_speed, -v.state().vel_ned_mps.z());
  }
  EXPECT_EQ(v.feet_in_contact(), 4);
  EXPECT_NEAR(v.cg_agl_m(), 0.07, 0.002);
  EXPECT_LT(v.state().vel_ned_mps.norm(), 1e-3);
  EXPECT_LT(max_up_speed, 1.2);  // some rebound, no launch (impact ≈ 2.4 m/s)
}

// A vehicle beside the beam, its feet below the beam's top: the beam does
// not hold it up (before, every foot over the beam's footprint was put on the
// top with a metre of penetration and the vehicle was thrown up at 10-30 m/s).
// Its feet just on the top are held.
TEST(Vehicle, FeetBesideARaisedBeamAreNotPutOnItsTop) {
  const Airframe a = preset_qav210();
  Terrain t;
  t.boxes.push_back({Eigen::Vector2d(0, 0), 0.0, 10.0, 0.305, -3.0});
  // The CG 0.1 m east of the beam's edge, 1 m below its top: two feet reach
  // over the footprint (feet at +-0.07 m).
  RigidBodyState s;
  s.pos_ned_m = {0.0, 0.305 / 2 + 0.03, -2.0};
  const ContactResult beside = ground_contact(s, a.contact, t);
  EXPECT_EQ(beside.feet_in_contact, 0);
  EXPECT_EQ(t.support_down_m(0.0, 0.1, -2.0), 0.0);          // the ground below
  EXPECT_EQ(t.support_down_m(0.0, 0.1, -3.0 + 0.04), -3.0);  // on the top
  Vehicle v(a, t, s);
  double max_up_speed = 0;
  for (int i = 0; i < 1000; ++i) {  // 0.5 s: falls 1.2 m past the beam's side
    v.step(0.0005, all(a, 0.0), Eigen::Vector3d::Zero());
    max_up_speed = std::max(max_up_speed, -v.state().vel_ned_mps.z());
  }
  EXPECT_LT(max_up_speed, 0.01);  // never launched
  EXPECT_GT(v.state().pos_ned_m.z(), -1.0);
  // Resting on the top is unchanged (the capture depth is far above the
  // gear's compression).
  const ContactResult on_top = ground_contact(Vehicle::resting(a, t, 0, 0, 0), a.contact, t);
  EXPECT_EQ(on_top.feet_in_contact, 4);
}

}  // namespace
}  // namespace perch::sim
