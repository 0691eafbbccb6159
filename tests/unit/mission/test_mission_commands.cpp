// SPDX-License-Identifier: BSD-3-Clause
// Mission core: refused, unanswered and lost commands. Driven by the kinematic fake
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
using MissionCommands = testing::MissionFlight;

// ---- refused commands ----------------------------------------------------------

TEST_F(MissionCommands, ArmDeniedIsRetriedThenAborts) {
  Mission& m = build();
  fc.refuse[kMavCmdComponentArmDisarm] = AckResult::kDenied;
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 30.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), c.failsafe.command_retries);
  EXPECT_NE(m.abort_reason().find("ARM refused: DENIED after 3 attempts"), std::string::npos)
      << m.abort_reason();
  EXPECT_FALSE(fc.armed);
}

TEST_F(MissionCommands, UnansweredModeChangeTimesOutAndAborts) {
  Mission& m = build();
  fc.ignore[kMavCmdDoSetMode] = true;
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 30.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_NE(m.abort_reason().find("not acknowledged after 3 attempts"), std::string::npos)
      << m.abort_reason();
  // 3 attempts spaced by the ack timeout: 4.5 s, not a hang.
  EXPECT_NEAR(static_cast<double>(fc.transitions.back().time_us - fc.transitions[1].time_us) * 1e-6,
              3.0 * static_cast<double>(c.failsafe.ack_timeout_s), 0.1);
}

TEST_F(MissionCommands, TemporarilyRejectedArmSucceedsOnRetry) {
  Mission& m = build();
  fc.refuse[kMavCmdComponentArmDisarm] = AckResult::kTemporarilyRejected;
  start(fc, m);
  step_until(fc, m, State::kArming);
  for (int i = 0; i < 20; ++i)
    fc.step(m);  // 1 s: first attempt refused, retry pending
  fc.refuse.clear();
  for (int i = 0; i < 40; ++i)
    fc.step(m);
  EXPECT_TRUE(fc.visited(State::kTakingOff));
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), 2);
}

TEST_F(MissionCommands, LostAckIsCoveredByTelemetry) {
  Mission& m = fly();
  step_until(fc, m, State::kArming);
  // Drop every ack: the HEARTBEAT mode and armed flag confirm the commands.
  for (int i = 0; i < 10; ++i) {
    StepInput in = fc.input();
    in.acks.clear();
    fc.step(m, 0.05F, in);
  }
  EXPECT_EQ(m.state(), State::kTakingOff);
}

TEST_F(MissionCommands, TakeoffRefusedOnTheGroundDisarmsAndAborts) {
  Mission& m = build();
  fc.refuse[kMavCmdNavTakeoff] = AckResult::kFailed;
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 30.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_FALSE(fc.armed);
  EXPECT_NE(m.abort_reason().find("TAKEOFF"), std::string::npos);
}

TEST_F(MissionCommands, LandRefusedSkipsTheLocation) {
  c.locations.resize(2);
  Mission& m = fly();
  step_until(fc, m, State::kAlignYaw);
  fc.refuse[kMavCmdDoSetMode] = AckResult::kDenied;
  while (m.state() != State::kTransit || m.location_index() != 1) {
    fc.step(m);
    ASSERT_FALSE(m.finished());
  }
  fc.refuse.clear();
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_NE(m.outcomes()[0].reason.find("SET_MODE LAND refused"), std::string::npos);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionCommands, RtlRefusedFallsBackToLandThenAborts) {
  c.failsafe.location_failed = LocationFailedAction::kReturnHome;
  Mission& m = build();
  fc.pads[0].visible = false;
  start(fc, m);
  step_until(fc, m, State::kSearch);
  fc.refuse[kMavCmdDoSetMode] = AckResult::kUnsupported;
  ASSERT_TRUE(fc.run(m, 200.0F));
  EXPECT_TRUE(fc.visited(State::kReturnHome));
  EXPECT_TRUE(fc.visited(State::kLanding));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_NE(m.abort_reason().find("SET_MODE LAND refused: UNSUPPORTED"), std::string::npos)
      << m.abort_reason();
}

TEST_F(MissionCommands, RtlTimeLimitFallsBackToLand) {
  c.locations.resize(1);
  c.limits.return_home_s = 1.0F;
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_TRUE(fc.visited(State::kLanding));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(fc.transitions.back().event, "landed away from home");
}

}  // namespace
}  // namespace perch::mission
