// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {

RigidBodyDerivative derivative(const RigidBodyState& s, const MassProperties& m, const Wrench& w) {
  RigidBodyDerivative d;
  d.pos_dot = s.vel_ned_mps;
  d.vel_dot = w.force_ned_n / m.mass_kg + Eigen::Vector3d(0, 0, kGravity_mps2);
  const Eigen::Quaterniond omega(0, s.rate_body_radps.x(), s.rate_body_radps.y(),
                                 s.rate_body_radps.z());
  const Eigen::Quaterniond qd = s.q_ned_body * omega;
  d.q_dot = 0.5 * Eigen::Vector4d(qd.w(), qd.x(), qd.y(), qd.z());
  const Eigen::Vector3d& r = s.rate_body_radps;
  d.rate_dot =
      m.inertia_body_kgm2.inverse() * (w.torque_body_nm - r.cross(m.inertia_body_kgm2 * r));
  return d;
}

RigidBodyState advance(const RigidBodyState& s, const RigidBodyDerivative& d, double h) {
  RigidBodyState o;
  o.pos_ned_m = s.pos_ned_m + h * d.pos_dot;
  o.vel_ned_mps = s.vel_ned_mps + h * d.vel_dot;
  o.q_ned_body =
      Eigen::Quaterniond(s.q_ned_body.w() + h * d.q_dot(0), s.q_ned_body.x() + h * d.q_dot(1),
                         s.q_ned_body.y() + h * d.q_dot(2), s.q_ned_body.z() + h * d.q_dot(3));
  o.rate_body_radps = s.rate_body_radps + h * d.rate_dot;
  return o;
}

Eigen::Vector3d euler_rpy_rad(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  const double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double sp = std::clamp(2 * (w * y - z * x), -1.0, 1.0);
  const double pitch = std::asin(sp);
  const double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

Eigen::Quaterniond quat_from_euler_rad(double roll, double pitch, double yaw) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()));
}

}  // namespace perch::sim
