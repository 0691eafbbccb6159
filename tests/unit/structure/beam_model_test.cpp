// SPDX-License-Identifier: BSD-3-Clause
// Beam model and exact modal integration against closed-form results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "perch/structure/beam.hpp"
#include "perch/structure/butterworth.hpp"
#include "perch/structure/modal_oscillator.hpp"

namespace ps = perch::structure;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(BeamModel, PaperBeamFrequencies) {
  const ps::BeamProperties beam;
  EXPECT_NEAR(ps::bare_beam_frequency_hz(beam, 1), 10.72, 0.01);
  EXPECT_NEAR(ps::bare_beam_frequency_hz(beam, 2), 42.89, 0.01);
  const ps::BeamModes modes = ps::BeamModes::build(beam, 12, {});
  for (int n = 1; n <= 12; ++n) {
    EXPECT_NEAR(modes.frequency_hz(n - 1), ps::bare_beam_frequency_hz(beam, n), 1e-9 * n * n);
  }
  // Mass-normalised: psi_1 = sin(pi x / L) / sqrt(rho A L / 2).
  const double m_modal = beam.density_kgpm3 * beam.area_m2 * beam.length_m / 2.0;
  EXPECT_NEAR(modes.shape(0, beam.length_m / 2.0), 1.0 / std::sqrt(m_modal), 1e-12);
  EXPECT_NEAR(modes.shape(1, beam.length_m / 4.0), 1.0 / std::sqrt(m_modal), 1e-12);
}

TEST(BeamModel, AddedMassAtMidspanMatchesRayleighBound) {
  // One-term Rayleigh quotient: f = f_1 / sqrt(1 + 2 M / (rho A L)), an upper bound that is
  // close for mode 1. The Ritz result must be below it and within 0.5 %.
  const ps::BeamProperties beam;
  const double mass_kg = 0.5;
  const ps::BeamModes modes = ps::BeamModes::build(beam, 12, {{beam.length_m / 2.0, mass_kg}});
  const double rayleigh =
      ps::bare_beam_frequency_hz(beam, 1) /
      std::sqrt(1.0 + 2.0 * mass_kg / (beam.density_kgpm3 * beam.area_m2 * beam.length_m));
  EXPECT_LT(modes.frequency_hz(0), rayleigh);
  EXPECT_GT(modes.frequency_hz(0), 0.995 * rayleigh);
  // Mode 2 has its node at midspan: the mass does not move it.
  EXPECT_NEAR(modes.frequency_hz(1), ps::bare_beam_frequency_hz(beam, 2), 1e-6);
}

TEST(ModalOscillator, FreeDecayMatchesClosedForm) {
  const double wn = 2.0 * kPi * 10.0, zeta = 0.02, h = 1e-3;
  ps::ModalOscillator osc(wn, zeta, h);
  osc.add_impulse(1.0);  // eta'(0) = 1
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  for (int k = 1; k <= 2000; ++k) {
    osc.step(0.0, 0.0);
    const double t = k * h;
    const double exact = std::exp(-zeta * wn * t) * std::sin(wd * t) / wd;
    ASSERT_NEAR(osc.displacement(), exact, 1e-12) << "step " << k;
  }
}

TEST(ModalOscillator, RampInputIsIntegratedExactly) {
  // u(t) = t from rest: eta(t) = (t - 2 zeta / wn) / wn^2 + transient; checked against the
  // closed-form solution of eta'' + 2 zeta wn eta' + wn^2 eta = t, eta(0) = eta'(0) = 0.
  const double wn = 2.0 * kPi * 5.0, zeta = 0.1, h = 0.01;  // coarse step on purpose
  ps::ModalOscillator osc(wn, zeta, h);
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double c1 = 2.0 * zeta / (wn * wn * wn);
  // Particular part p(t) = t / wn^2 - 2 zeta / wn^3; homogeneous part fitted to eta(0) = 0,
  // eta'(0) = 0: e^{-zeta wn t} (A cos wd t + B sin wd t) with A = c1, B = (zeta wn A - 1/wn^2)/wd.
  const double a = c1;
  const double b = (zeta * wn * a - 1.0 / (wn * wn)) / wd;
  for (int k = 0; k < 300; ++k) {
    osc.step(k * h, (k + 1) * h);
    const double t = (k + 1) * h;
    const double exact = t / (wn * wn) - c1 +
                         std::exp(-zeta * wn * t) * (a * std::cos(wd * t) + b * std::sin(wd * t));
    ASSERT_NEAR(osc.displacement(), exact, 1e-12) << "t = " << t;
  }
}

TEST(Butterworth, UnityAtDcAndHalfPowerAtCutoff) {
  const double fs = 1000.0, fc = 45.0;
  auto gain_at = [&](double f) {
    ps::ButterworthLowPass lp(4, fc, fs);
    double peak = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double y = lp.filter(std::sin(2.0 * kPi * f * k / fs));
      if (k > 10000) peak = std::max(peak, std::abs(y));
    }
    return peak;
  };
  EXPECT_NEAR(gain_at(0.5), 1.0, 1e-3);
  EXPECT_NEAR(gain_at(fc), std::sqrt(0.5), 5e-3);
  // 4th order: |H(2 fc)| = 1 / sqrt(1 + 2^8) (bilinear warping makes it a little lower).
  EXPECT_LT(gain_at(2.0 * fc), 1.0 / std::sqrt(257.0) * 1.01);
}

// A support at midspan makes two equal spans: the first mode is each span's own first mode
// (antisymmetric), f = f_1 of a simply supported beam of length L/2 = 4 f_1(L), with the
// deflection at the support nearly zero.
TEST(BeamModel, AMidspanSupportMakesTwoSpans) {
  ps::BeamProperties beam;
  beam.support_pos_m = {beam.length_m / 2.0};
  const ps::BeamModes modes = ps::BeamModes::build(beam, 40, {});
  const double f1_ss = ps::bare_beam_frequency_hz(ps::BeamProperties{}, 1);
  EXPECT_NEAR(modes.frequency_hz(0) / (4.0 * f1_ss), 1.0, 0.01);
  double peak = 0.0;
  for (int i = 1; i < 100; ++i)
    peak = std::max(peak, std::abs(modes.shape(0, beam.length_m * i / 100.0)));
  EXPECT_LT(std::abs(modes.shape(0, beam.length_m / 2.0)) / peak, 0.01);
  // Without the support the same basis gives the bare beam back.
  EXPECT_NEAR(ps::BeamModes::build(ps::BeamProperties{}, 40, {}).frequency_hz(0), f1_ss, 1e-9);
}
