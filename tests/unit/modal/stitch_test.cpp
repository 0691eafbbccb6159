// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <cmath>

#include "perch/modal/stitch.hpp"

namespace pm = perch::modal;

namespace {
pm::SetupShape shape(int setup, std::vector<int> locations, std::vector<double> values,
                     double modal_amplitude = 0.0, std::vector<double> stderr_values = {},
                     double log_amplitude_stderr = 0.0) {
  pm::SetupShape s;
  s.setup = setup;
  s.locations = std::move(locations);
  s.shape = Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
  s.modal_amplitude = modal_amplitude;
  s.log_amplitude_stderr = log_amplitude_stderr;
  s.stderr_ = Eigen::Map<Eigen::VectorXd>(stderr_values.data(),
                                          static_cast<Eigen::Index>(stderr_values.size()));
  return s;
}
}  // namespace

TEST(Stitch, RecoversAGlobalShapeFromScaledFlippedSetups) {
  // Global shape at locations 1..3: [0.7, 1.0, 0.7]; setup 2 measured with scale -2.5.
  const pm::SetupShape s1 = shape(1, {1, 2}, {0.35, 0.5});
  const pm::SetupShape s2 = shape(2, {3, 2}, {-1.75, -2.5});
  const auto st = pm::stitch({s1, s2});
  ASSERT_TRUE(st.ok()) << st.error();
  ASSERT_EQ(st.value().locations, (std::vector<int>{1, 2, 3}));
  EXPECT_NEAR(st.value().shape(0), 0.7, 1e-12);
  EXPECT_NEAR(st.value().shape(1), 1.0, 1e-12);
  EXPECT_NEAR(st.value().shape(2), 0.7, 1e-12);
  EXPECT_FALSE(st.value().weak_reference[1]);
}

TEST(Stitch, ChainsThroughSeveralSetupsInAnyOrder) {
  const pm::SetupShape a = shape(1, {1, 2}, {1.0, 2.0});
  const pm::SetupShape c = shape(3, {3, 4}, {6.0, 8.0});  // needs b first
  const pm::SetupShape b = shape(2, {2, 3}, {-4.0, -6.0});
  const auto st = pm::stitch({a, c, b});
  ASSERT_TRUE(st.ok()) << st.error();
  // Global: [1, 2, 3, 4] / 4.
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(st.value().shape(i), (i + 1) / 4.0, 1e-12);
}

TEST(Stitch, FlagsAReferenceAtANode) {
  const pm::SetupShape s1 = shape(1, {1, 2}, {1.0, 0.02});
  const pm::SetupShape s2 = shape(2, {3, 2}, {-1.0, 0.03});
  const auto st = pm::stitch({s1, s2});
  ASSERT_TRUE(st.ok());
  EXPECT_TRUE(st.value().weak_reference[1]);
  EXPECT_NEAR(st.value().reference_strength[1], 0.03, 1e-12);
}

TEST(Stitch, RefusesDisjointSetups) {
  const pm::SetupShape s1 = shape(1, {1, 2}, {1.0, 0.5});
  const pm::SetupShape s2 = shape(2, {3, 4}, {1.0, 0.5});
  const auto st = pm::stitch({s1, s2});
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.error(), "setup 2 shares no location with the other setups");
}

TEST(Stitch, WeakReferenceFallsBackToModalPowerWithoutItsStandardError) {
  // Global [1, 0.02, -1]: the reference (location 2) is near a node. Absolute shapes:
  // setup 1 [1, 0.02] * 3 (modal RMS 3 * norm), setup 2 [-1, 0.02] * 3 with its entries
  // measured as [0.5, -0.01] (scale -1/6) but its modal RMS gives the absolute size.
  const double norm = std::sqrt(1.0 + 0.02 * 0.02);
  const pm::SetupShape s1 = shape(1, {1, 2}, {1.0, 0.02}, 3.0 * norm, {0.001, 0.001});
  const pm::SetupShape s2 = shape(2, {3, 2}, {0.5, -0.01}, 3.0 * norm, {0.0005, 0.0005});
  const auto st = pm::stitch({s1, s2});
  ASSERT_TRUE(st.ok());
  EXPECT_TRUE(st.value().weak_reference[1]);
  EXPECT_EQ(st.value().method[1], pm::ScaleMethod::kModalPower);
  EXPECT_FALSE(st.value().sign_undetermined[1]);
  EXPECT_NEAR(st.value().shape(2), -1.0, 1e-12);
  EXPECT_NEAR(st.value().shape(1), 0.02, 1e-12);
}

