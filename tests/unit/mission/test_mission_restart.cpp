// SPDX-License-Identifier: BSD-3-Clause
// Mission core: a companion restart, before or during the mission (a new
// Mission on the same vehicle, started at the first unfinished location).
#include <gtest/gtest.h>

#include <cmath>

#include "mission_flight.hpp"

namespace perch::mission {
namespace {

using testing::copter_with_pads;
using testing::FakeCopter;
using testing::start;
using testing::step_until;
using testing::three_pads;

// Fly until L1 is done and the vehicle is on its way to L2, then "restart"
// the companion: a new Mission on the same vehicle.
FakeCopter flying_to_second_location(const MissionConfig& c) {
  Mission first(c);
  FakeCopter fc = copter_with_pads(c);
  start(fc, first);
  while (!(first.state() == State::kTransit && first.location_index() == 1))
    fc.step(first);
  for (int i = 0; i < 20; ++i)
    fc.step(first);
  fc.transitions.clear();
  fc.all_intents.clear();
  return fc;
}

TEST(Restart, InFlightResumesAtTheFirstUnfinishedLocation) {
  MissionConfig c = three_pads();
  c.failsafe.on_restart = RestartAction::kResume;
  FakeCopter fc = flying_to_second_location(c);
  ASSERT_FALSE(fc.on_ground);
  Mission m(c, 1);
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[0].reason, "before restart");
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kLanded);
  // Straight from PREFLIGHT to TRANSIT: no arming or take-off in the air.
  EXPECT_EQ(fc.transitions[1].to, State::kTransit);
  EXPECT_EQ(fc.transitions[1].event, "to L2");
}

TEST(Restart, InFlightWithReturnHomePolicyGoesHome) {
  MissionConfig c = three_pads();
  FakeCopter fc = flying_to_second_location(c);
  Mission m(c, 1);
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 300.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(fc.transitions[1].to, State::kReturnHome);
  EXPECT_EQ(fc.transitions[1].event, "companion restarted in flight");
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
}

TEST(Restart, OnAPadTakesOffForTheNextLocation) {
  MissionConfig c = three_pads();
  Mission first(c);
  FakeCopter fc = copter_with_pads(c);
  start(fc, first);
  step_until(fc, first, State::kLanded);
  fc.transitions.clear();
  Mission m(c, 1);
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 900.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kLanded);
}

TEST(Restart, InFlightWithoutLinkAbortsAfterThePreflightLimit) {
  MissionConfig c = three_pads();
  c.limits.preflight_s = 5.0F;
  FakeCopter fc = flying_to_second_location(c);
  fc.heartbeat = false;
  for (int i = 0; i < 80; ++i)
    fc.move(0.05F);  // the last heartbeat ages 4 s
  Mission m(c, 1);
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 20.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_EQ(m.abort_reason(), "restarted in flight without heartbeat");
}

}  // namespace
}  // namespace perch::mission
