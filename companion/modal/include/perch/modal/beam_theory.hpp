// SPDX-License-Identifier: BSD-3-Clause
// Analytical modes of a simply supported Euler–Bernoulli beam, for comparison with the
// identified ones (independent of the simulator in hil/structure):
//   f_n = (n pi / L)^2 sqrt(EI / (rho A)) / (2 pi)  [Hz],   phi_n(x) = sin(n pi x / L),
// x along the beam from support A [m]. Defaults: the paper's aluminium beam.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace perch::modal {

struct BeamTheory {
  double youngs_modulus_pa = 6.89e10;
  double second_moment_m4 = 4.6785e-8;
  double density_kgpm3 = 2.7e3;
  double area_m2 = 2.31e-3;
  double length_m = 1.825;

  double frequency_hz(int n) const;
  double shape(int n, double x_m) const;
  /// The mode n whose frequency is closest (relative) to f_hz, among 1..max_n.
  int nearest_mode(double f_hz, int max_n = 20) const;
};

}  // namespace perch::modal