TEST(Stitch, ReferenceWithinNoiseLeavesTheSignUndetermined) {
  const pm::SetupShape s1 = shape(1, {1, 2}, {1.0, 0.002}, 1.0, {0.001, 0.003});
  const pm::SetupShape s2 = shape(2, {3, 2}, {1.0, 0.004}, 1.0, {0.001, 0.003});
  const auto st = pm::stitch({s1, s2});
  ASSERT_TRUE(st.ok());
  EXPECT_TRUE(st.value().sign_undetermined[1]);
}

namespace {
// Global [1, 0.1, -1]; setup 2 measured [1, -0.102] at locations 3, 2 (its reference entry 2 %
// off), modal amplitudes that make the power scale 1.01.
struct Combined {
  pm::StitchedShape st;
  double c_ref = 0.0, c_pow = 0.0, w_ref = 0.0, w_pow = 0.0;
};
Combined combine_case(double se_reference) {
  const std::vector<double> phi1 = {1.0, 0.1}, phi2 = {1.0, -0.102};
  const double n1 = std::hypot(phi1[0], phi1[1]), n2 = std::hypot(phi2[0], phi2[1]);
  const pm::SetupShape s1 = shape(1, {1, 2}, phi1, 2.0 * n1, {0.0, 0.001}, 0.01);
  const pm::SetupShape s2 = shape(2, {3, 2}, phi2, 2.0 * 1.01 * n2, {0.0, se_reference}, 0.01);
  const auto st = pm::stitch({s1, s2});
  EXPECT_TRUE(st.ok());
  Combined c;
  c.st = st.value();
  // Independent evaluation of stitch.hpp's formulas for one reference location.
  const double g = 0.1, p = -0.102;
  c.c_ref = g / p;
  const double var_ref =
      (std::pow(p * 0.001, 2) + std::pow((g - 2.0 * c.c_ref * p) * se_reference, 2)) /
      std::pow(p, 4) / (c.c_ref * c.c_ref);
  c.w_ref = 1.0 / var_ref;
  c.c_pow = -1.01;
  c.w_pow = 1.0 / (2.0 * 0.01 * 0.01);
  return c;
}
}  // namespace

TEST(Stitch, CombinesReferenceAndPowerScalesByInverseVariance) {
  const Combined c = combine_case(0.002);
  const pm::StitchedShape& st = c.st;
  EXPECT_EQ(st.method[1], pm::ScaleMethod::kCombined);
  EXPECT_NEAR(st.reference_scale[1], c.c_ref, 1e-12);
  EXPECT_NEAR(st.power_scale[1], c.c_pow, 1e-12);
  const double expected = -std::exp((c.w_ref * std::log(-c.c_ref) + c.w_pow * std::log(-c.c_pow)) /
                                    (c.w_ref + c.w_pow));
  EXPECT_NEAR(st.scale[1], expected, 1e-12);
  EXPECT_NEAR(st.reference_weight[1], c.w_ref / (c.w_ref + c.w_pow), 1e-12);
  EXPECT_NEAR(st.scale_rel_stderr[1], 1.0 / std::sqrt(c.w_ref + c.w_pow), 1e-12);
  // Between the two estimates, and nearer the one with the smaller variance.
  EXPECT_GT(-st.scale[1], -c.c_ref);
  EXPECT_LT(-st.scale[1], -c.c_pow);
  EXPECT_FALSE(st.sign_undetermined[1]);
  EXPECT_NEAR(st.shape(2) / st.shape(0), st.scale[1], 1e-12);
}

TEST(Stitch, ANoisierReferenceHandsTheScaleToThePower) {
  const Combined precise = combine_case(0.0005);
  const Combined noisy = combine_case(0.02);
  EXPECT_GT(precise.st.reference_weight[1], 0.5);
  EXPECT_LT(noisy.st.reference_weight[1], 0.05);
  EXPECT_LT(std::abs(noisy.st.scale[1] - noisy.c_pow),
            std::abs(precise.st.scale[1] - precise.c_pow));
}
