// SPDX-License-Identifier: BSD-3-Clause
// Mission core: global failsafes (battery, link, mode, operator, position) and no hang under random
// faults. Driven by the kinematic fake flight controller on a fake clock (mission_flight.hpp; no
// sleeping).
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
using MissionFailsafes = testing::MissionFlight;

// ---- global failsafes -------------------------------------------------------------

TEST_F(MissionFailsafes, BatteryReserveInTransitReturnsHome) {
  Mission& m = fly();
  while (!(m.state() == State::kTransit && m.location_index() == 1))
    fc.step(m);
  fc.battery_pct = 29.0F;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kReturnHome);
  ASSERT_TRUE(fc.run(m, 300.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[1].reason, "battery 29% below reserve");
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kSkipped);
}

TEST_F(MissionFailsafes, BatteryReserveOnAPadTakesOffAndReturnsHome) {
  Mission& m = fly();
  step_until(fc, m, State::kLanded);
  fc.battery_pct = 25.0F;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kArming);
  ASSERT_TRUE(fc.run(m, 300.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_FALSE(fc.visited(State::kTransit) &&
               fc.transitions.back().location_index > 0);  // never left for L2
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
}

TEST_F(MissionFailsafes, ShortHeartbeatLossHoldsThenResumes) {
  Mission& m = fly();
  step_until(fc, m, State::kSearch);
  fc.heartbeat = false;
  for (int i = 0; i < 70; ++i)
    fc.step(m);  // 3.5 s > 3 s timeout
  EXPECT_EQ(m.state(), State::kLinkLost);
  const Vec3f held = fc.pos_ned_m;
  for (int i = 0; i < 20; ++i)
    fc.step(m);
  EXPECT_LT(distance_m(held, fc.pos_ned_m), 0.05F);
  fc.heartbeat = true;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kSearch);
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionFailsafes, LongHeartbeatLossReturnsHome) {
  Mission& m = fly();
  step_until(fc, m, State::kTransit);
  fc.heartbeat = false;
  for (int i = 0; i < 200; ++i)
    fc.step(m);  // 10 s: 3 s timeout + 5 s hold
  EXPECT_TRUE(fc.visited(State::kLinkLost));
  EXPECT_TRUE(fc.visited(State::kReturnHome));
  fc.heartbeat = true;  // the FC flew RTL on its own; the link returns
  ASSERT_TRUE(fc.run(m, 300.0F));
  for (const LocationOutcome& o : m.outcomes())
    EXPECT_EQ(o.result, LocationOutcome::Result::kSkipped);
}

TEST_F(MissionFailsafes, HeartbeatLossOnAPadWaitsThere) {
  Mission& m = fly();
  step_until(fc, m, State::kLanded);
  fc.heartbeat = false;
  for (int i = 0; i < 600; ++i)
    fc.step(m);  // 30 s, dwell is 10 s
  EXPECT_EQ(m.state(), State::kLanded);
  EXPECT_TRUE(fc.on_ground);
  fc.heartbeat = true;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kArming);
}

TEST_F(MissionFailsafes, ModeChangedByThePilotAborts) {
  Mission& m = fly();
  step_until(fc, m, State::kSearch);
  fc.mode = CopterMode::kLoiter;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_NE(m.abort_reason().find("mode changed to 5"), std::string::npos);
  const std::size_t n = fc.all_intents.size();
  for (int i = 0; i < 100; ++i)
    fc.step(m);
  EXPECT_EQ(fc.all_intents.size(), n);  // hands off once aborted
}

TEST_F(MissionFailsafes, OperatorAbortAirborneReturnsHome) {
  Mission& m = fly();
  step_until(fc, m, State::kApproach);
  StepInput in = fc.input();
  in.abort_requested = true;
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.state(), State::kReturnHome);
  ASSERT_TRUE(fc.run(m, 300.0F));
  EXPECT_EQ(m.state(), State::kDone);
}

TEST_F(MissionFailsafes, NoPositionEstimateInGuidedLands) {
  Mission& m = fly();
  step_until(fc, m, State::kSearch);
  StepInput in = fc.input();
  in.vehicle.pos_ned_m.reset();
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.state(), State::kLanding);
}

// ---- no hang under random faults --------------------------------------------------

TEST(Mission, AlwaysFinishesUnderRandomFaults) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    MissionConfig c = three_pads();
    Mission m(c);
    FakeCopter fc = copter_with_pads(c);
    fc.noise_m = 0.03F;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0F, 1.0F);
    StepInput first = fc.input();
    first.start_requested = true;
    fc.step(m, 0.05F, first);
    const std::uint64_t end = fc.now_us + 1800'000'000ULL;
    while (!m.finished() && fc.now_us < end) {
      // Per 50 ms step: heartbeat outages (mean 5 s, some beyond the hold
      // time), the pad of one location hidden now and then, mode changes
      // temporarily refused.
      if (fc.heartbeat ? u(rng) < 0.0004F : u(rng) < 0.01F) fc.heartbeat = !fc.heartbeat;
      if (u(rng) < 0.001F) fc.pads[static_cast<std::size_t>(seed % 3)].visible ^= true;
      if (u(rng) < 0.0005F) fc.refuse[kMavCmdDoSetMode] = AckResult::kTemporarilyRejected;
      if (u(rng) < 0.01F) fc.refuse.clear();
      StepInput in = fc.input();
      if (u(rng) < 0.1F) in.acks.clear();  // 10 % of acks lost
      fc.step(m, 0.05F, in);
    }
    EXPECT_TRUE(m.finished()) << "seed " << seed << " stuck in " << to_string(m.state());
  }
}

}  // namespace
}  // namespace perch::mission
