// SPDX-License-Identifier: BSD-3-Clause
// Independent check of the FDD: a single-degree-of-freedom oscillator under white noise has
// the closed-form displacement PSD
//   G_x(f) = G_u / ((w_n^2 - w^2)^2 + (2 zeta w_n w)^2),  w = 2 pi f,
// with G_u = 2 sigma_u^2 h the one-sided PSD of a white sequence of variance sigma_u^2 held
// over steps h, and the variance sigma_x^2 = G_u / (8 zeta w_n^3) (integral over f >= 0). Two
// channels x and 0.5 x make a rank-one CSD whose first singular value is 1.25 G_x and whose first
// singular vector is [1, 0.5] / |[1, 0.5]|.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perch/modal/fdd.hpp"
#include "perch/modal/welch.hpp"
#include "perch/structure/modal_oscillator.hpp"

namespace pm = perch::modal;

namespace {
constexpr double kPi = 3.14159265358979323846;

struct SdofData {
  double fn_hz = 10.0;
  double zeta = 0.05;
  double sigma_u = 1.0;
  double h_s = 1e-3;
  double fs_hz = 100.0;
  Eigen::MatrixXd samples;
};

SdofData simulate(double duration_s, uint64_t seed) {
  SdofData d;
  const double wn = 2.0 * kPi * d.fn_hz;
  perch::structure::ModalOscillator osc(wn, d.zeta, d.h_s);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> white(0.0, d.sigma_u);
  const int decim = static_cast<int>(std::lround(1.0 / (d.h_s * d.fs_hz)));
  const auto n = static_cast<Eigen::Index>(duration_s * d.fs_hz);
  d.samples.resize(n, 2);
  double u = white(rng);
  for (int k = 0; k < 20000; ++k) {  // settle
    const double next = white(rng);
    osc.step(u, next);
    u = next;
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    d.samples(i, 0) = osc.displacement();
    d.samples(i, 1) = 0.5 * osc.displacement();
    for (int k = 0; k < decim; ++k) {
      const double next = white(rng);
      osc.step(u, next);
      u = next;
    }
  }
  return d;
}

double closed_form_psd(const SdofData& d, double f_hz) {
  const double wn = 2.0 * kPi * d.fn_hz, w = 2.0 * kPi * f_hz;
  const double gu = 2.0 * d.sigma_u * d.sigma_u * d.h_s;
  return gu / (std::pow(wn * wn - w * w, 2) + std::pow(2.0 * d.zeta * wn * w, 2));
}
}  // namespace

TEST(WelchSdof, FirstSingularValueMatchesClosedFormPsd) {
  const SdofData d = simulate(600.0, 11);
  pm::WelchOptions o;
  o.segment_length = 1024;
  const auto csd = pm::welch_csd(d.samples, d.fs_hz, o);
  ASSERT_TRUE(csd.ok()) << csd.error();
  const pm::SingularSpectrum ss = pm::decompose(csd.value());
  // 1-Hz band averages of s1 / (1.25 G_x) over 3..25 Hz (aliasing of the displacement is
  // below 1 % there). Each band averages ~10 lines x ~116 segments: a few % scatter.
  double worst = 0.0, sum = 0.0;
  int bands = 0;
  for (double lo = 3.0; lo < 25.0; lo += 1.0, ++bands) {
    double ratio = 0.0;
    int lines = 0;
    for (size_t m = 0; m < ss.freq_hz.size(); ++m) {
      if (ss.freq_hz[m] < lo || ss.freq_hz[m] >= lo + 1.0) continue;
      ratio += ss.sv(static_cast<Eigen::Index>(m), 0) / (1.25 * closed_form_psd(d, ss.freq_hz[m]));
      ++lines;
    }
    ratio /= lines;
    worst = std::max(worst, std::abs(ratio - 1.0));
    sum += ratio;
  }
  EXPECT_LT(worst, 0.08);
  EXPECT_NEAR(sum / bands, 1.0, 0.025);
  // Rank one: the second singular value is round-off.
  EXPECT_LT(ss.sv.col(1).maxCoeff(), 1e-9 * ss.sv.col(0).maxCoeff());
  // Mode shape [1, 0.5] at the peak.
  const int peak = pm::local_peak_line(ss.freq_hz, ss.sv.col(0), 10.0, 2.0);
  const pm::RealShape shape = pm::realise(ss.u1.col(peak));
  EXPECT_NEAR(shape.shape(1) / shape.shape(0), 0.5, 1e-9);
  EXPECT_LT(shape.phase_scatter_deg, 1e-6);
}

TEST(WelchSdof, VarianceMatchesParsevalAndClosedForm) {
  const SdofData d = simulate(600.0, 12);
  pm::WelchOptions o;
  o.segment_length = 2048;
  const auto csd = pm::welch_csd(d.samples, d.fs_hz, o);
  ASSERT_TRUE(csd.ok());
  double integral = 0.0;
  for (const auto& g : csd.value().csd)
    integral += g(0, 0).real() * csd.value().resolution_hz;
  const Eigen::VectorXd x = d.samples.col(0);
  const double sample_var = (x.array() - x.mean()).square().mean();
  EXPECT_NEAR(integral / sample_var, 1.0, 0.01);
  const double wn = 2.0 * kPi * d.fn_hz;
  const double closed_var = 2.0 * d.sigma_u * d.sigma_u * d.h_s / (8.0 * d.zeta * wn * wn * wn);
  EXPECT_NEAR(sample_var / closed_var, 1.0, 0.06);
}

TEST(WelchSdof, BellFitRecoversFrequencyAndDamping) {
  // The acceleration-PSD bell model applies to displacement after multiplying by f^4.
  const SdofData d = simulate(600.0, 13);
  pm::WelchOptions o;
  o.segment_length = 2048;
  const auto csd = pm::welch_csd(d.samples, d.fs_hz, o);
  ASSERT_TRUE(csd.ok());
  const pm::SingularSpectrum ss = pm::decompose(csd.value());
  Eigen::VectorXd acc_psd = ss.sv.col(0);
  for (Eigen::Index m = 0; m < acc_psd.size(); ++m)
    acc_psd(m) *= std::pow(2.0 * kPi * ss.freq_hz[static_cast<size_t>(m)], 4);
  const pm::SdofFit fit = pm::fit_sdof_bell(ss.freq_hz, acc_psd, 10.0, 1.5 * 0.05 * 10.0);
  ASSERT_TRUE(fit.ok);
  // Statistical scatter with 28 averages over a 1-Hz-wide bell is about 0.025 Hz.
  EXPECT_NEAR(fit.freq_hz, 10.0, 0.05);
  EXPECT_NEAR(fit.damping_ratio, 0.05, 0.005);
  const int peak = pm::local_peak_line(ss.freq_hz, acc_psd, 10.0, 1.0);
  const pm::Damping hp = pm::half_power_damping(ss.freq_hz, acc_psd, peak, fit.freq_hz);
  ASSERT_TRUE(hp.ok);
  EXPECT_NEAR(hp.ratio, 0.05, 0.01);
}

TEST(WelchSdof, RefusesTooShortARecord) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Zero(3000, 2);
  pm::WelchOptions o;
  o.segment_length = 2048;
  const auto csd = pm::welch_csd(x, 100.0, o);
  ASSERT_FALSE(csd.ok());
  EXPECT_NE(csd.error().find("too short"), std::string::npos);
}
