// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/fdd.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace perch::modal {

SingularSpectrum decompose(const CrossSpectrum& spectrum) {
  SingularSpectrum out;
  out.freq_hz = spectrum.freq_hz;
  const auto lines = static_cast<Eigen::Index>(spectrum.csd.size());
  const Eigen::Index ch = lines > 0 ? spectrum.csd.front().rows() : 0;
  out.sv.resize(lines, ch);
  out.u1.resize(ch, lines);
  for (Eigen::Index m = 0; m < lines; ++m) {
    const Eigen::JacobiSVD<Eigen::MatrixXcd> svd(spectrum.csd[static_cast<size_t>(m)],
                                                 Eigen::ComputeFullU);
    out.sv.row(m) = svd.singularValues().transpose();
    out.u1.col(m) = svd.matrixU().col(0);
  }
  return out;
}

double refine_peak_hz(const std::vector<double>& f, const Eigen::VectorXd& s1, int m) {
  const auto last = static_cast<int>(s1.size()) - 1;
  if (m <= 0 || m >= last) return f[static_cast<size_t>(m)];
  const double a = std::log(std::max(s1(m - 1), 1e-300));
  const double b = std::log(std::max(s1(m), 1e-300));
  const double c = std::log(std::max(s1(m + 1), 1e-300));
  const double den = a - 2.0 * b + c;
  if (!(den < 0.0)) return f[static_cast<size_t>(m)];
  const double delta = std::clamp(0.5 * (a - c) / den, -0.5, 0.5);
  return f[static_cast<size_t>(m)] + delta * (f[1] - f[0]);
}

int local_peak_line(const std::vector<double>& f, const Eigen::VectorXd& s1, double around_hz,
                    double half_width_hz) {
  int best = -1;
  for (int m = 0; m < static_cast<int>(s1.size()); ++m) {
    if (std::abs(f[static_cast<size_t>(m)] - around_hz) > half_width_hz) continue;
    if (best < 0 || s1(m) > s1(best)) best = m;
  }
  return best;
}

std::vector<Peak> pick_peaks(const std::vector<double>& f, const Eigen::VectorXd& s1,
                             const PeakOptions& o) {
  std::vector<Peak> peaks;
  const int n = static_cast<int>(s1.size());
  int lo = 0, hi = n - 1;
  while (lo < n && f[static_cast<size_t>(lo)] < o.f_min_hz)
    ++lo;
  while (hi >= 0 && f[static_cast<size_t>(hi)] > o.f_max_hz)
    --hi;
  if (lo > hi) return peaks;

  if (!o.bands_hz.empty()) {
    for (const auto& [a, b] : o.bands_hz) {
      const int m = local_peak_line(f, s1, 0.5 * (a + b), 0.5 * (b - a));
      if (m < 0) continue;
      peaks.push_back({m, refine_peak_hz(f, s1, m), s1(m), 0.0});
    }
  } else {
    for (int m = std::max(lo, 1); m <= std::min(hi, n - 2); ++m) {
      if (!(s1(m) > s1(m - 1) && s1(m) >= s1(m + 1))) continue;
      // Prominence: walk each side until a higher line or the edge, tracking the minimum.
      double left_min = s1(m), right_min = s1(m);
      for (int k = m - 1; k >= lo && s1(k) <= s1(m); --k)
        left_min = std::min(left_min, s1(k));
      for (int k = m + 1; k <= hi && s1(k) <= s1(m); ++k)
        right_min = std::min(right_min, s1(k));
      const double base = std::max(left_min, right_min);
      const double prominence_db = 10.0 * std::log10(s1(m) / std::max(base, 1e-300));
      if (prominence_db < o.min_prominence_db) continue;
      peaks.push_back({m, refine_peak_hz(f, s1, m), s1(m), prominence_db});
    }
    std::sort(peaks.begin(), peaks.end(), [](const Peak& a, const Peak& b) { return a.s1 > b.s1; });
    if (o.max_modes > 0 && static_cast<int>(peaks.size()) > o.max_modes) {
      peaks.resize(static_cast<size_t>(o.max_modes));
    }
  }
  std::sort(peaks.begin(), peaks.end(),
            [](const Peak& a, const Peak& b) { return a.freq_hz < b.freq_hz; });
  return peaks;
}

