// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/rotor.hpp"

#include <algorithm>
#include <cmath>

namespace perch::sim {

RotorSet::RotorSet(std::vector<RotorSpec> rotors, MotorModel model)
    : rotors_(std::move(rotors)), model_(model), speed_norm_(rotors_.size(), 0.0) {}

double RotorSet::steady_thrust_n(size_t i, double u) const {
  const double e = model_.thrust_expo;
  return rotors_[i].thrust_max_n * ((1 - e) * u + e * u * u);
}

void RotorSet::step(double dt_s, const std::vector<double>& command) {
  const double a = std::exp(-dt_s / model_.time_constant_s);
  for (size_t i = 0; i < rotors_.size(); ++i) {
    double u = i < command.size() ? command[i] : 0.0;
    if (!(u >= 0.0 && u <= 1.0)) {
      ++saturated_;
      u = std::isnan(u) ? 0.0 : std::clamp(u, 0.0, 1.0);
    }
    const double n_ss = std::sqrt(steady_thrust_n(i, u) / rotors_[i].thrust_max_n);
    speed_norm_[i] = n_ss + (speed_norm_[i] - n_ss) * a;
  }
}

void RotorSet::stop() {
  std::fill(speed_norm_.begin(), speed_norm_.end(), 0.0);
}

double RotorSet::thrust_n(size_t i) const {
  return rotors_[i].thrust_max_n * speed_norm_[i] * speed_norm_[i];
}

double RotorSet::total_thrust_n() const {
  double t = 0;
  for (size_t i = 0; i < rotors_.size(); ++i)
    t += thrust_n(i);
  return t;
}

Eigen::Vector3d RotorSet::force_body_n() const {
  return {0, 0, -total_thrust_n()};
}

Eigen::Vector3d RotorSet::torque_body_nm() const {
  Eigen::Vector3d tau = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < rotors_.size(); ++i) {
    const double t = thrust_n(i);
    tau += rotors_[i].pos_body_m.cross(Eigen::Vector3d(0, 0, -t));
    tau.z() +=
        static_cast<double>(static_cast<int>(rotors_[i].spin)) * rotors_[i].torque_per_thrust_m * t;
  }
  return tau;
}

}  // namespace perch::sim
