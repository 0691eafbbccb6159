// SPDX-License-Identifier: BSD-3-Clause
// Exact discrete-time integration of one damped modal oscillator.
//
//   eta'' + 2 zeta omega eta' + omega^2 eta = u(t)            (u in N/sqrt(kg) for a
//                                                              mass-normalised mode)
// State s = [eta, eta']^T, s' = A s + B u with A = [[0, 1], [-omega^2, -2 zeta omega]],
// B = [0, 1]^T. Over one step h the input is taken piecewise linear (first-order hold),
// u(t_k + tau) = u_k + (u_{k+1} - u_k) tau / h, which the exact solution integrates without
// truncation error:
//   s_{k+1} = Phi s_k + G0 u_k + G1 (u_{k+1} - u_k),
//   Phi = e^{A h},  G0 = int_0^h e^{A r} dr B,  G1 = (1/h) int_0^h e^{A (h - r)} r dr B.
// Phi, G0 and G1 are the blocks of exp(h [[A, B, 0], [0, 0, 1], [0, 0, 0]]) (Van Loan),
// computed once with Eigen's matrix exponential. The step is stable for any h.
// Modal acceleration: eta'' = u - omega^2 eta - 2 zeta omega eta'.
#pragma once

#include <Eigen/Dense>

namespace perch::structure {

class ModalOscillator {
 public:
  ModalOscillator(double omega_radps, double damping_ratio, double step_s);

  /// Advances one step with input u_k (at the start) and u_next (at the end).
  void step(double u_k, double u_next) {
    state_ = phi_ * state_ + g0_ * u_k + g1_ * (u_next - u_k);
  }
  /// Adds an impulse (N s / sqrt(kg)): an instantaneous change of modal velocity.
  void add_impulse(double impulse) { state_(1) += impulse; }

  double displacement() const { return state_(0); }
  double velocity() const { return state_(1); }
  /// eta'' for the current state and the input u at the same instant.
  double acceleration(double u) const {
    return u - omega_ * omega_ * state_(0) - 2.0 * zeta_ * omega_ * state_(1);
  }

 private:
  double omega_;
  double zeta_;
  Eigen::Matrix2d phi_;
  Eigen::Vector2d g0_;
  Eigen::Vector2d g1_;
  Eigen::Vector2d state_ = Eigen::Vector2d::Zero();
};

}  // namespace perch::structure