Damping half_power_damping(const std::vector<double>& f, const Eigen::VectorXd& s1, int m,
                           double peak_hz) {
  Damping d;
  const double half = 0.5 * s1(m);
  const int n = static_cast<int>(s1.size());
  // Walk out to the first line below half power; give up on a higher line (another peak) or
  // beyond 25 % of the peak frequency.
  const double reach_hz = 0.25 * peak_hz;
  const double fm = f[static_cast<size_t>(m)];
  int k = m;
  while (s1(k) > half) {
    if (k == 0 || s1(k - 1) > s1(m) || fm - f[static_cast<size_t>(k - 1)] > reach_hz) return d;
    --k;
  }
  const double f_lo =
      f[static_cast<size_t>(k)] + (half - s1(k)) / (s1(k + 1) - s1(k)) *
                                      (f[static_cast<size_t>(k + 1)] - f[static_cast<size_t>(k)]);
  k = m;
  while (s1(k) > half) {
    if (k == n - 1 || s1(k + 1) > s1(m) || f[static_cast<size_t>(k + 1)] - fm > reach_hz) return d;
    ++k;
  }
  const double f_hi = f[static_cast<size_t>(k - 1)] +
                      (s1(k - 1) - half) / (s1(k - 1) - s1(k)) *
                          (f[static_cast<size_t>(k)] - f[static_cast<size_t>(k - 1)]);
  d.ok = true;
  d.f_lo_hz = f_lo;
  d.f_hi_hz = f_hi;
  d.ratio = (f_hi - f_lo) / (2.0 * peak_hz);
  return d;
}

SdofFit fit_sdof_bell(const std::vector<double>& f, const Eigen::VectorXd& s1, double centre_hz,
                      double half_width_hz) {
  SdofFit fit;
  std::vector<int> lines;
  for (int m = 0; m < static_cast<int>(s1.size()); ++m) {
    const double fm = f[static_cast<size_t>(m)];
    if (fm > 0.0 && std::abs(fm - centre_hz) <= half_width_hz && s1(m) > 0.0) lines.push_back(m);
  }
  if (lines.size() < 5) return fit;
  // Frequencies scaled by the centre for conditioning: x = (f / f_c)^2.
  Eigen::MatrixXd a(static_cast<Eigen::Index>(lines.size()), 3);
  Eigen::VectorXd rhs = Eigen::VectorXd::Ones(a.rows());
  for (size_t i = 0; i < lines.size(); ++i) {
    const double x = std::pow(f[static_cast<size_t>(lines[i])] / centre_hz, 2);
    const double s = s1(lines[i]);
    a.row(static_cast<Eigen::Index>(i)) << s, s / x, s / (x * x);
  }
  const Eigen::Vector3d p = a.colPivHouseholderQr().solve(rhs);
  if (!(p(0) > 0.0 && p(2) > 0.0)) return fit;
  const double fn2 = std::sqrt(p(2) / p(0));  // (f_n / f_c)^2
  const double zeta2 = (p(1) / (p(0) * fn2) + 2.0) / 4.0;
  if (!(zeta2 > 0.0 && zeta2 < 0.25)) return fit;
  fit.ok = true;
  fit.freq_hz = centre_hz * std::sqrt(fn2);
  fit.damping_ratio = std::sqrt(zeta2);
  fit.lines = static_cast<int>(lines.size());
  return fit;
}

RealShape realise(const Eigen::VectorXcd& u) {
  RealShape out;
  Eigen::Index big = 0;
  u.cwiseAbs().maxCoeff(&big);
  const std::complex<double> rot = std::polar(1.0, -std::arg(u(big)));
  const Eigen::VectorXcd r = u * rot;
  out.shape.resize(r.size());
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    out.shape(i) = r(i).real() < 0.0 ? -std::abs(r(i)) : std::abs(r(i));
  }
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    if (std::abs(r(i)) < 1e-12) continue;
    double a = std::abs(std::arg(r(i))) * kDeg;  // [0, 180]
    a = std::min(a, 180.0 - a);
    out.phase_scatter_deg = std::max(out.phase_scatter_deg, a);
  }
  return out;
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const double ab = a.dot(b);
  const double den = a.squaredNorm() * b.squaredNorm();
  return den > 0.0 ? ab * ab / den : 0.0;
}

}  // namespace perch::modal
