// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/wind.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace perch::sim {
namespace {

TEST(Wind, MeanOnlyBlowsAwayFromItsDirection) {
  WindConfig c;
  c.mean_mps = 4.0;
  c.gust_mps = 4.0;      // no turbulence
  c.direction_deg = 90;  // from the east, blowing west
  Wind w(c, Rng(1));
  const Eigen::Vector3d v = w.step(0.001, 5.0);
  EXPECT_NEAR(v.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.y(), -4.0, 1e-12);
  EXPECT_NEAR(v.z(), 0.0, 1e-12);
}

TEST(Wind, DrydenIntensitiesMatchTheGustSetting) {
  WindConfig c;
  c.mean_mps = 5.4;
  c.gust_mps = 6.7;
  c.direction_deg = 0;  // from the north: along-wind is −north
  Wind w(c, Rng(3));
  const double h = 5.0, dt = 0.01;
  const int n = 400000;  // 4000 s, ≈ 600 along-wind correlation times
  double su = 0, su2 = 0, sv2 = 0, sw2 = 0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d v = w.step(dt, h);
    const double u = -v.x() - c.mean_mps;
    su += u;
    su2 += u * u;
    sv2 += v.y() * v.y();
    sw2 += v.z() * v.z();
  }
  const Eigen::Vector3d sigma = w.sigma_mps(h);
  EXPECT_NEAR(sigma.x(), gust_to_sigma(c).sigma_u_mps, 1e-12);
  EXPECT_LT(sigma.z(), sigma.x());  // vertical is weaker near the ground
  EXPECT_NEAR(su / n, 0.0, 0.1);
  EXPECT_NEAR(std::sqrt(su2 / n), sigma.x(), 0.1 * sigma.x());
  EXPECT_NEAR(std::sqrt(sv2 / n), sigma.y(), 0.1 * sigma.y());
  EXPECT_NEAR(std::sqrt(sw2 / n), sigma.z(), 0.1 * sigma.z());
}

TEST(Wind, PaperGustGivesTheDerivedIntensity) {
  WindConfig c;
  c.mean_mps = 5.4;
  c.gust_mps = 6.7;
  const GustConversion g = gust_to_sigma(c);
  // T_u = L_u(20 ft)/U = 43.8 m / 5.4 m/s = 8.1 s; τ/T_u = 0.37.
  EXPECT_NEAR(g.averaging_ratio, 0.887, 0.002);
  EXPECT_NEAR(g.upcrossing_hz, 0.0443, 0.0005);
  EXPECT_NEAR(g.peak_factor, 2.79, 0.01);
  EXPECT_NEAR(g.sigma_u_mps, 0.495, 0.002);
  c.gust_mps = c.mean_mps;
  EXPECT_EQ(gust_to_sigma(c).sigma_u_mps, 0.0);
}

// The conversion is checked against the simulated wind itself: the highest
// 3-s running mean of each 10-min record, averaged over many records, is the
// reported gust.
TEST(Wind, SimulatedRecordsPeakAtTheReportedGust) {
  WindConfig c;
  c.mean_mps = 5.4;
  c.gust_mps = 6.7;
  c.direction_deg = 0;  // along-wind speed is −north
  Wind w(c, Rng(11));
  const double dt = 0.1;
  const int per_record = static_cast<int>(c.record_s / dt);
  const int window = static_cast<int>(c.gust_duration_s / dt);
  const int records = 60;
  double sum_peaks = 0;
  std::vector<double> u(static_cast<size_t>(per_record));
  for (int r = 0; r < records; ++r) {
    for (double& x : u)
      x = -w.step(dt, c.ref_height_m).x();
    double run = 0, peak = -1e9;
    for (int i = 0; i < per_record; ++i) {
      run += u[static_cast<size_t>(i)];
      if (i >= window) run -= u[static_cast<size_t>(i - window)];
      if (i >= window - 1) peak = std::max(peak, run / window);
    }
    sum_peaks += peak;
  }
  // Expected largest value: gust within 0.1 m/s (sampling error of 60
  // records ≈ 0.03 m/s; the peak-factor formula is asymptotic in νT ≈ 27).
  EXPECT_NEAR(sum_peaks / records, c.gust_mps, 0.1);
}

TEST(Wind, AlongWindCorrelationTimeIsLOverV) {
  WindConfig c;
  c.mean_mps = 5.0;
  c.gust_mps = 7.0;
  Wind w(c, Rng(9));
  const double h = 5.0, dt = 0.05;
  // L_u at 5 m (16.4 ft): 16.4 / (0.177 + 0.000823·16.4)^1.2 ft.
  const double h_ft = h / 0.3048;
  const double l_u = h_ft / std::pow(0.177 + 0.000823 * h_ft, 1.2) * 0.3048;
  const double tau = l_u / c.mean_mps;
  const int lag = static_cast<int>(std::round(tau / dt));
  std::vector<double> u;
  for (int i = 0; i < 200000; ++i)
    u.push_back(-w.step(dt, h).x() - c.mean_mps);
  double c0 = 0, c1 = 0;
  for (size_t i = 0; i + lag < u.size(); ++i) {
    c0 += u[i] * u[i];
    c1 += u[i] * u[i + lag];
  }
  EXPECT_NEAR(c1 / c0, std::exp(-1.0), 0.07);
}

TEST(Wind, ShearProfileSlowsTheWindNearTheGround) {
  WindConfig c;
  c.mean_mps = 5.0;
  c.gust_mps = 5.0;
  c.shear_roughness_m = 0.03;
  Wind w(c, Rng(1));
  EXPECT_NEAR(-w.step(0.01, c.ref_height_m).x(), 5.0, 1e-9);
  EXPECT_LT(-w.step(0.01, 1.0).x(), 0.7 * 5.0);
}

}  // namespace
}  // namespace perch::sim
