// SPDX-License-Identifier: BSD-3-Clause
// Mission core: the nominal sequence and the preflight checks. Driven by the kinematic fake
// flight controller on a fake clock (mission_flight.hpp; no sleeping).
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "mission_flight.hpp"

namespace perch::mission {
namespace {

using testing::copter_with_pads;
using testing::FakeCopter;
using testing::FakePad;
using testing::start;
using testing::states_visited;
using testing::step_until;
using testing::three_pads;
using MissionSequence = testing::MissionFlight;

TEST_F(MissionSequence, StaysIdleUntilStarted) {
  Mission& m = build();
  for (int i = 0; i < 100; ++i)
    fc.step(m);
  EXPECT_EQ(m.state(), State::kIdle);
  EXPECT_TRUE(fc.all_intents.empty());
}

TEST_F(MissionSequence, VisitsEveryPadInOrderThenReturnsHome) {
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
  ASSERT_EQ(m.outcomes().size(), 3U);
  std::uint64_t previous_landing_us = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    const LocationOutcome& o = m.outcomes()[i];
    EXPECT_EQ(o.result, LocationOutcome::Result::kLanded) << i << ": " << o.reason;
    ASSERT_TRUE(o.touchdown_ned_m.has_value());
    EXPECT_LT(horizontal_distance_m(*o.touchdown_ned_m, fc.pads[i].pos_ned_m), 0.16F);
    EXPECT_GT(o.landed_time_us, previous_landing_us);
    previous_landing_us = o.landed_time_us;
    EXPECT_GE(o.leave_time_us - o.landed_time_us, 10'000'000U);  // dwelt 10 s
    ASSERT_TRUE(o.battery_start_pct && o.battery_landed_pct);
    EXPECT_LT(*o.battery_landed_pct, *o.battery_start_pct);
    EXPECT_EQ(o.landing_attempts, 1);
  }
  // At the mission's home (not the last pad, where the FC re-homed), on the
  // ground, disarmed, landed by LAND after flying there in GUIDED.
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
  EXPECT_TRUE(fc.on_ground);
  EXPECT_FALSE(fc.armed);
  EXPECT_EQ(fc.mode, CopterMode::kLand);
  // Yaw aligned with the pad before descending.
  EXPECT_NEAR(fc.yaw_rad, 0.3F, 0.1F);
}

TEST_F(MissionSequence, OneLocationFollowsThePaperSequence) {
  c.locations.resize(1);
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 600.0F));
  const std::vector<State> expected = {
      State::kPreflight, State::kArming,     State::kTakingOff,     State::kTransit, State::kSearch,
      State::kApproach,  State::kAlignYaw,   State::kPrecisionLand, State::kLanded,  State::kArming,
      State::kTakingOff, State::kReturnHome, State::kDone};
  EXPECT_EQ(states_visited(fc), expected);
}

TEST_F(MissionSequence, EveryTransitionEmitsAStatusText) {
  c.locations.resize(1);
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 600.0F));
  int texts = 0;
  for (const Intent& i : fc.all_intents) {
    if (const auto* t = std::get_if<StatusTextIntent>(&i)) {
      ++texts;
      EXPECT_FALSE(t->text.empty());
    }
  }
  EXPECT_GE(texts, static_cast<int>(fc.transitions.size()));
}

TEST_F(MissionSequence, PositionTargetsAreRateLimited) {
  Mission& m = fly();
  // Run until searching, then count targets over 10 s at 100 Hz steps.
  while (m.state() != State::kSearch)
    fc.step(m, 0.01F);
  const int before = fc.count<PositionTargetIntent>();
  for (int i = 0; i < 1000 && m.state() == State::kSearch; ++i)
    fc.step(m, 0.01F);
  const int sent = fc.count<PositionTargetIntent>() - before;
  EXPECT_GE(sent, 95);
  EXPECT_LE(sent, 102);
}

TEST_F(MissionSequence, DeterministicForIdenticalInputs) {
  Mission a(c);
  Mission b(c);
  FakeCopter fa = copter_with_pads(c);
  FakeCopter fb = copter_with_pads(c);
  start(fa, a);
  start(fb, b);
  fa.run(a, 900.0F);
  fb.run(b, 900.0F);
  ASSERT_EQ(fa.all_intents.size(), fb.all_intents.size());
  for (std::size_t i = 0; i < fa.all_intents.size(); ++i) {
    EXPECT_EQ(describe(fa.all_intents[i]), describe(fb.all_intents[i]));
  }
}

// ---- preflight ---------------------------------------------------------------

struct PreflightCase {
  const char* name;
  void (*fault)(FakeCopter&);
  const char* reason;
};

class PreflightFails : public testing::MissionFlight,
                       public ::testing::WithParamInterface<PreflightCase> {};

TEST_P(PreflightFails, AbortsAfterItsLimitWithoutArming) {
  c.limits.preflight_s = 5.0F;
  Mission& m = build();
  GetParam().fault(fc);
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 10.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_NE(m.abort_reason().find(GetParam().reason), std::string::npos) << m.abort_reason();
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), 0);
  EXPECT_GE(fc.transitions.back().time_us - fc.transitions.front().time_us, 5'000'000U);
  for (const LocationOutcome& o : m.outcomes())
    EXPECT_EQ(o.result, LocationOutcome::Result::kSkipped);
}

INSTANTIATE_TEST_SUITE_P(
    Checks, PreflightFails,
    ::testing::Values(
        PreflightCase{"heartbeat", [](FakeCopter& f) { f.heartbeat = false; }, "no heartbeat"},
        PreflightCase{"timesync", [](FakeCopter& f) { f.time_synced = false; }, "time not synced"},
        PreflightCase{"camera", [](FakeCopter& f) { f.camera = false; }, "no camera frames"},
        PreflightCase{"fc", [](FakeCopter& f) { f.ready = false; }, "flight controller not ready"},
        PreflightCase{"battery", [](FakeCopter& f) { f.battery_pct = 20.0F; },
                      "battery below reserve"}),
    [](const ::testing::TestParamInfo<PreflightCase>& i) { return std::string(i.param.name); });

TEST_F(MissionSequence, PreflightWaitsForAChecksThatComesGood) {
  Mission& m = build();
  fc.time_synced = false;
  start(fc, m);
  for (int i = 0; i < 40; ++i)
    fc.step(m);
  EXPECT_EQ(m.state(), State::kPreflight);
  fc.time_synced = true;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kArming);
}

}  // namespace
}  // namespace perch::mission
