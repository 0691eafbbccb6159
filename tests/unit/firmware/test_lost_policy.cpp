// SPDX-License-Identifier: BSD-3-Clause
// The target-lost policy through all its states, alone (injected time) and
// hosted in PrecLand on a synthetic flight with a 3 s blackout.
#include <gtest/gtest.h>

#include <vector>

#include "perch/fw/lost_policy.hpp"
#include "perch/fw/precland.hpp"
#include "synthetic.hpp"

namespace perch::fw {
namespace {

struct Flight {
  LostPolicy policy;
  LostPolicyConfig cfg;
  LostPolicyInput in;
  std::vector<TargetState> visited;
  void run_for(double s, float climb_mps = 0.0f) {
    for (int k = 0; k < static_cast<int>(s * 400); ++k) {
      in.now_us += 2500;
      const TargetState st = policy.update(in, cfg);
      if (policy.state() == TargetState::kRetryClimb) in.pos_d_m -= climb_mps * 0.0025f;
      if (visited.empty() || visited.back() != st) visited.push_back(st);
    }
  }
  void fuse() {
    in.has_fusion = true;
    in.last_fusion_us = in.now_us;
  }
};

TEST(FwLostPolicy, RetriesUpToTheLimitThenHolds) {
  Flight f;
  f.in.now_us = 1000000;
  f.in.pos_d_m = -6.0f;
  f.in.height_valid = true;
  f.in.height_m = 6.0f;
  f.run_for(1.0);
  EXPECT_EQ(f.policy.state(), TargetState::kSearching);
  f.fuse();
  f.run_for(0.1);
  f.in.height_valid = false;
  f.run_for(30.0, 0.5f);
  const std::vector<TargetState> expected = {TargetState::kSearching,  TargetState::kTracking,
                                             TargetState::kContinuing, TargetState::kRetryClimb,
                                             TargetState::kRetryWait,  TargetState::kRetryClimb,
                                             TargetState::kRetryWait,  TargetState::kFailsafeHold};
  EXPECT_EQ(f.visited, expected);
  EXPECT_EQ(f.policy.retries(), 2);
  EXPECT_NEAR(f.in.pos_d_m, -9.0f, 0.11f);  // two climbs of 1.5 m, each within 5 cm
  // Final: a fusion does not leave the failsafe.
  f.fuse();
  f.run_for(0.1);
  EXPECT_EQ(f.policy.state(), TargetState::kFailsafeHold);
}

TEST(FwLostPolicy, ReacquiresDuringARetryAndCanLandAsFailsafe) {
  Flight f;
  f.cfg.failsafe = FailsafeAction::kLand;
  f.cfg.retry_max = 1;
  f.in.now_us = 1000000;
  f.in.pos_d_m = -6.0f;
  f.fuse();
  f.run_for(2.0, 0.5f);
  EXPECT_EQ(f.policy.state(), TargetState::kRetryClimb);
  f.fuse();
  f.run_for(0.01);
  EXPECT_EQ(f.policy.state(), TargetState::kTracking);
  EXPECT_EQ(f.policy.retries(), 1);
  f.run_for(20.0, 0.5f);
  EXPECT_EQ(f.policy.state(), TargetState::kFailsafeLand);
}

TEST(FwLostPolicy, LossCloseToThePadLandsBlind) {
  Flight f;
  f.in.now_us = 1000000;
  f.in.height_valid = true;
  f.in.height_m = 0.3f;
  f.fuse();
  f.run_for(5.0);
  EXPECT_EQ(f.policy.state(), TargetState::kBlindLand);
  EXPECT_EQ(f.policy.retries(), 0);
}

TEST(FwLostPolicy, ThreeSecondBlackoutInFlightClimbsThenReacquires) {
  test::SyntheticConfig sim;
  sim.duration_s = 12.0;
  sim.amplitude_scale = 0.3;
  sim.blackout_from_s = 5.0;
  sim.blackout_to_s = 8.0;
  const auto flight = test::make_flight(sim);
  PrecLand<> pl;
  const ParamSet p = test::synthetic_params(sim);
  for (size_t i = 0; i < kParamCount; ++i)
    ASSERT_EQ(pl.set_param_at(i, p.get(static_cast<ParamId>(i))), ParamError::kOk);
  std::vector<TargetState> visited;
  std::vector<double> entered_s;
  bool climbed = false;
  for (size_t k = 0; k < flight.size(); ++k) {
    const test::SyntheticTick& t = flight[k];
    const PrecLandOutput& out = pl.step(t.nav, t.arrivals.data(), t.arrivals.size());
    const TargetState st = out.setpoints.state;
    if (visited.empty() || visited.back() != st) {
      visited.push_back(st);
      entered_s.push_back(static_cast<double>(k) * sim.tick_s);
    }
    if (st == TargetState::kRetryClimb) climbed |= out.setpoints.vel_d_mps < -0.4f;
  }
  const std::vector<TargetState> expected = {TargetState::kSearching, TargetState::kTracking,
                                             TargetState::kContinuing, TargetState::kRetryClimb,
                                             TargetState::kTracking};
  ASSERT_EQ(visited, expected);
  // Last frame captured just before 5.0 s: lost 0.4 s and climbing 1.0 s later.
  EXPECT_NEAR(entered_s[2], 5.0 + 0.4, 0.1);
  EXPECT_NEAR(entered_s[3], 5.0 + 1.0, 0.1);
  EXPECT_NEAR(entered_s[4], 8.0 + 0.15, 0.15);
  EXPECT_TRUE(climbed);
  EXPECT_EQ(pl.health().resets, 2u);  // timed out during the blackout, re-initialised after
  EXPECT_TRUE(pl.output().estimate.valid);
  EXPECT_EQ(pl.output().setpoints.retries, 1);
}

}  // namespace
}  // namespace perch::fw
