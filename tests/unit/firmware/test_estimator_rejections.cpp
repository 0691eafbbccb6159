// SPDX-License-Identifier: BSD-3-Clause
// The estimator's bookkeeping: every rejection reason, initialisation,
// timeout, lag fallback, and equality of the constant-time late fusion with a
// textbook tick-by-tick re-propagation through a buffer of states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "perch/fw/estimator.hpp"

namespace perch::fw {
namespace {

constexpr uint64_t kTickUs = 2500;

NavSample level_nav(uint64_t t_us, Vec3f vel = {}, Vec3f pos = {0, 0, -5}) {
  NavSample n;
  n.time_us = t_us;
  n.vel_ned_mps = vel;
  n.pos_ned_m = pos;
  return n;
}

Observation obs_at(uint64_t arrival_us, uint64_t capture_us, Vec3f pos_body) {
  Observation o;
  o.arrival_us = arrival_us;
  o.has_capture = true;
  o.capture_us = capture_us;
  o.pos_body_m = pos_body;
  return o;
}

class FwEstimatorTest : public ::testing::Test {
 protected:
  void run_to(uint64_t t_us) {
    while (now_us_ < t_us) {
      now_us_ += kTickUs;
      ASSERT_TRUE(est_.push_nav(level_nav(now_us_)));
    }
  }
  Estimator<> est_;
  uint64_t now_us_ = 1000000;
};

TEST_F(FwEstimatorTest, InitialisesOnFirstObservationAndCountsEveryRejectionReason) {
  EXPECT_EQ(est_.observe(obs_at(900000, 890000, {1, 0, 5})).reason, RejectReason::kNoNavData);
  run_to(1400000);
  const ObserveResult first = est_.observe(obs_at(1400000, 1350000, {1.0f, -0.5f, 5.0f}));
  EXPECT_EQ(first.outcome, FuseOutcome::kInitialised);
  EXPECT_EQ(first.fused_at_us, 1350000u);
  Estimate e = est_.estimate();
  EXPECT_TRUE(e.valid);
  EXPECT_NEAR(e.pos_rel_ne_m.x, 1.0f, 1e-6f);
  EXPECT_NEAR(e.pos_rel_ne_m.y, -0.5f, 1e-6f);
  EXPECT_NEAR(e.pos_rel_d_m, 5.0f, 1e-6f);

  Observation nan_obs = obs_at(1400000, 1360000, {NAN, 0, 5});
  EXPECT_EQ(est_.observe(nan_obs).reason, RejectReason::kBadValue);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1400001, {1, 0, 5})).reason, RejectReason::kFromFuture);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1400000 - 250000, {1, 0, 5})).reason,
            RejectReason::kTooOld);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1400000 - 210000, {1, 0, 5})).reason,
            RejectReason::kStale);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1340000, {1, 0, 5})).reason, RejectReason::kOutOfOrder);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1350000, {1, 0, 5})).reason, RejectReason::kOutOfOrder);
  EXPECT_EQ(est_.observe(obs_at(1400000, 1370000, {3, 0, 5})).reason, RejectReason::kOutlier);
  EXPECT_TRUE(est_.observe(obs_at(1400000, 1380000, {1.01f, -0.5f, 5})).fused());

  const EstimatorHealth& h = est_.health();
  EXPECT_EQ(h.observations, 10u);
  EXPECT_EQ(h.fused, 2u);
  EXPECT_EQ(h.resets, 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kNoNavData)], 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kBadValue)], 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kFromFuture)], 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kTooOld)], 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kStale)], 1u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kOutOfOrder)], 2u);
  EXPECT_EQ(h.rejected[static_cast<size_t>(RejectReason::kOutlier)], 1u);
  EXPECT_EQ(h.last_reject, RejectReason::kOutlier);
}

TEST_F(FwEstimatorTest, CaptureAfterArrivalIsFromTheFuture) {
  run_to(1100000);
  EXPECT_EQ(est_.observe(obs_at(1090000, 1095000, {1, 0, 5})).reason, RejectReason::kFromFuture);
}

TEST_F(FwEstimatorTest, NavSamplesMustBeFiniteAndIncreasing) {
  run_to(1010000);
  EXPECT_FALSE(est_.push_nav(level_nav(1010000)));
  NavSample bad = level_nav(1020000);
  bad.vel_ned_mps.x = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(est_.push_nav(bad));
  EXPECT_EQ(est_.health().nav_rejected, 2u);
}

