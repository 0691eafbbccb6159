// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/beam_theory.hpp"

#include <cmath>

namespace perch::modal {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double BeamTheory::frequency_hz(int n) const {
  const double k = n * kPi / length_m;
  return k * k * std::sqrt(youngs_modulus_pa * second_moment_m4 / (density_kgpm3 * area_m2)) /
         (2.0 * kPi);
}

double BeamTheory::shape(int n, double x_m) const {
  return std::sin(n * kPi * x_m / length_m);
}

int BeamTheory::nearest_mode(double f_hz, int max_n) const {
  int best = 1;
  for (int n = 2; n <= max_n; ++n) {
    if (std::abs(std::log(f_hz / frequency_hz(n))) <
        std::abs(std::log(f_hz / frequency_hz(best)))) {
      best = n;
    }
  }
  return best;
}

}  // namespace perch::modal
