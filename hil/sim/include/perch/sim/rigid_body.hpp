// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// 6-DoF rigid body in local NED with body FRD axes at the centre of gravity.
//
//   p' = v                                  (NED, m)
//   v' = g e_down + F_ned / m               (F_ned: every non-gravity force)
//   q' = 1/2 q ⊗ (0, ω)                     (q rotates body vectors into NED)
//   ω' = J⁻¹ (τ − ω × J ω)                  (body FRD, rad/s; τ in body, N·m)
//
// Integrated with classical RK4; the quaternion is renormalised after each
// step. Gravity is the standard 9.80665 m/s².
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace perch::sim {

inline constexpr double kGravity_mps2 = 9.80665;

struct RigidBodyState {
  Eigen::Vector3d pos_ned_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_ned_mps = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_ned_body = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_body_radps = Eigen::Vector3d::Zero();
};

struct MassProperties {
  double mass_kg = 1.0;
  Eigen::Matrix3d inertia_body_kgm2 = Eigen::Matrix3d::Identity();
};

/// Every force except gravity, in NED, and the torque about the CG in body axes.
struct Wrench {
  Eigen::Vector3d force_ned_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_body_nm = Eigen::Vector3d::Zero();
};

struct RigidBodyDerivative {
  Eigen::Vector3d pos_dot = Eigen::Vector3d::Zero();
  Eigen::Vector3d vel_dot = Eigen::Vector3d::Zero();
  Eigen::Vector4d q_dot = Eigen::Vector4d::Zero();  // (w, x, y, z)
  Eigen::Vector3d rate_dot = Eigen::Vector3d::Zero();
};

RigidBodyDerivative derivative(const RigidBodyState& s, const MassProperties& m, const Wrench& w);

/// s + h * d, quaternion not renormalised (RK4 stages).
RigidBodyState advance(const RigidBodyState& s, const RigidBodyDerivative& d, double h);

/// One RK4 step; `wrench_of` maps a stage state to its wrench.
template <class WrenchOf>
RigidBodyState rk4_step(const RigidBodyState& s, const MassProperties& m, double h,
                        WrenchOf&& wrench_of) {
  const RigidBodyDerivative k1 = derivative(s, m, wrench_of(s));
  const RigidBodyState s2 = advance(s, k1, h / 2);
  const RigidBodyDerivative k2 = derivative(s2, m, wrench_of(s2));
  const RigidBodyState s3 = advance(s, k2, h / 2);
  const RigidBodyDerivative k3 = derivative(s3, m, wrench_of(s3));
  const RigidBodyState s4 = advance(s, k3, h);
  const RigidBodyDerivative k4 = derivative(s4, m, wrench_of(s4));
  RigidBodyDerivative sum;
  sum.pos_dot = (k1.pos_dot + 2 * k2.pos_dot + 2 * k3.pos_dot + k4.pos_dot) / 6;
  sum.vel_dot = (k1.vel_dot + 2 * k2.vel_dot + 2 * k3.vel_dot + k4.vel_dot) / 6;
  sum.q_dot = (k1.q_dot + 2 * k2.q_dot + 2 * k3.q_dot + k4.q_dot) / 6;
  sum.rate_dot = (k1.rate_dot + 2 * k2.rate_dot + 2 * k3.rate_dot + k4.rate_dot) / 6;
  RigidBodyState out = advance(s, sum, h);
  out.q_ned_body.normalize();
  return out;
}

/// Euler angles (roll, pitch, yaw; ZYX, rad) of a body-to-NED rotation.
Eigen::Vector3d euler_rpy_rad(const Eigen::Quaterniond& q_ned_body);
/// Body-to-NED rotation from ZYX Euler angles (rad).
Eigen::Quaterniond quat_from_euler_rad(double roll, double pitch, double yaw);

}  // namespace perch::sim