TEST_F(FwEstimatorTest, MissingCaptureTimeFallsBackToFixedLag) {
  run_to(1200000);
  Observation o = obs_at(1200000, 0, {1, 0, 5});
  o.has_capture = false;
  const ObserveResult r = est_.observe(o);
  EXPECT_TRUE(r.fused());
  EXPECT_EQ(r.fused_at_us, 1200000u - 80000u);
  EXPECT_EQ(est_.health().lag_fallbacks, 1u);
}

TEST_F(FwEstimatorTest, TimesOutAndReinitialises) {
  run_to(1200000);
  ASSERT_TRUE(est_.observe(obs_at(1200000, 1150000, {1, 0, 5})).fused());
  run_to(1150000 + 1500000);
  EXPECT_TRUE(est_.estimate().valid);
  run_to(1150000 + 1500000 + kTickUs);
  EXPECT_FALSE(est_.estimate().valid);
  const ObserveResult r = est_.observe(obs_at(now_us_, now_us_ - 50000, {2, 0, 5}));
  EXPECT_EQ(r.outcome, FuseOutcome::kInitialised);
  EXPECT_EQ(est_.health().resets, 2u);
  EXPECT_NEAR(est_.estimate().pos_rel_ne_m.x, 2.0f, 1e-6f);
}

TEST_F(FwEstimatorTest, AnglesAndDistanceGiveTheSamePositionAsXyz) {
  run_to(1200000);
  Observation o = obs_at(1200000, 1150000, {});
  o.has_position = false;
  // Target 1 m forward, 0.5 m right, 4 m below the camera.
  o.angle_x_rad = std::atan2(0.5f, 4.0f);   // image x = body y
  o.angle_y_rad = std::atan2(-1.0f, 4.0f);  // image y = -body x
  o.distance_m = std::sqrt(1.0f + 0.25f + 16.0f);
  ASSERT_TRUE(est_.observe(o).fused());
  EXPECT_NEAR(est_.estimate().pos_rel_ne_m.x, 1.0f, 1e-5f);
  EXPECT_NEAR(est_.estimate().pos_rel_ne_m.y, 0.5f, 1e-5f);
}

// Reference: the textbook scheme in double precision. It keeps the filter
// state of every tick; a late observation is fused at its tick and the state
// is re-propagated tick by tick to now.
struct ReferenceFilter {
  struct S {
    double p[2], v[2], pp[2], pv[2], vv[2];
  };
  std::vector<S> states;
  std::vector<double> vel_n, vel_e;
  double q = 0.09;  // PLND_ACC_NSE 0.3: the observations below ignore the vehicle's motion
  double dt = 2.5e-3;
  void tick(double vn, double ve) {
    if (states.empty()) {
      states.push_back({});
    } else {
      S s = states.back();
      predict(s, vn - vel_n.back(), ve - vel_e.back(), vel_n.back(), vel_e.back(), vn, ve);
      states.push_back(s);
    }
    vel_n.push_back(vn);
    vel_e.push_back(ve);
  }
  void predict(S& s, double dun, double due, double un0, double ue0, double un1, double ue1) {
    const double du[2] = {dun, due}, u0[2] = {un0, ue0}, u1[2] = {un1, ue1};
    for (int a = 0; a < 2; ++a) {
      s.p[a] += s.v[a] * dt + u0[a] * dt - 0.5 * dt * (u0[a] + u1[a]);
      s.v[a] -= du[a];
      s.pp[a] += dt * (2 * s.pv[a] + dt * s.vv[a]) + q * dt * dt * dt / 3;
      s.pv[a] += dt * s.vv[a] + q * dt * dt / 2;
      s.vv[a] += q * dt;
    }
  }
  void init_at(size_t k, double zn, double ze, double r, double var_v) {
    S& s = states[k];
    const double z[2] = {zn, ze}, u[2] = {vel_n[k], vel_e[k]};
    for (int a = 0; a < 2; ++a)
      s = set(s, a, z[a], -u[a], r, var_v);
    repropagate(k);
  }
  static S set(S s, int a, double z, double v, double r, double var_v) {
    s.p[a] = z;
    s.v[a] = v;
    s.pp[a] = r;
    s.pv[a] = 0;
    s.vv[a] = var_v;
    return s;
  }
  void fuse_at(size_t k, double zn, double ze, double r) {
    S& s = states[k];
    const double z[2] = {zn, ze};
    for (int a = 0; a < 2; ++a) {
      const double sv = s.pp[a] + r, k0 = s.pp[a] / sv, k1 = s.pv[a] / sv, y = z[a] - s.p[a];
      s.p[a] += k0 * y;
      s.v[a] += k1 * y;
      const double pp = s.pp[a], pv = s.pv[a], vv = s.vv[a];
      s.pp[a] = pp - k0 * pp;
      s.pv[a] = pv - k0 * pv;
      s.vv[a] = vv - k1 * pv;
    }
    repropagate(k);
  }
  void repropagate(size_t k) {
    for (size_t j = k + 1; j < states.size(); ++j) {
      S s = states[j - 1];
      predict(s, vel_n[j] - vel_n[j - 1], vel_e[j] - vel_e[j - 1], vel_n[j - 1], vel_e[j - 1],
              vel_n[j], vel_e[j]);
      states[j] = s;
    }
  }
};

