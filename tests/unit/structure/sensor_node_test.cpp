// SPDX-License-Identifier: BSD-3-Clause
// Sensor node model: ADC, range, noise, clock offset.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "perch/structure/sensor_node.hpp"

namespace ps = perch::structure;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kG = ps::kStandardGravity_mps2;
}  // namespace

TEST(SensorNode, QuantisesTo12BitsOverTwoG) {
  ps::NodeParams p;
  p.noise_rms_g = 0.0;
  std::mt19937_64 rng(1);
  bool clipped = false;
  const double lsb_mps2 = 4.0 / 4096.0 * kG;
  EXPECT_DOUBLE_EQ(ps::digitise_mps2(0.0, p, rng, &clipped), 0.0);
  EXPECT_NEAR(ps::digitise_mps2(0.6 * lsb_mps2, p, rng, &clipped), lsb_mps2, 1e-12);
  EXPECT_NEAR(ps::digitise_mps2(0.4 * lsb_mps2, p, rng, &clipped), 0.0, 1e-12);
  EXPECT_FALSE(clipped);
  EXPECT_NEAR(ps::digitise_mps2(3.0 * kG, p, rng, &clipped), 2047 * lsb_mps2, 1e-9);
  EXPECT_TRUE(clipped);
  EXPECT_NEAR(ps::digitise_mps2(-3.0 * kG, p, rng, &clipped), -2048 * lsb_mps2, 1e-9);
  EXPECT_TRUE(clipped);
}

TEST(SensorNode, NoiseIsOneMilligRms) {
  ps::NodeParams p;
  std::mt19937_64 rng(7);
  double sum2 = 0.0;
  const int n = 100000;
  bool clipped = false;
  for (int i = 0; i < n; ++i) {
    const double a = ps::digitise_mps2(0.0, p, rng, &clipped) / kG;
    sum2 += a * a;
  }
  // 1 mg of noise plus quantisation (LSB^2 / 12 with LSB = 0.977 mg): sqrt(1 + 0.08) mg.
  EXPECT_NEAR(std::sqrt(sum2 / n) * 1e3, std::sqrt(1.0 + 0.977 * 0.977 / 12.0), 0.02);
}

TEST(SensorNode, ClockOffsetDelaysTheSamplingInstant) {
  // A 5 Hz sine through a node whose clock runs 3 ms ahead: row n holds the value at
  // t = n / f_s - 3 ms (the anti-alias filter's own delay is the same for every node, so it
  // is measured against a node with no offset).
  ps::NodeParams p;
  const double f = 5.0, fsim = 1000.0;
  ps::NodeSampler ahead(p, fsim, 0.003), on_time(p, fsim, 0.0);
  std::vector<double> a, b;
  for (int k = -2000; k < 4000; ++k) {
    const double t = k / fsim;
    const double x = std::sin(2.0 * kPi * f * t);
    ahead.push(t, x);
    on_time.push(t, x);
    if (ahead.has_sample()) a.push_back(ahead.sample_mps2());
    if (on_time.has_sample()) b.push_back(on_time.sample_mps2());
  }
  ASSERT_GT(a.size(), 300u);
  // Phase lag of `ahead` relative to `on_time` from their cross-correlation at 5 Hz.
  double re = 0.0, im = 0.0, re_b = 0.0, im_b = 0.0;
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 100; i < n; ++i) {
    const double w = 2.0 * kPi * f * static_cast<double>(i) / p.sample_rate_hz;
    re += a[i] * std::cos(w);
    im += a[i] * std::sin(w);
    re_b += b[i] * std::cos(w);
    im_b += b[i] * std::sin(w);
  }
  double lag = std::atan2(im, re) - std::atan2(im_b, re_b);
  lag = std::remainder(lag, 2.0 * kPi);
  EXPECT_NEAR(lag / (2.0 * kPi * f), 0.003, 2e-5);
}
