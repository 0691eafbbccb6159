// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The multirotor: rigid body + rotors + aerodynamic drag + ground contact.
//
// Forces on the vehicle (besides gravity), with v_a = R⊤(v − w) the air-
// relative velocity in body axes and T the total rotor thrust:
//   rotors:      (0, 0, −T) and the rotor torques (rotor.hpp)
//   parasitic:   −½ ρ (C_d A)_i |v_a,i| v_a,i            per body axis i
//   rotor drag:  −k_rd T (v_a,x, v_a,y, 0)               (blade flapping and
//                induced drag, linear in speed and thrust; it dominates at
//                the low speeds of a precision landing)
//   damping:     −c_ω ω                                   (aerodynamic moment)
//   contact:     ground.hpp
// The motor lag advances first over each substep, then RK4 integrates the
// body with the rotor thrusts held.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/sim/battery.hpp"
#include "perch/sim/ground.hpp"
#include "perch/sim/rigid_body.hpp"
#include "perch/sim/rotor.hpp"

namespace perch::sim {

struct DragSpec {
  Eigen::Vector3d cd_area_body_m2 = Eigen::Vector3d::Zero();
  double rotor_drag_s_per_m = 0.0;
  double rate_damping_nm_per_radps = 0.0;
  double air_density_kg_per_m3 = 1.225;
};

/// Everything that describes one airframe (see presets.hpp).
struct Airframe {
  std::string name;
  MassProperties mass;
  std::vector<RotorSpec> rotors;
  MotorModel motor;
  DragSpec drag;
  ContactSpec contact;
  /// Camera optical centre in body FRD; it looks along +z body with the image
  /// top toward the nose (DESIGN.md default mount).
  Eigen::Vector3d camera_pos_body_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d rangefinder_pos_body_m = Eigen::Vector3d::Zero();
  BatterySpec battery;
};

/// Total maximum thrust over weight.
double thrust_to_weight(const Airframe& a);
/// Steady-state hover command (same for every rotor when they are identical
/// in thrust_max; otherwise the thrust-weighted mean command).
double hover_command(const Airframe& a);

class Vehicle {
 public:
  Vehicle(Airframe airframe, Terrain terrain, const RigidBodyState& initial);

  /// Advances by dt with `motor_command` (one per rotor, [0, 1]) held.
  void step(double dt_s, const std::vector<double>& motor_command,
            const Eigen::Vector3d& wind_ned_mps);

  const RigidBodyState& state() const { return state_; }
  void set_state(const RigidBodyState& s) { state_ = s; }
  /// Specific force (non-gravity acceleration) in body axes at the end of
  /// the last step, what an ideal accelerometer at the CG reads.
  const Eigen::Vector3d& specific_force_body_mps2() const { return specific_force_; }
  int feet_in_contact() const { return feet_in_contact_; }
  double contact_normal_force_n() const { return normal_force_; }
  /// Height of the camera above the surface directly below it.
  double camera_agl_m() const;
  /// Height of the CG above the surface directly below it.
  double cg_agl_m() const;

  const Airframe& airframe() const { return airframe_; }
  const Terrain& terrain() const { return terrain_; }
  const RotorSet& rotors() const { return rotors_; }

  /// A state at rest on the surface at (north, east) with heading `yaw_rad`,
  /// feet touching (the contact sag settles within a few milliseconds).
  static RigidBodyState resting(const Airframe& a, const Terrain& t, double north_m, double east_m,
                                double yaw_rad);

 private:
  Wrench wrench(const RigidBodyState& s, const Eigen::Vector3d& wind_ned_mps,
                ContactResult* contact) const;

  Airframe airframe_;
  Terrain terrain_;
  RotorSet rotors_;
  RigidBodyState state_;
  Eigen::Vector3d specific_force_ = Eigen::Vector3d::Zero();
  int feet_in_contact_ = 0;
  double normal_force_ = 0;
};

}  // namespace perch::sim