TEST(FwEstimatorLateFusion, EqualsTickByTickRepropagation) {
  EstimatorConfig cfg;
  cfg.accel_psd_m2ps3 = 0.09f;  // as ReferenceFilter::q
  Estimator<> est(cfg);
  ReferenceFilter ref;
  uint64_t t_us = 0;
  int next_obs = 40;
  std::vector<uint64_t> tick_times;
  size_t prev_kc = 0;
  for (int k = 0; k < 2000; ++k) {
    const double ts = 1e-6 * static_cast<double>(t_us);
    const float vn = static_cast<float>(1.5 * std::sin(2.0 * ts));
    const float ve = static_cast<float>(1.0 * std::cos(1.3 * ts));
    ASSERT_TRUE(est.push_nav(level_nav(t_us, {vn, ve, 0})));
    ref.tick(vn, ve);
    tick_times.push_back(t_us);
    if (k == next_obs) {
      // Captured 10..90 ticks ago (25..225 ms... within the buffer), on a tick.
      const int lag_ticks = 8 + (k * 7) % 70;
      const size_t kc = std::max(prev_kc + 1, static_cast<size_t>(k - lag_ticks));
      prev_kc = kc;
      const float zn = static_cast<float>(2.0 + 0.05 * std::sin(0.1 * k));
      const float ze = static_cast<float>(-1.0 + 0.05 * std::cos(0.1 * k));
      const ObserveResult res = est.observe(obs_at(t_us, tick_times[kc], {zn, ze, 5.0f}));
      const double zn_d = zn, ze_d = ze;
      const double sigma = 0.02 * std::sqrt(zn_d * zn_d + ze_d * ze_d + 25.0);
      const double r = sigma * sigma;
      ASSERT_TRUE(res.fused()) << to_string(res.reason) << " at tick " << k;
      if (res.outcome == FuseOutcome::kInitialised) {
        ref.init_at(kc, zn, ze, r, 0.25);
      } else {
        ref.fuse_at(kc, zn, ze, r);
      }
      next_obs += 13;  // ~30 Hz; captures kept in order
    }
    if (k > 40) {
      const Estimate e = est.estimate();
      const ReferenceFilter::S& s = ref.states.back();
      ASSERT_NEAR(e.pos_rel_ne_m.x, s.p[0], 2e-4) << "tick " << k;
      ASSERT_NEAR(e.pos_rel_ne_m.y, s.p[1], 2e-4) << "tick " << k;
      ASSERT_NEAR(e.vel_rel_ne_mps.x, s.v[0], 2e-4) << "tick " << k;
      const EstimateCovariance c = est.covariance();
      ASSERT_NEAR(c.var_pos_ne_m2[0], s.pp[0], 1e-5 + 1e-3 * s.pp[0]) << "tick " << k;
      ASSERT_NEAR(c.var_vel_ne_m2ps2[1], s.vv[1], 1e-5 + 1e-3 * s.vv[1]) << "tick " << k;
    }
    t_us += kTickUs;
  }
  EXPECT_GT(est.health().fused, 20u);
}

}  // namespace
}  // namespace perch::fw
