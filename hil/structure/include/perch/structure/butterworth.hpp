// SPDX-License-Identifier: BSD-3-Clause
// Digital Butterworth low-pass filter as a cascade of biquads (bilinear transform with
// pre-warped cutoff). Order 2M has M sections with quality factors
//   Q_m = 1 / (2 sin(pi (2m + 1) / (4M))),   m = 0..M-1,
// and each section, with K = tan(pi f_c / f_s), is
//   b = [K^2, 2K^2, K^2] / n,  a = [1, 2(K^2 - 1) / n, (1 - K/Q + K^2) / n],
//   n = 1 + K/Q + K^2.
// Unity gain at DC, -3 dB at f_c. Used for the band limit of the ambient load and for the
// sensor's anti-alias filter.
#pragma once

#include <vector>

namespace perch::structure {

class ButterworthLowPass {
 public:
  /// order must be even and >= 2; 0 < cutoff_hz < sample_rate_hz / 2.
  ButterworthLowPass(int order, double cutoff_hz, double sample_rate_hz);

  double filter(double x);

 private:
  struct Section {
    double b0, b1, b2, a1, a2;
    double z1 = 0.0, z2 = 0.0;  // transposed direct form II
  };
  std::vector<Section> sections_;
};

}  // namespace perch::structure
