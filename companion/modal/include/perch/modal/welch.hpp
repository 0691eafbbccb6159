// SPDX-License-Identifier: BSD-3-Clause
// Cross-spectral density matrix by Welch's method.
//
// Channels x_i[n], n = 0..N-1, sampled at f_s. Segments of length L start every
// L - round(overlap L) samples (K segments, the tail that does not fill a segment is
// unused). Each segment has its mean removed (optional) and is multiplied by the window w:
//   X_i^(k)[m] = sum_n w[n] x_i[n + k D] e^{-j 2 pi m n / L}          (OpenCV cv::dft)
// The one-sided CSD at f_m = m f_s / L, m = 0..L/2, in (unit)^2/Hz:
//   G_ij(f_m) = c_m / (K f_s sum_n w[n]^2) sum_k X_i^(k)[m] conj(X_j^(k)[m]),
//   c_m = 1 at m = 0 and m = L/2, else 2,
// so that sum_m G_ii(f_m) f_s / L is the variance of x_i (Parseval, up to the window's
// leakage). G is Hermitian and positive semi-definite at every line.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "perch/modal/result.hpp"

namespace perch::modal {

enum class Window { kHann, kHamming, kRectangular };

/// "hann", "hamming", "rect" -> Window; false when unknown.
bool parse_window(const std::string& name, Window* window);
const char* to_string(Window window);

struct WelchOptions {
  int segment_length = 2048;
  double overlap = 0.5;  // fraction of a segment, [0, 1)
  Window window = Window::kHann;
  bool remove_mean = true;
  int min_segments = 4;  // fewer averages than this is refused as too short a record
};

struct CrossSpectrum {
  double sample_rate_hz = 0.0;
  double resolution_hz = 0.0;
  int segments = 0;
  std::vector<double> freq_hz;        // f_m
  std::vector<Eigen::MatrixXcd> csd;  // G(f_m), channels x channels
};

/// samples: N x channels. Fails (without source/line; the caller adds them) when the record
/// gives fewer than min_segments segments or the options are out of range.
Result<CrossSpectrum> welch_csd(const Eigen::MatrixXd& samples, double sample_rate_hz,
                                const WelchOptions& options);

/// Samples needed for options.min_segments segments.
long required_samples(const WelchOptions& options);

}  // namespace perch::modal
