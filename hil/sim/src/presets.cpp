// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/presets.hpp"

#include <cmath>

namespace perch::sim {
namespace {

std::vector<RotorSpec> make_rotors(FrameType t, double arm_m, double z_top_m, double z_bottom_m,
                                   double thrust_top_n, double thrust_bottom_n, double kq_m) {
  std::vector<RotorSpec> out;
  for (const RotorLayoutEntry& e : rotor_layout(t)) {
    const double a = e.angle_deg * M_PI / 180.0;
    RotorSpec r;
    r.pos_body_m = {arm_m * std::cos(a), arm_m * std::sin(a), e.lower ? z_bottom_m : z_top_m};
    r.spin = e.spin;
    r.thrust_max_n = e.lower ? thrust_bottom_n : thrust_top_n;
    r.torque_per_thrust_m = kq_m;
    out.push_back(r);
  }
  return out;
}

ContactSpec make_contact(double mass_kg, double half_x_m, double half_y_m, double cg_height_m) {
  ContactSpec c;
  c.feet_body_m = {{half_x_m, half_y_m, cg_height_m},
                   {half_x_m, -half_y_m, cg_height_m},
                   {-half_x_m, -half_y_m, cg_height_m},
                   {-half_x_m, half_y_m, cg_height_m}};
  // 1 mm static sag under the weight; damping ratio 0.5 for the heave mode.
  const double k_total = mass_kg * kGravity_mps2 / 0.001;
  c.stiffness_n_per_m = k_total / 4;
  c.damping_n_s_per_m = 2 * 0.5 * std::sqrt(k_total * mass_kg) / 4;
  c.friction_mu = 0.6;
  c.slip_speed_mps = 0.01;
  return c;
}

}  // namespace

std::vector<RotorLayoutEntry> rotor_layout(FrameType t) {
  switch (t) {
    case FrameType::quad_x:
      return {{45, Spin::ccw, false},
              {-135, Spin::ccw, false},
              {-45, Spin::cw, false},
              {135, Spin::cw, false}};
    case FrameType::octa_quad_x:
      return {{45, Spin::ccw, false}, {-45, Spin::cw, false}, {-135, Spin::ccw, false},
              {135, Spin::cw, false}, {45, Spin::cw, true},   {-45, Spin::ccw, true},
              {-135, Spin::cw, true}, {135, Spin::ccw, true}};
  }
  return {};
}

Airframe preset_x8() {
  Airframe a;
  a.name = "x8";
  a.mass.mass_kg = 2.8;
  a.mass.inertia_body_kgm2 = Eigen::Vector3d(0.033, 0.033, 0.058).asDiagonal();
  a.rotors = make_rotors(FrameType::octa_quad_x, 0.26, -0.04, 0.03, 10.5, 10.5 * 0.85, 0.016);
  a.motor.time_constant_s = 0.05;
  a.motor.thrust_expo = 0.65;
  a.drag.cd_area_body_m2 = {0.06, 0.06, 0.15};
  a.drag.rotor_drag_s_per_m = 0.03;
  a.drag.rate_damping_nm_per_radps = 0.005;
  const double cg_height_m = 0.18;
  a.contact = make_contact(a.mass.mass_kg, 0.12, 0.14, cg_height_m);
  a.camera_pos_body_m = {0.0, 0.0, cg_height_m - 0.092};
  a.rangefinder_pos_body_m = {0.05, 0.0, cg_height_m - 0.08};
  a.battery.cells = 4;
  a.battery.capacity_mah = 10000;
  a.battery.internal_resistance_ohm = 0.015;
  a.battery.rotor_radius_m = 0.1397;  // 11" propellers
  a.battery.avionics_w = 8.0;         // flight controller, companion computer, camera
  return a;
}

Airframe preset_qav210() {
  Airframe a;
  a.name = "qav210";
  a.mass.mass_kg = 1.1;
  a.mass.inertia_body_kgm2 = Eigen::Vector3d(0.0025, 0.0028, 0.0042).asDiagonal();
  a.rotors = make_rotors(FrameType::quad_x, 0.105, -0.03, -0.03, 9.0, 9.0, 0.008);
  a.motor.time_constant_s = 0.025;
  a.motor.thrust_expo = 0.65;
  a.drag.cd_area_body_m2 = {0.02, 0.02, 0.05};
  a.drag.rotor_drag_s_per_m = 0.03;
  a.drag.rate_damping_nm_per_radps = 0.0005;
  const double cg_height_m = 0.07;
  a.contact = make_contact(a.mass.mass_kg, 0.07, 0.07, cg_height_m);
  a.camera_pos_body_m = {0.03, 0.0, cg_height_m - 0.05};
  a.rangefinder_pos_body_m = {-0.03, 0.0, cg_height_m - 0.04};
  a.battery.cells = 4;
  a.battery.capacity_mah = 1800;
  a.battery.internal_resistance_ohm = 0.03;
  a.battery.rotor_radius_m = 0.0635;  // 5" propellers
  a.battery.avionics_w = 6.0;
  return a;
}

}  // namespace perch::sim
