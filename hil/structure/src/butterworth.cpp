// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/butterworth.hpp"

#include <cmath>
#include <stdexcept>

namespace perch::structure {

ButterworthLowPass::ButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz) {
  if (order < 2 || order % 2 != 0) {
    throw std::invalid_argument("ButterworthLowPass: order must be even and >= 2");
  }
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < sample_rate_hz / 2.0)) {
    throw std::invalid_argument("ButterworthLowPass: cutoff must be in (0, fs/2)");
  }
  constexpr double kPi = 3.14159265358979323846;
  const double k = std::tan(kPi * cutoff_hz / sample_rate_hz);
  const int sections = order / 2;
  for (int m = 0; m < sections; ++m) {
    const double q = 1.0 / (2.0 * std::sin(kPi * (2.0 * m + 1.0) / (2.0 * order)));
    const double n = 1.0 + k / q + k * k;
    Section s{};
    s.b0 = k * k / n;
    s.b1 = 2.0 * s.b0;
    s.b2 = s.b0;
    s.a1 = 2.0 * (k * k - 1.0) / n;
    s.a2 = (1.0 - k / q + k * k) / n;
    sections_.push_back(s);
  }
}

double ButterworthLowPass::filter(double x) {
  for (Section& s : sections_) {
    const double y = s.b0 * x + s.z1;
    s.z1 = s.b1 * x - s.a1 * y + s.z2;
    s.z2 = s.b2 * x - s.a2 * y;
    x = y;
  }
  return x;
}

}  // namespace perch::structure
