// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/vehicle.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {

double thrust_to_weight(const Airframe& a) {
  double t = 0;
  for (const RotorSpec& r : a.rotors)
    t += r.thrust_max_n;
  return t / (a.mass.mass_kg * kGravity_mps2);
}

double hover_command(const Airframe& a) {
  // Equal command on every rotor: Σ T_max,i · g(u) = m g with
  // g(u) = (1 − e) u + e u².
  const double f = 1.0 / thrust_to_weight(a);
  const double e = a.motor.thrust_expo;
  if (e <= 0) return f;
  return (-(1 - e) + std::sqrt((1 - e) * (1 - e) + 4 * e * f)) / (2 * e);
}

Vehicle::Vehicle(Airframe airframe, Terrain terrain, const RigidBodyState& initial)
    : airframe_(std::move(airframe)),
      terrain_(std::move(terrain)),
      rotors_(airframe_.rotors, airframe_.motor),
      state_(initial) {}

Wrench Vehicle::wrench(const RigidBodyState& s, const Eigen::Vector3d& wind_ned_mps,
                       ContactResult* contact) const {
  const Eigen::Matrix3d r_nb = s.q_ned_body.toRotationMatrix();
  const Eigen::Vector3d va = r_nb.transpose() * (s.vel_ned_mps - wind_ned_mps);
  const DragSpec& d = airframe_.drag;
  const double thrust = rotors_.total_thrust_n();
  Eigen::Vector3d f_body = rotors_.force_body_n();
  f_body -= 0.5 * d.air_density_kg_per_m3 *
            d.cd_area_body_m2.cwiseProduct(va.cwiseAbs()).cwiseProduct(va);
  f_body -= d.rotor_drag_s_per_m * thrust * Eigen::Vector3d(va.x(), va.y(), 0);
  Wrench w;
  w.force_ned_n = r_nb * f_body;
  w.torque_body_nm = rotors_.torque_body_nm() - d.rate_damping_nm_per_radps * s.rate_body_radps;
  ContactResult c = ground_contact(s, airframe_.contact, terrain_);
  w.force_ned_n += c.wrench.force_ned_n;
  w.torque_body_nm += c.wrench.torque_body_nm;
  if (contact) *contact = c;
  return w;
}

void Vehicle::step(double dt_s, const std::vector<double>& motor_command,
                   const Eigen::Vector3d& wind_ned_mps) {
  rotors_.step(dt_s, motor_command);
  state_ = rk4_step(state_, airframe_.mass, dt_s,
                    [&](const RigidBodyState& s) { return wrench(s, wind_ned_mps, nullptr); });
  ContactResult c;
  const Wrench w = wrench(state_, wind_ned_mps, &c);
  specific_force_ = state_.q_ned_body.conjugate() * (w.force_ned_n / airframe_.mass.mass_kg);
  feet_in_contact_ = c.feet_in_contact;
  normal_force_ = c.normal_force_n;
}

double Vehicle::camera_agl_m() const {
  const Eigen::Vector3d p = state_.pos_ned_m + state_.q_ned_body * airframe_.camera_pos_body_m;
  return terrain_.surface_down_m(p.x(), p.y()) - p.z();
}

double Vehicle::cg_agl_m() const {
  const Eigen::Vector3d& p = state_.pos_ned_m;
  return terrain_.surface_down_m(p.x(), p.y()) - p.z();
}

RigidBodyState Vehicle::resting(const Airframe& a, const Terrain& t, double north_m, double east_m,
                                double yaw_rad) {
  RigidBodyState s;
  s.q_ned_body = quat_from_euler_rad(0, 0, yaw_rad);
  double foot_down = 0;
  for (const Eigen::Vector3d& f : a.contact.feet_body_m)
    foot_down = std::max(foot_down, f.z());
  // Static sag: the weight shared by the feet.
  const double feet = static_cast<double>(std::max<size_t>(1, a.contact.feet_body_m.size()));
  const double sag = a.mass.mass_kg * kGravity_mps2 / (feet * a.contact.stiffness_n_per_m);
  s.pos_ned_m = {north_m, east_m, t.surface_down_m(north_m, east_m) - foot_down + sag};
  return s;
}

}  // namespace perch::sim
