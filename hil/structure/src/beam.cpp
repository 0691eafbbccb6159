// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/beam.hpp"

#include <cmath>
#include <stdexcept>

namespace perch::structure {

namespace {
constexpr double kPi = 3.14159265358979323846;

double flexural_omega_radps(const BeamProperties& b, int n) {
  const double kn = n * kPi / b.length_m;
  return kn * kn *
         std::sqrt(b.youngs_modulus_pa * b.second_moment_m4 / (b.density_kgpm3 * b.area_m2));
}
}  // namespace

double bare_beam_frequency_hz(const BeamProperties& beam, int n) {
  return flexural_omega_radps(beam, n) / (2.0 * kPi);
}

BeamModes BeamModes::build(const BeamProperties& beam, int basis_size,
                           const std::vector<PointMass>& masses) {
  if (basis_size < 1) throw std::invalid_argument("BeamModes: basis_size must be >= 1");
  BeamModes m;
  m.beam_ = beam;
  m.basis_size_ = basis_size;
  const auto n = static_cast<Eigen::Index>(basis_size);
  const double modal_mass_kg = beam.density_kgpm3 * beam.area_m2 * beam.length_m / 2.0;
  Eigen::MatrixXd mass = Eigen::MatrixXd::Identity(n, n) * modal_mass_kg;
  Eigen::MatrixXd stiff = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double w = flexural_omega_radps(beam, static_cast<int>(k + 1));
    stiff(k, k) = w * w * modal_mass_kg;
  }
  const double k_support = beam.support_stiffness_npm > 0.0
                               ? beam.support_stiffness_npm
                               : 1e4 * 48.0 * beam.youngs_modulus_pa * beam.second_moment_m4 /
                                     std::pow(beam.length_m, 3);
  for (double x : beam.support_pos_m) {
    const Eigen::VectorXd p = m.basis_at(x);
    stiff += k_support * p * p.transpose();
  }
  for (const PointMass& pm : masses) {
    const Eigen::VectorXd p = m.basis_at(pm.pos_m);
    mass += pm.mass_kg * p * p.transpose();
  }
  // Generalised symmetric problem K t = w^2 M t; Eigen returns M-orthonormal vectors,
  // eigenvalues ascending.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(stiff, mass);
  m.ritz_ = solver.eigenvectors();
  m.omega_radps_.resize(static_cast<size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    m.omega_radps_[static_cast<size_t>(i)] = std::sqrt(solver.eigenvalues()(i));
    // Sign convention: the dominant sine component is positive, so that mode i of the
    // bare beam is +sin(i pi x / L) / sqrt(modal mass).
    Eigen::Index dominant = 0;
    m.ritz_.col(i).cwiseAbs().maxCoeff(&dominant);
    if (m.ritz_(dominant, i) < 0.0) m.ritz_.col(i) *= -1.0;
  }
  return m;
}

double BeamModes::frequency_hz(int i) const {
  return omega_radps(i) / (2.0 * kPi);
}

Eigen::VectorXd BeamModes::basis_at(double x_m) const {
  const auto n = static_cast<Eigen::Index>(basis_size_);
  Eigen::VectorXd p(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    p(k) = std::sin(static_cast<double>(k + 1) * kPi * x_m / beam_.length_m);
  }
  return p;
}

double BeamModes::shape(int i, double x_m) const {
  return basis_at(x_m).dot(ritz_.col(static_cast<Eigen::Index>(i)));
}

}  // namespace perch::structure
