// SPDX-License-Identifier: BSD-3-Clause
// Simply supported Euler–Bernoulli beam by modal superposition.
//
// Model (SI units throughout; x_m is the distance along the beam from support A):
//   EI w'''' + rho A w_tt = q(x, t),      w(0) = w(L) = w''(0) = w''(L) = 0.
// Bare-beam modes (closed form):
//   phi_k(x) = sin(k pi x / L),   omega_k = (k pi / L)^2 sqrt(EI / (rho A))  [rad/s].
// With the paper's aluminium beam (E = 6.89e10 Pa, I = 4.6785e-8 m^4,
// rho = 2.7e3 kg/m^3, A = 2.31e-3 m^2, L = 1.825 m): f_1 = 10.72 Hz, f_2 = 42.88 Hz.
//
// Point masses m_j at x_j (a landed UAV with its sensor) are added by Rayleigh–Ritz on the
// first N sine functions:
//   M = (rho A L / 2) I + sum_j m_j p(x_j) p(x_j)^T,   p(x) = [phi_1(x) ... phi_N(x)]^T,
//   K = diag(EI (k pi / L)^4 L / 2),
//   K t_i = omega_i^2 M t_i,   t_i^T M t_j = delta_ij          (mass-normalised).
// Mode i is psi_i(x) = p(x)^T t_i, in 1/sqrt(kg); the beam deflection is
//   w(x, t) = sum_i psi_i(x) eta_i(t),
//   eta_i'' + 2 zeta_i omega_i eta_i' + omega_i^2 eta_i = f_i(t) = integral psi_i q dx
//   [N/sqrt(kg)].
// Without point masses the Ritz solution is the closed form exactly.
//
// Intermediate supports (a beam continuous over several spans) at x_s are stiff vertical
// springs k_s in the same Ritz problem, K += k_s p(x_s) p(x_s)^T, with k_s far stiffer than
// the beam (default 1e4 * 48 EI / L^3, the midspan stiffness of the whole beam): the deflection
// left at a support is then below 1 % of the mode's largest with 40 sine functions (the
// sine basis cannot hold a kink exactly, so more functions are needed than for point masses).
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace perch::structure {

struct BeamProperties {
  double youngs_modulus_pa = 6.89e10;
  double second_moment_m4 = 4.6785e-8;
  double density_kgpm3 = 2.7e3;
  double area_m2 = 2.31e-3;
  double length_m = 1.825;
  std::vector<double> support_pos_m;   // intermediate supports, in (0, L)
  double support_stiffness_npm = 0.0;  // 0: 1e4 * 48 EI / L^3
};

struct PointMass {
  double pos_m = 0.0;
  double mass_kg = 0.0;
};

/// Closed-form natural frequency of the bare beam's mode n (n >= 1), in Hz.
double bare_beam_frequency_hz(const BeamProperties& beam, int n);

/// The beam's modes (bare or with point masses), lowest first.
class BeamModes {
 public:
  /// basis_size sine functions; masses may be empty. Requires basis_size >= 1.
  static BeamModes build(const BeamProperties& beam, int basis_size,
                         const std::vector<PointMass>& masses);

  int count() const { return static_cast<int>(omega_radps_.size()); }
  double omega_radps(int i) const { return omega_radps_[static_cast<size_t>(i)]; }
  double frequency_hz(int i) const;
  /// psi_i(x), mass-normalised [1/sqrt(kg)].
  double shape(int i, double x_m) const;
  /// p(x) = [sin(k pi x / L)], k = 1..N.
  Eigen::VectorXd basis_at(double x_m) const;
  /// Columns t_i: modal coordinates in the sine basis (N x N).
  const Eigen::MatrixXd& ritz_vectors() const { return ritz_; }
  const BeamProperties& properties() const { return beam_; }

 private:
  BeamProperties beam_;
  int basis_size_ = 0;
  std::vector<double> omega_radps_;
  Eigen::MatrixXd ritz_;
};

}  // namespace perch::structure
