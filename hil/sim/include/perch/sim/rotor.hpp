// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Rotors: geometry, thrust curve, first-order motor lag, reaction torque.
//
// A motor takes a normalised command u in [0, 1] (what an ESC receives after
// the flight controller's output stage). Its static thrust follows the
// ArduCopter thrust-curve model
//
//   T_ss(u) = T_max · ((1 − e) u + e u²)          e = thrust expo (MOT_THST_EXPO)
//
// and the rotor speed, normalised n = sqrt(T / T_max), follows a first-order
// lag n' = (n_ss − n) / τ, exact over each substep. Thrust acts along −z body
// (up) at the rotor position; the reaction torque is k_q·T about +z body for a
// rotor spinning counter-clockwise seen from above (it yaws the body
// clockwise, i.e. positive yaw in FRD), and −k_q·T for clockwise rotors.
// Commands outside [0, 1] are clamped and counted.
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace perch::sim {

enum class Spin : int8_t { ccw = 1, cw = -1 };

struct RotorSpec {
  Eigen::Vector3d pos_body_m = Eigen::Vector3d::Zero();
  Spin spin = Spin::ccw;
  double thrust_max_n = 0.0;         // static thrust at u = 1
  double torque_per_thrust_m = 0.0;  // k_q = Q / T
};

struct MotorModel {
  double time_constant_s = 0.03;
  double thrust_expo = 0.65;
};

class RotorSet {
 public:
  RotorSet(std::vector<RotorSpec> rotors, MotorModel model);

  size_t size() const { return rotors_.size(); }
  const std::vector<RotorSpec>& specs() const { return rotors_; }

  /// Advances the motor lag by dt with the commands held constant.
  void step(double dt_s, const std::vector<double>& command);
  /// Stops every rotor instantly (reset, or a crash).
  void stop();

  double thrust_n(size_t i) const;
  /// Total thrust force and torque about the CG, both in body axes.
  Eigen::Vector3d force_body_n() const;
  Eigen::Vector3d torque_body_nm() const;
  double total_thrust_n() const;

  /// Steady-state thrust for command u (no lag).
  double steady_thrust_n(size_t i, double u) const;
  uint64_t saturated_commands() const { return saturated_; }

 private:
  std::vector<RotorSpec> rotors_;
  MotorModel model_;
  std::vector<double> speed_norm_;  // n = sqrt(T / T_max)
  uint64_t saturated_ = 0;
};

}  // namespace perch::sim
