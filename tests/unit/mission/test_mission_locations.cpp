// SPDX-License-Identifier: BSD-3-Clause
// Mission core: search, approach, alignment, descent and dwell at a location. Driven by the
// kinematic fake flight controller on a fake clock (mission_flight.hpp; no sleeping).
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
using MissionLocations = testing::MissionFlight;

// ---- search -------------------------------------------------------------------

TEST_F(MissionLocations, MissingPadIsSkippedAndTheMissionContinues) {
  Mission& m = build();
  fc.pads[1].visible = false;
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_NE(m.outcomes()[1].reason.find("pad not found in 60 s"), std::string::npos);
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kLanded);
  // The search lasted its limit, not longer.
  const double searched_s =
      static_cast<double>(m.outcomes()[1].leave_time_us - m.outcomes()[1].start_time_us) * 1e-6;
  EXPECT_GT(searched_s, 60.0);
  EXPECT_LT(searched_s, 60.0 + static_cast<double>(c.limits.transit_s));
}

TEST_F(MissionLocations, MissingPadWithReturnHomePolicyEndsTheMission) {
  c.failsafe.location_failed = LocationFailedAction::kReturnHome;
  Mission& m = build();
  fc.pads[1].visible = false;
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[2].landed_time_us, 0U);
}

TEST_F(MissionLocations, OtherPadsAreIgnored) {
  c.locations.resize(1);
  Mission& m = build();
  // The wanted pad is missing; a foreign pad (another UAV's top tag) and a
  // mixed solve sit where the search flies.
  fc.pads[0].visible = false;
  fc.pads.push_back(FakePad{{99}, {4.0F, 0.7F, -0.5F}, 0.0F, true});
  fc.pads.push_back(FakePad{{10, 99}, {4.0F, 0.7F, -0.5F}, 0.0F, true});
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_FALSE(fc.visited(State::kApproach));
  EXPECT_GT(m.ignored_observations(), 100U);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
}

TEST_F(MissionLocations, LawnMowerPatternAlsoFindsThePad) {
  c.search.pattern = SearchPattern::kLawnMower;
  c.locations.resize(1);
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
}

// ---- approach / align / land ----------------------------------------------------

TEST_F(MissionLocations, PadLostDuringApproachGoesBackToSearch) {
  c.locations.resize(1);
  Mission& m = fly();
  step_until(fc, m, State::kApproach);
  fc.pads[0].visible = false;
  for (int i = 0; i < 60 && m.state() == State::kApproach; ++i)
    fc.step(m);
  EXPECT_EQ(m.state(), State::kSearch);
  fc.pads[0].visible = true;
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionLocations, ApproachTimeLimitSkipsTheLocation) {
  c.locations.resize(1);
  c.limits.approach_s = 0.5F;  // shorter than the settle time: cannot finish
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 3000.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[0].reason, "approach timed out");
}

TEST_F(MissionLocations, YawAlignmentTimeLimitSkipsTheLocation) {
  c.locations.resize(1);
  c.limits.align_yaw_s = 2.0F;
  Mission& m = build();
  fc.pads[0].yaw_rad = 3.0F;  // 3 rad at 1 rad/s does not fit in 2 s
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[0].reason, "yaw alignment timed out");
}

TEST_F(MissionLocations, PadOccludedDuringDescentRetriesThenSkips) {
  c.locations.resize(2);
  c.failsafe.land_retries = 2;
  Mission& m = fly();
  // Each time the descent starts, hide the pad; show it again on reacquire.
  while (m.location_index() != 1 && !m.finished()) {
    fc.pads[0].visible = m.state() != State::kPrecisionLand;
    fc.step(m);
  }
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[0].landing_attempts, 3);
  EXPECT_NE(m.outcomes()[0].reason.find("2 retries spent"), std::string::npos)
      << m.outcomes()[0].reason;
  int reacquires = 0;
  for (const Transition& t : fc.transitions)
    reacquires += t.to == State::kReacquire ? 1 : 0;
  EXPECT_EQ(reacquires, 2);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionLocations, PadOccludedOnceDuringDescentLandsOnRetry) {
  c.locations.resize(1);
  Mission& m = fly();
  step_until(fc, m, State::kPrecisionLand);
  fc.pads[0].visible = false;
  while (m.state() == State::kPrecisionLand)
    fc.step(m);
  EXPECT_EQ(m.state(), State::kReacquire);
  fc.pads[0].visible = true;
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[0].landing_attempts, 2);
}

TEST_F(MissionLocations, LossBelowTheVisibleHeightIsExpected) {
  c.locations.resize(1);
  c.failsafe.min_visible_height_m = 0.6F;
  Mission& m = fly();
  step_until(fc, m, State::kPrecisionLand);
  while (m.state() == State::kPrecisionLand) {
    fc.pads[0].visible = fc.pads[0].pos_ned_m[2] - fc.pos_ned_m[2] > 0.5F;
    fc.step(m);
  }
  EXPECT_EQ(m.state(), State::kLanded);
}

// ---- dwell ---------------------------------------------------------------------

TEST_F(MissionLocations, MeasurementDoneEndsTheDwell) {
  c.locations.resize(1);
  c.locations[0].dwell_s = 300.0F;
  c.locations[0].wait_for_measurement_done = true;
  Mission& m = fly();
  step_until(fc, m, State::kLanded);
  for (int i = 0; i < 200; ++i)
    fc.step(m);
  EXPECT_EQ(m.state(), State::kLanded);
  StepInput in = fc.input();
  in.measurement_done = true;
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.state(), State::kArming);
}

TEST_F(MissionLocations, StayLandedFinishKeepsTheSensorOnTheLastPad) {
  c.failsafe.finish = FinishAction::kStayLanded;
  Mission& m = fly();
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_FALSE(fc.visited(State::kReturnHome));
  EXPECT_LT(horizontal_distance_m(fc.pos_ned_m, fc.pads[2].pos_ned_m), 0.2F);
}

TEST_F(MissionLocations, DisarmsWhenTheFlightControllerDoesNotAfterLanding) {
  c.locations.resize(1);
  Mission& m = fly();
  step_until(fc, m, State::kLanded);
  fc.armed = true;  // a flight controller without auto-disarm
  for (int i = 0; i < 100; ++i)
    fc.step(m);
  EXPECT_FALSE(fc.armed);
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), 2);  // the arm at home and this disarm
  EXPECT_EQ(m.state(), State::kLanded);       // still dwelling (10 s)
}

}  // namespace
}  // namespace perch::mission
