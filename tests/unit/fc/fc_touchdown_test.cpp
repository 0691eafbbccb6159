// SPDX-License-Identifier: BSD-3-Clause
// The touchdown evidence (perch/fc/touchdown.hpp) on hand-made ticks whose
// numbers are the physics of the header: a_free = g (1 − T/T_hover).
#include <gtest/gtest.h>

#include "perch/fc/touchdown.hpp"

namespace perch::fc {
namespace {

constexpr double kDt = 0.0025;
constexpr double kG = 9.80665;

// Sinking at the commanded 0.5 m/s on hover thrust, in free air.
TouchdownInput descending() {
  TouchdownInput in;
  in.landing = true;
  in.descent_cmd_mps = 0.5;
  in.vel_down_mps = 0.5;
  in.accel_down_mps2 = 0;
  in.thrust_frac = 1.0;
  return in;
}

// Runs `in` for `seconds`; true when touchdown was suspected at any tick.
bool run(TouchdownDetector& d, const TouchdownInput& in, double seconds) {
  bool any = false;
  for (double t = 0; t < seconds; t += kDt)
    any |= d.update(in, kDt);
  return any;
}

TEST(Touchdown, FeetOnTheGroundLatchAfterTheConfirmTime) {
  TouchdownDetector d;
  EXPECT_FALSE(run(d, descending(), 1.0));
  // Stopped by the ground: no vertical motion, the rotors at 60 % of hover
  // (the z controller unloading them), the accelerometer reads no fall.
  TouchdownInput ground = descending();
  ground.vel_down_mps = 0.0;
  ground.thrust_frac = 0.6;
  EXPECT_FALSE(run(d, ground, 0.09));
  EXPECT_TRUE(run(d, ground, 0.02));
  EXPECT_TRUE(d.supported());
  EXPECT_EQ(d.counters().latched, 1u);
  // A bounce (rocking frame, speed of either sign) keeps it latched.
  TouchdownInput rock = ground;
  rock.vel_down_mps = -0.2;
  rock.thrust_frac = 0.1;
  EXPECT_TRUE(run(d, rock, 0.03));
  EXPECT_TRUE(d.suspected());
}

TEST(Touchdown, AStallInFreeAirIsNotATouchdown) {
  // An upward kick (a bounce off an edge, a gust) stops the sinking, the
  // controller cuts the collective, and in the air the vehicle then
  // decelerates at a_free: it must keep flying.
  TouchdownDetector d;
  run(d, descending(), 1.0);
  TouchdownInput kick = descending();
  kick.vel_down_mps = -0.3;
  kick.thrust_frac = 0.2;
  kick.accel_down_mps2 = kG * (1 - 0.2);
  EXPECT_FALSE(run(d, kick, 0.5));
  EXPECT_GT(d.counters().unsupported_stall_ticks, 150u);
  EXPECT_EQ(d.counters().latched, 0u);
  // Stalled on hover thrust (rotors carry the weight, nothing pushes): not
  // a touchdown either.
  TouchdownInput hover = descending();
  hover.vel_down_mps = 0.0;
  EXPECT_FALSE(run(d, hover, 0.5));
  // Climbing fast is never "not sinking", whatever the accelerometer says.
  TouchdownInput launched = descending();
  launched.vel_down_mps = -3.0;
  launched.thrust_frac = 0.0;
  launched.accel_down_mps2 = -5.0;
  EXPECT_FALSE(run(d, launched, 0.5));
  // And tumbling (body rates past 86°/s) is not sitting on anything.
  TouchdownInput tumbling = descending();
  tumbling.vel_down_mps = 0.0;
  tumbling.thrust_frac = 0.3;
  tumbling.rate_radps = 4.0;
  EXPECT_FALSE(run(d, tumbling, 0.5));
}

TEST(Touchdown, AnImpactLatchesAtOnceWhateverTheNavigationsSinkRate) {
  // Two feet strike the ground at 0.2 m/s: the sink stops within ~20 ms
  // (upward deceleration ≈ 7 m/s² raw), the controller cuts the collective.
  // The navigation's vertical velocity (error σ 0.03 m/s) still reads
  // 0.1 m/s, above the sink criterion's 0.4 · 0.2 m/s: only the impact
  // shows the ground.
  TouchdownDetector d;
  run(d, descending(), 1.0);
  TouchdownInput strike = descending();
  strike.descent_cmd_mps = 0.2;
  strike.vel_down_mps = 0.1;
  strike.thrust_frac = 0.1;
  strike.accel_down_mps2 = -7.0;
  strike.rate_radps = 0.4;
  EXPECT_TRUE(run(d, strike, 0.03));
  EXPECT_EQ(d.counters().latched_on_impact, 1u);
  // The same strike spinning the frame (a beam's edge under one side) is not
  // a touchdown: it is about to tip off.
  TouchdownDetector e;
  run(e, descending(), 1.0);
  strike.rate_radps = 1.2;
  EXPECT_FALSE(run(e, strike, 0.03));
  // Nor is a lift in free air: rotors below hover decelerate the sink at
  // most to a_free, never upward at 3 m/s².
  TouchdownDetector f;
  run(f, descending(), 1.0);
  TouchdownInput cut = descending();
  cut.thrust_frac = 0.5;
  cut.accel_down_mps2 = kG * 0.5;
  EXPECT_FALSE(run(f, cut, 0.2));
  EXPECT_EQ(f.counters().latched, 0u);
}

TouchdownDetector latched_on_ground() {
  TouchdownDetector d;
  run(d, descending(), 1.0);
  TouchdownInput ground = descending();
  ground.vel_down_mps = 0.0;
  ground.thrust_frac = 0.5;
  run(d, ground, 0.2);
  return d;
}

TEST(Touchdown, SpooledDownInTheAirItReleasesWithinTicks) {
  TouchdownDetector d = latched_on_ground();
  ASSERT_TRUE(d.suspected());
  // Spooled to idle with nothing under it: it falls at g.
  TouchdownInput falling = descending();
  falling.vel_down_mps = 0.1;
  falling.thrust_frac = 0.0;
  falling.accel_down_mps2 = kG;
  int ticks = 0;
  while (d.update(falling, kDt) && ticks < 400)
    ++ticks;
  EXPECT_LT(ticks, 16);  // < 40 ms: under 0.2 m/s and 1 cm of fall
  EXPECT_EQ(d.last_release(), TouchdownRelease::falling);
  EXPECT_EQ(d.counters().released_falling, 1u);
}

TEST(Touchdown, TippingOverAnEdgeOrSinkingFastReleases) {
  TouchdownDetector d = latched_on_ground();
  TouchdownInput tipping = descending();
  tipping.vel_down_mps = 0.0;
  tipping.thrust_frac = 0.3;
  tipping.tilt_rad = 0.6;  // 34°
  EXPECT_FALSE(d.update(tipping, kDt));
  EXPECT_EQ(d.last_release(), TouchdownRelease::tilted);
  // Not re-latched while tilted, however long it stays stalled.
  EXPECT_FALSE(run(d, tipping, 0.5));

  TouchdownDetector e = latched_on_ground();
  TouchdownInput sinking = descending();
  sinking.vel_down_mps = 0.8;  // > 0.5 + 0.25
  EXPECT_FALSE(e.update(sinking, kDt));
  EXPECT_EQ(e.last_release(), TouchdownRelease::overspeed);

  TouchdownDetector f = latched_on_ground();
  TouchdownInput climb = descending();
  climb.descent_cmd_mps = -1.0;  // the landing asks to climb
  EXPECT_FALSE(f.update(climb, kDt));
  EXPECT_EQ(f.last_release(), TouchdownRelease::ended);
}

TEST(Touchdown, TheLandDetectorsMaybeCountsOnlyWithSupport) {
  TouchdownDetector d;
  TouchdownInput maybe = descending();
  maybe.vel_down_mps = 0.05;
  maybe.land_detector_maybe = true;
  maybe.thrust_frac = 0.0;
  maybe.accel_down_mps2 = kG;  // at the floor but falling: in the air
  maybe.land_detector_maybe = false;
  run(d, maybe, 0.2);  // the accelerometer filter has been running in flight
  maybe.land_detector_maybe = true;
  EXPECT_FALSE(run(d, maybe, 0.3));
  maybe.accel_down_mps2 = 0.0;  // at the floor and still: on the ground
  EXPECT_TRUE(run(d, maybe, 0.3));
}

}  // namespace
}  // namespace perch::fc
