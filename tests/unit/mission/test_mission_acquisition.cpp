// SPDX-License-Identifier: BSD-3-Clause
// Mission core: the acquisition gate for a flight controller whose own
// precision landing acquires the target (stock ArduCopter: LANDING_TARGETs
// no more than 0.5 s apart for 2 s, or LAND lands blind), and the FC's
// "target lost" in PRECISION_LAND. Fake copter, fake clock (mission_flight.hpp).
#include <gtest/gtest.h>

#include <string>

#include "mission_flight.hpp"

namespace perch::mission {
namespace {

using testing::step_until;
using MissionAcquisition = testing::MissionFlight;

// The pad flickers from the start: seen for 1.0 s, hidden for 0.6 s (a gap
// ArduCopter's initialisation does not survive, but short of target_lost_s,
// so the pad stays "fresh" and the search finds it), until the vehicle has
// hovered in ALIGN_YAW for `flicker_s`; then steady. Returns the time the pad
// became steady.
std::uint64_t flicker_then_steady(testing::FakeCopter& fc, Mission& m, float flicker_s) {
  auto flicker = [&] { fc.pads[0].visible = fc.now_us % 1'600'000U < 1'000'000U; };
  while (m.state() != State::kAlignYaw && m.state() != State::kPrecisionLand) {
    flicker();
    fc.step(m);
  }
  const std::uint64_t t0 = fc.now_us;
  while (m.state() == State::kAlignYaw &&
         fc.now_us - t0 < static_cast<std::uint64_t>(flicker_s * 1e6F)) {
    flicker();
    fc.step(m);
  }
  // A last gap, so that the unbroken run starts when it turns steady.
  fc.pads[0].visible = false;
  for (int i = 0; i < 12 && m.state() == State::kAlignYaw; ++i)
    fc.step(m);
  fc.pads[0].visible = true;
  return fc.now_us;
}

std::uint64_t time_of_entry(const testing::FakeCopter& fc, State s) {
  for (const Transition& t : fc.transitions)
    if (t.to == s) return t.time_us;
  return 0;
}

TEST_F(MissionAcquisition, StockArduPilotLandsOnlyAfterUnbrokenTracking) {
  c.locations.resize(1);
  Mission& m = build();
  fc.autopilot = Autopilot::kArduPilot;
  testing::start(fc, m);
  const std::uint64_t steady_us = flicker_then_steady(fc, m, 8.0F);
  // Eight seconds of flicker: aligned and settled long before, but never
  // tracked 2.5 s without a gap, so no LAND.
  EXPECT_EQ(m.state(), State::kAlignYaw);
  EXPECT_EQ(time_of_entry(fc, State::kPrecisionLand), 0U);
  step_until(fc, m, State::kPrecisionLand);
  const std::uint64_t land_us = time_of_entry(fc, State::kPrecisionLand);
  EXPECT_GE(land_us, steady_us + 2'400'000U);  // the first capture of the run is at steady_us
  EXPECT_LE(land_us, steady_us + 3'000'000U);
  EXPECT_NE(fc.transitions.back().event.find("tracked 2."), std::string::npos)
      << fc.transitions.back().event;
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionAcquisition, PerchFirmwareIsNotGated) {
  // The same flicker with perch's firmware (it fuses at capture time and
  // searches itself): LAND as soon as aligned, while the pad still flickers.
  c.locations.resize(1);
  Mission& m = build();
  fc.autopilot = Autopilot::kPerch;
  testing::start(fc, m);
  const std::uint64_t steady_us = flicker_then_steady(fc, m, 8.0F);
  const std::uint64_t land_us = time_of_entry(fc, State::kPrecisionLand);
  ASSERT_NE(land_us, 0U);
  EXPECT_LT(land_us, steady_us);
}

TEST_F(MissionAcquisition, GateModeOverridesTheProfile) {
  c.locations.resize(1);
  c.acquisition.mode = GateMode::kOn;
  c.acquisition.tracked_s = 4.0F;
  Mission& m = build();
  fc.autopilot = Autopilot::kPerch;
  testing::start(fc, m);
  const std::uint64_t steady_us = flicker_then_steady(fc, m, 8.0F);
  step_until(fc, m, State::kPrecisionLand);
  EXPECT_GE(time_of_entry(fc, State::kPrecisionLand), steady_us + 3'900'000U);
}

TEST_F(MissionAcquisition, APadThatNeverStaysInViewFailsTheLocationAndSaysWhy) {
  c.locations.resize(1);
  c.limits.align_yaw_s = 6.0F;
  Mission& m = build();
  fc.autopilot = Autopilot::kArduPilot;
  testing::start(fc, m);
  flicker_then_steady(fc, m, 30.0F);  // longer than the limit: the limit ends it
  EXPECT_EQ(time_of_entry(fc, State::kPrecisionLand), 0U);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_NE(m.outcomes()[0].reason.find("the pad tracked only"), std::string::npos)
      << m.outcomes()[0].reason;
}

TEST_F(MissionAcquisition, FcTargetLostInLandGoesBackToGuidedAndRetries) {
  c.locations.resize(1);
  Mission& m = build();
  fc.autopilot = Autopilot::kArduPilot;
  testing::start(fc, m);
  step_until(fc, m, State::kPrecisionLand);
  for (int i = 0; i < 10; ++i)  // LAND confirmed, descending
    fc.step(m);
  ASSERT_EQ(m.state(), State::kPrecisionLand);
  ASSERT_GT(fc.pads[0].pos_ned_m[2] - fc.pos_ned_m[2], c.failsafe.min_visible_height_m);
  StepInput in = fc.input();
  in.fc_precland_lost = "PrecLand: Target Lost";
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.state(), State::kReacquire);
  EXPECT_NE(fc.transitions.back().event.find("flight controller: PrecLand: Target Lost"),
            std::string::npos)
      << fc.transitions.back().event;
  for (int i = 0; i < 10; ++i)
    fc.step(m);
  EXPECT_EQ(fc.mode, CopterMode::kGuided);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[0].landing_attempts, 2);
}

TEST_F(MissionAcquisition, FcTargetLostNearThePadIsExpected) {
  c.locations.resize(1);
  c.failsafe.min_visible_height_m = 0.6F;
  Mission& m = build();
  fc.autopilot = Autopilot::kArduPilot;
  testing::start(fc, m);
  step_until(fc, m, State::kPrecisionLand);
  while (m.state() == State::kPrecisionLand && fc.pads[0].pos_ned_m[2] - fc.pos_ned_m[2] > 0.5F)
    fc.step(m);
  StepInput in = fc.input();
  in.fc_precland_lost = "PrecLand: Target Lost";
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.state(), State::kPrecisionLand);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].landing_attempts, 1);
}

}  // namespace
}  // namespace perch::mission
