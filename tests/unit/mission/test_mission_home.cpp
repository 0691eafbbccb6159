// SPDX-License-Identifier: BSD-3-Clause
// Mission core, issue 6: ArduCopter re-homes where it arms. Take-off p7 is
// measured from the arming point (a pad 3 m up), and RETURN_HOME ends at the
// mission's home, not at the last pad, on every path that leads to it (end of
// mission, battery reserve, link loss), with RTL only as the fallback. Driven
// by the fake flight controller, which re-homes at arming like ArduCopter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mission_flight.hpp"

namespace perch::mission {
namespace {

using testing::start;
using testing::step_until;
using MissionHome = testing::MissionFlight;

int mode_requests(const testing::FakeCopter& fc, CopterMode mode) {
  return static_cast<int>(
      std::count_if(fc.all_intents.begin(), fc.all_intents.end(), [mode](const Intent& i) {
        const auto* m = std::get_if<SetModeIntent>(&i);
        return m != nullptr && m->mode == mode;
      }));
}

// The fixture's pads raised to 3 m (a beam), search height 5 m, approximate
// positions on the pads.
void raise_pads(MissionConfig& c, testing::FakeCopter& fc) {
  for (std::size_t i = 0; i < fc.pads.size(); ++i) {
    fc.pads[i].pos_ned_m[2] = -3.0F;
    c.locations[i].approx_pos_ned_m = fc.pads[i].pos_ned_m;
  }
}

class RaisedPads : public MissionHome {
 protected:
  Mission& build_raised(int first_location = 0) {
    c.search_height_m = 5.0F;
    fc = testing::copter_with_pads(c);
    raise_pads(c, fc);
    mission_.emplace(c, first_location);
    return *mission_;
  }
  std::optional<Mission> mission_;
};

TEST_F(RaisedPads, TakeoffFromAPadThreeMetresUpClimbsToTheSearchHeight) {
  Mission& m = build_raised(1);  // restart on L1, 3 m up
  fc.pos_ned_m = fc.pads[0].pos_ned_m;
  fc.takeoff_shortfall_m = 0.05F;  // vertical navigation bias
  start(fc, m);
  float highest_m = 0.0F;
  while (m.state() != State::kTransit) {
    fc.step(m);
    highest_m = std::max(highest_m, -fc.pos_ned_m[2]);
  }
  ASSERT_EQ(fc.takeoff_altitudes_m.size(), 1U);
  EXPECT_FLOAT_EQ(fc.takeoff_altitudes_m[0], 2.0F);  // 5 m search height - 3 m pad
  EXPECT_FLOAT_EQ(fc.home_ned_m[2], -3.0F);          // the FC re-homed on the pad
  EXPECT_GE(-fc.pos_ned_m[2], 5.0F - c.tolerance.altitude_m);
  EXPECT_LE(highest_m, 5.0F);  // never climbed past the search height
  EXPECT_EQ(m.location_index(), 1);
}

TEST_F(RaisedPads, ReturnHomeFromTheLastPadEndsAtTheMissionsHome) {
  c.locations.resize(1);
  Mission& m = build_raised();
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_FLOAT_EQ(fc.home_ned_m[2], -3.0F);  // an RTL would have gone back to the pad
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
  EXPECT_FLOAT_EQ(fc.pos_ned_m[2], 0.0F);
  EXPECT_TRUE(fc.on_ground);
  EXPECT_FALSE(fc.armed);
  EXPECT_EQ(mode_requests(fc, CopterMode::kRtl), 0);
  EXPECT_EQ(fc.mode, CopterMode::kLand);
  EXPECT_EQ(fc.transitions.back().event, "home");
}

TEST_F(RaisedPads, BatteryReserveOnAPadReturnsToTheMissionsHome) {
  Mission& m = build_raised();
  start(fc, m);
  step_until(fc, m, State::kLanded);
  fc.battery_pct = 25.0F;
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
  EXPECT_FLOAT_EQ(fc.pos_ned_m[2], 0.0F);
  EXPECT_EQ(mode_requests(fc, CopterMode::kRtl), 0);
}

TEST_F(RaisedPads, LinkLossAfterAPadReturnsToTheMissionsHome) {
  Mission& m = build_raised();
  start(fc, m);
  while (!(m.state() == State::kTransit && m.location_index() == 1))
    fc.step(m);
  fc.heartbeat = false;
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_TRUE(fc.visited(State::kLinkLost));
  EXPECT_TRUE(fc.visited(State::kReturnHome));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), 0.1F);
  EXPECT_FLOAT_EQ(fc.pos_ned_m[2], 0.0F);
  EXPECT_EQ(mode_requests(fc, CopterMode::kRtl), 0);
}

TEST_F(RaisedPads, ReturnHomeClimbsToTheSearchHeightBeforeFlyingLevel) {
  c.locations.resize(1);
  Mission& m = build_raised();
  start(fc, m);
  step_until(fc, m, State::kReturnHome);
  const Vec3f leave = fc.pos_ned_m;
  while (m.state() == State::kReturnHome && fc.mode != CopterMode::kLand) {
    fc.step(m);
    const float moved_m = std::hypot(fc.pos_ned_m[0] - leave[0], fc.pos_ned_m[1] - leave[1]);
    // Leaves the pad's column only at (nearly) the search height.
    if (moved_m > 0.2F) {
      EXPECT_GE(-fc.pos_ned_m[2], 5.0F - 1.0F) << moved_m;
    }
  }
  EXPECT_LT(std::hypot(fc.pos_ned_m[0], fc.pos_ned_m[1]), c.tolerance.hover_m);
}

TEST_F(RaisedPads, GuidedRefusedOnReturnFallsBackToRtl) {
  Mission& m = build_raised(1);  // companion restarted in flight, FC homed on L1
  fc.home_ned_m = fc.pads[0].pos_ned_m;
  fc.pos_ned_m = {2.0F, 1.0F, -5.0F};
  fc.armed = true;
  fc.on_ground = false;
  fc.mode = CopterMode::kLoiter;
  fc.refuse_modes = {CopterMode::kGuided};
  start(fc, m);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_FALSE(fc.visited(State::kLanding));
  EXPECT_EQ(mode_requests(fc, CopterMode::kRtl), 1);
  EXPECT_EQ(fc.transitions.back().event, "home (RTL: where it last armed)");
  EXPECT_LT(distance_m(fc.pos_ned_m, fc.pads[0].pos_ned_m), 0.1F);  // the FC's home
}

}  // namespace
}  // namespace perch::mission
