// SPDX-License-Identifier: BSD-3-Clause
// The estimator against synthetic flights with known truth (synthetic.hpp):
// latency compensation, consistency, outliers and a moved target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "perch/fw/estimator.hpp"
#include "synthetic.hpp"

namespace perch::fw {
namespace {

struct RunStats {
  double rmse_m = 0.0;
  double mean_nis_joint = 0.0;
  double mean_nis_axis = 0.0;
  int fused = 0;
  int outliers_injected = 0;
  int outliers_rejected = 0;
  int good_rejected = 0;
  double max_tilt_deg = 0.0;
  double max_speed_mps = 0.0;
  EstimatorHealth health;
  std::vector<double> error_m;  // per tick
};

RunStats run(const test::SyntheticConfig& sim, const ParamSet& params, double warmup_s = 2.0) {
  Estimator<> est(estimator_config(params));
  const auto flight = test::make_flight(sim);
  RunStats st;
  double se = 0.0, nis = 0.0;
  int n = 0;
  for (size_t k = 0; k < flight.size(); ++k) {
    const test::SyntheticTick& t = flight[k];
    EXPECT_TRUE(est.push_nav(t.nav));
    for (size_t i = 0; i < t.arrivals.size(); ++i) {
      const ObserveResult r = est.observe(t.arrivals[i]);
      if (t.arrival_is_outlier[i]) {
        ++st.outliers_injected;
        if (r.reason == RejectReason::kOutlier) ++st.outliers_rejected;
      } else if (!r.fused()) {
        ++st.good_rejected;
      }
      if (r.outcome == FuseOutcome::kFused) {
        ++st.fused;
        nis += static_cast<double>(r.nis_joint);
      }
    }
    const Estimate e = est.estimate();
    const double en = static_cast<double>(e.pos_rel_ne_m.x) - t.truth_rel_n_m;
    const double ee = static_cast<double>(e.pos_rel_ne_m.y) - t.truth_rel_e_m;
    st.error_m.push_back(e.valid ? std::sqrt(en * en + ee * ee) : 1e9);
    if (static_cast<double>(k) * sim.tick_s >= warmup_s) {
      se += en * en + ee * ee;
      ++n;
    }
    st.max_tilt_deg = std::max(st.max_tilt_deg, t.tilt_rad * 180.0 / M_PI);
    st.max_speed_mps = std::max(st.max_speed_mps, t.speed_mps);
  }
  st.rmse_m = std::sqrt(se / n);
  st.mean_nis_joint = st.fused > 0 ? nis / st.fused : 0.0;
  st.mean_nis_axis = st.mean_nis_joint / 2.0;
  st.health = est.health();
  return st;
}

ParamSet with_mode(EstimatorMode m) {
  ParamSet p = test::synthetic_params();
  EXPECT_EQ(p.set(ParamId::kEstMode, static_cast<float>(m)), ParamError::kOk);
  return p;
}

// Default parameters (PLND_FIXED_LAG_S set to the mean latency for the fixed-lag
// variant); three seeds of 40 s are pooled. The pad's random walk (0.02) is
// below the default PLND_ACC_NSE (0.07, a navigation filter's velocity error:
// the synthetic navigation velocity is exact), so the filter is somewhat
// conservative; the ratio grows with that mismatch (firmware/README.md,
// "Why the default PLND_ACC_NSE").
TEST(FwEstimatorSynthetic, CaptureTimeFusionIsAsGoodAsZeroLatencyAndBeatsTheAlternatives) {
  double se_zero = 0, se_full = 0, se_lag = 0, se_arrival = 0;
  double max_tilt = 0, max_speed = 0;
  for (uint32_t seed : {11u, 12u, 13u}) {
    test::SyntheticConfig sim;
    sim.duration_s = 40.0;
    sim.seed = seed;
    sim.target_accel_nd = 0.02;
    test::SyntheticConfig zero = sim;
    zero.zero_latency = true;
    auto params = [&](EstimatorMode m) {
      ParamSet p = with_mode(m);
      EXPECT_EQ(p.set(ParamId::kFixedLagS, 0.085f), ParamError::kOk);  // the mean latency
      return p;
    };
    const RunStats ref = run(zero, params(EstimatorMode::kFull));
    const RunStats full = run(sim, params(EstimatorMode::kFull));
    const RunStats lag = run(sim, params(EstimatorMode::kFixedLag));
    const RunStats arrival = run(sim, params(EstimatorMode::kOnArrival));
    se_zero += ref.rmse_m * ref.rmse_m;
    se_full += full.rmse_m * full.rmse_m;
    se_lag += lag.rmse_m * lag.rmse_m;
    se_arrival += arrival.rmse_m * arrival.rmse_m;
    max_tilt = std::max(max_tilt, full.max_tilt_deg);
    max_speed = std::max(max_speed, full.max_speed_mps);
    EXPECT_GT(full.fused, 1100);
    EXPECT_NEAR(full.fused, ref.fused, 10);  // frames still in flight at the end
    EXPECT_EQ(full.health.lag_fallbacks, 0u);
  }
  const double zero = std::sqrt(se_zero / 3), full = std::sqrt(se_full / 3);
  const double lag = std::sqrt(se_lag / 3), arrival = std::sqrt(se_arrival / 3);
  std::printf(
      "[ figures  ] max tilt %.1f deg, max speed %.2f m/s, latency 20..150 ms, 30 Hz\n"
      "[ figures  ] RMSE zero-latency %.4f m, full %.4f m, fixed-lag %.4f m, on-arrival %.4f m\n"
      "[ figures  ] full/zero %.3f  fixed-lag/full %.2f  on-arrival/full %.2f\n",
      max_tilt, max_speed, zero, full, lag, arrival, full / zero, lag / full, arrival / full);
  EXPECT_GE(max_tilt, 24.0);
  EXPECT_LE(max_tilt, 26.0);
  EXPECT_GE(max_speed, 1.9);
  EXPECT_LE(max_speed, 2.0);
  EXPECT_LE(full, 1.10 * zero);
  EXPECT_GE(lag, 2.0 * full);
  EXPECT_GE(arrival, 5.0 * full);
}

TEST(FwEstimatorSynthetic, AverageNisIsCloseToItsDegreesOfFreedom) {
  test::SyntheticConfig sim;
  sim.duration_s = 60.0;
  sim.seed = 5;
  sim.target_accel_nd = 0.07;  // what the default PLND_ACC_NSE models
  const RunStats st = run(sim, test::synthetic_params());
  std::printf("[ figures  ] mean NIS joint %.3f (2 dof), per axis %.3f, %d fusions\n",
              st.mean_nis_joint, st.mean_nis_axis, st.fused);
  EXPECT_NEAR(st.mean_nis_joint, 2.0, 0.25);
  EXPECT_GT(st.fused, 1500);
}

TEST(FwEstimatorSynthetic, RejectsInjectedOneMetreOutliers) {
  test::SyntheticConfig sim;
  sim.duration_s = 40.0;
  sim.seed = 3;
  sim.outlier_probability = 0.1;
  const RunStats st = run(sim, test::synthetic_params());
  std::printf("[ figures  ] outliers rejected %d / %d, good observations rejected %d / %d\n",
              st.outliers_rejected, st.outliers_injected, st.good_rejected, st.fused);
  EXPECT_GT(st.outliers_injected, 80);
  EXPECT_EQ(st.outliers_rejected, st.outliers_injected);
  EXPECT_LE(st.good_rejected, st.fused / 100);
  EXPECT_EQ(st.health.outlier_resets, 0u);
  EXPECT_EQ(st.health.resets, 1u);
  EXPECT_LT(st.rmse_m, 0.1);
}

TEST(FwEstimatorSynthetic, RecoversFromATwoMetreTargetJumpInBoundedTime) {
  test::SyntheticConfig sim;
  sim.duration_s = 16.0;
  sim.seed = 8;
  sim.jump_at_s = 10.0;
  const RunStats st = run(sim, test::synthetic_params());
  const size_t jump_tick = static_cast<size_t>(sim.jump_at_s / sim.tick_s);
  ASSERT_LT(st.error_m[jump_tick - 1], 0.15);
  EXPECT_GT(st.error_m[jump_tick + 1], 1.5);
  size_t recovered = st.error_m.size();
  for (size_t k = jump_tick; k < st.error_m.size(); ++k) {
    bool stays = true;
    for (size_t j = k; j < std::min(st.error_m.size(), k + 400); ++j)
      stays &= st.error_m[j] < 0.15;
    if (stays) {
      recovered = k;
      break;
    }
  }
  const double recovery_s = static_cast<double>(recovered - jump_tick) * sim.tick_s;
  std::printf("[ figures  ] 2 m jump: error below 0.15 m (for good) after %.3f s\n", recovery_s);
  // Five consistent rejections at 30 Hz plus up to 150 ms of latency.
  EXPECT_LT(recovery_s, 0.5);
  EXPECT_EQ(st.health.outlier_resets, 1u);
}

}  // namespace
}  // namespace perch::fw
