// SPDX-License-Identifier: BSD-3-Clause
// Frequency Domain Decomposition (Brincker, Zhang & Andersen 2001).
//
// At each frequency line the CSD matrix is decomposed, G(f_m) = U_m S_m U_m^H (SVD; G is
// Hermitian PSD so U is unitary and S = diag(s_1 >= s_2 >= ...)). Near a well-separated mode
// r, G(f) ~ |modal response|^2 phi_r phi_r^H + noise, so s_1(f) peaks at f_r and the first
// singular vector u_1(f_r) is the mode shape phi_r at the sensors (up to a complex scale).
//
// Peak picking on s_1: in each user band the largest line; without bands, every local maximum
// whose prominence (height over the higher of the two bases, the lowest s_1 on each side
// before a higher line or the search edge) is at least min_prominence_db, the
// max_modes highest of them, returned in frequency order. The frequency is refined by a
// parabola through log s_1 at the peak line and its neighbours.
//
// Damping by the half-power bandwidth of s_1 around the peak: zeta = (f_hi - f_lo) / (2 f_r),
// with f_lo, f_hi where s_1 falls to half its peak (linear interpolation between lines). It
// is biased high by the window's resolution (about the resolution / (2 f_r)).
//
// Frequency and damping are also fitted to the whole bell of s_1 around the peak (more lines,
// so far less noise than the single highest line): the acceleration PSD of a SDOF oscillator
// under white force is S(f) = k f^4 / ((f_n^2 - f^2)^2 + (2 zeta f_n f)^2), so
//   1 / S = (1/k) (1 + (4 zeta^2 - 2) f_n^2 / f^2 + f_n^4 / f^4),
// linear in [1, 1/f^2, 1/f^4]. A weighted least-squares fit (weights S^2, i.e. relative
// residuals) over the lines within half_width of the peak gives a, b, c and
//   f_n = (c / a)^(1/4),   zeta = sqrt((b / (a f_n^2) + 2) / 4).
//
// Real mode shape from u_1: rotate by the phase of its largest component; each entry is its
// magnitude with the sign of its real part (in phase or in anti-phase with the largest). The
// magnitude, not the real part, so that a small sampling skew between nodes (a phase
// 2 pi f dt, e.g. 8 deg at 43 Hz for 0.5 ms) does not shrink the entries by cos(phase). The
// largest angle between a rotated entry and the real axis (mod 180 deg) is reported as the
// shape's phase scatter (0 for a real, classically damped mode measured in sync).
//
// MAC(a, b) = |a^H b|^2 / ((a^H a)(b^H b)).
#pragma once

#include <Eigen/Dense>
#include <utility>
#include <vector>

#include "perch/modal/welch.hpp"

namespace perch::modal {

struct SingularSpectrum {
  std::vector<double> freq_hz;
  Eigen::MatrixXd sv;   // lines x channels, descending per line
  Eigen::MatrixXcd u1;  // channels x lines
};

SingularSpectrum decompose(const CrossSpectrum& spectrum);

struct PeakOptions {
  double f_min_hz = 0.5;
  double f_max_hz = 1e9;                            // clipped to the spectrum
  std::vector<std::pair<double, double>> bands_hz;  // when non-empty: one peak per band
  int max_modes = 0;                                // 0: no limit
  double min_prominence_db = 10.0;
};

struct Peak {
  int line = 0;
  double freq_hz = 0.0;  // refined
  double s1 = 0.0;
  double prominence_db = 0.0;
};

std::vector<Peak> pick_peaks(const std::vector<double>& freq_hz, const Eigen::VectorXd& s1,
                             const PeakOptions& options);

/// Refined frequency of a local maximum at line m (parabola through log s_1).
double refine_peak_hz(const std::vector<double>& freq_hz, const Eigen::VectorXd& s1, int line);

/// The largest line of s1 within +/- half_width_hz of around_hz.
int local_peak_line(const std::vector<double>& freq_hz, const Eigen::VectorXd& s1, double around_hz,
                    double half_width_hz);

struct Damping {
  bool ok = false;
  double ratio = 0.0;
  double f_lo_hz = 0.0;
  double f_hi_hz = 0.0;
};

Damping half_power_damping(const std::vector<double>& freq_hz, const Eigen::VectorXd& s1, int line,
                           double peak_hz);

struct SdofFit {
  bool ok = false;
  double freq_hz = 0.0;
  double damping_ratio = 0.0;
  int lines = 0;
};

SdofFit fit_sdof_bell(const std::vector<double>& freq_hz, const Eigen::VectorXd& s1,
                      double centre_hz, double half_width_hz);

struct RealShape {
  Eigen::VectorXd shape;
  double phase_scatter_deg = 0.0;
};

RealShape realise(const Eigen::VectorXcd& u);

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

}  // namespace perch::modal
