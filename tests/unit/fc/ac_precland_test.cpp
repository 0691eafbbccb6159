// SPDX-License-Identifier: BSD-3-Clause
// Stock ArduCopter's precision landing (perch/fc/ac_precland.hpp) on a fake
// clock: acquisition and loss timing, the PLND_LAG rule (arrival minus lag,
// time_usec ignored), the camera and landing offsets, the two estimators,
// and the "Init Failed" landing without a target.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/fc/ac_precland.hpp"
#include "perch/fc/tuning.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::fc {
namespace {

constexpr uint64_t kTickUs = 2500;  // 400 Hz

// A hovering vehicle, level, nose north, at `pos`.
FcInput hover(uint64_t t_us, const Eigen::Vector3d& pos = {0, 0, -5}) {
  FcInput in;
  in.time_us = t_us;
  in.pos_ned_m = pos;
  return in;
}

// A LANDING_TARGET of a target `rel_body` from the camera (body FRD).
ReceivedLandingTarget target(uint64_t arrival_us, const Eigen::Vector3d& rel_body,
                             uint64_t time_usec = 0) {
  ReceivedLandingTarget t{};
  t.arrival_us = arrival_us;
  t.msg.time_usec = time_usec;
  t.msg.frame = static_cast<uint8_t>(mav::MavFrame::kBodyFrd);
  t.msg.x = static_cast<float>(rel_body.x());
  t.msg.y = static_cast<float>(rel_body.y());
  t.msg.z = static_cast<float>(rel_body.z());
  t.msg.distance = static_cast<float>(rel_body.norm());
  t.msg.position_valid = 1;
  return t;
}

// Runs `seconds` of ticks, a target every `period_s` (none when ≤ 0) while
// `with_target(t)` holds. Returns the time after the last tick.
template <class Motion, class WithTarget>
uint64_t run(AcPrecLand& pl, uint64_t t0_us, double seconds, double period_s, Motion&& pos_at,
             WithTarget&& with_target, bool in_land = false) {
  const uint64_t end = t0_us + static_cast<uint64_t>(seconds * 1e6);
  const uint64_t period_us = static_cast<uint64_t>(period_s * 1e6);
  uint64_t next = t0_us;
  uint64_t t = t0_us;
  for (; t < end; t += kTickUs) {
    std::vector<ReceivedLandingTarget> ts;
    if (period_s > 0 && t >= next && with_target(t)) {
      const Eigen::Vector3d pos = pos_at(t);
      ts.push_back(target(t, Eigen::Vector3d(0.5, -0.3, 0) - pos));  // pad at (0.5, −0.3, 0)
      next = t + period_us;
    }
    pl.update(hover(t, pos_at(t)), ts, in_land);
  }
  return t;
}

Eigen::Vector3d still(uint64_t) {
  return {0, 0, -5};
}
bool always(uint64_t) {
  return true;
}

TEST(AcPrecLand, AcquiredAfterTwoSecondsOfUpdates) {
  AcPrecLand pl;
  uint64_t t = run(pl, 0, 1.9, 0.1, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::initialising);
  t = run(pl, t, 0.2, 0.1, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::acquired);
  EXPECT_EQ(pl.counters().acquisitions, 1u);
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.x(), 0.5, 0.01);
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.y(), -0.3, 0.01);
}

TEST(AcPrecLand, AGapOverHalfASecondFailsTheInitialisation) {
  AcPrecLand pl;
  // 1.5 s of updates, then 0.6 s of nothing: the initialisation fails and
  // starts again with the next update, needing 2 s more.
  uint64_t t = run(pl, 0, 1.5, 0.1, still, always);
  t = run(pl, t, 0.6, 0.0, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::none);
  EXPECT_EQ(pl.counters().init_failures, 1u);
  t = run(pl, t, 1.9, 0.1, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::initialising);
  run(pl, t, 0.2, 0.1, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::acquired);
}

TEST(AcPrecLand, UpdatesEveryFourHundredMillisecondsStillAcquire) {
  AcPrecLand pl;
  run(pl, 0, 2.5, 0.4, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::acquired);
  EXPECT_EQ(pl.counters().init_failures, 0u);
}

TEST(AcPrecLand, LostAfterOneSecondWithoutUpdates) {
  AcPrecLand pl;
  uint64_t t = run(pl, 0, 2.5, 0.1, still, always);
  ASSERT_EQ(pl.estimate().state, AcTargetState::acquired);
  // A gap of 0.9 s keeps it (an acquired target tolerates gaps up to 1 s).
  t = run(pl, t, 0.9, 0.0, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::acquired);
  t = run(pl, t, 0.2, 0.0, still, always);
  EXPECT_EQ(pl.estimate().state, AcTargetState::none);
  EXPECT_EQ(pl.counters().losses, 1u);
  const auto events = pl.take_events();
  EXPECT_NE(std::find(events.begin(), events.end(), "PrecLand: Target Lost"), events.end());
}

TEST(AcPrecLand, LandWithoutATargetReportsInitFailedAndLandsNormally) {
  AcPrecLand pl;
  pl.update(hover(0), {}, true);
  const auto events = pl.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].rfind("PrecLand: Init Failed", 0), 0u);
  EXPECT_FALSE(pl.land_setpoint(hover(0)));
}

// The vehicle flies north at 2 m/s over a still pad. The message arriving
// at t says where the pad was relative to the vehicle `latency` before t.
// Fused at arrival − PLND_LAG, the estimate is right when PLND_LAG is the
// latency, and off by speed × (latency − PLND_LAG) otherwise; time_usec
// (set here to the true capture time) changes nothing.
double north_error_m(double lag_s, double latency_s, bool with_time_usec) {
  AcPrecLandParams p;
  p.lag_s = lag_s;
  AcPrecLand pl(p);
  const double v = 2.0;
  auto pos_at = [&](double t_s) { return Eigen::Vector3d(-3.0 + v * t_s, 0, -5); };
  uint64_t next = 0;
  for (uint64_t t = 0; t < 3000000; t += kTickUs) {
    const double ts = static_cast<double>(t) * 1e-6;
    FcInput in = hover(t, pos_at(ts));
    in.vel_ned_mps = {v, 0, 0};
    std::vector<ReceivedLandingTarget> msgs;
    if (t >= next && ts >= latency_s) {
      const uint64_t capture = t - static_cast<uint64_t>(latency_s * 1e6);
      msgs.push_back(target(t, Eigen::Vector3d(0, 0, 0) - pos_at(ts - latency_s),
                            with_time_usec ? capture : 0));
      next = t + 33333;
    }
    pl.update(in, msgs, false);
    if (t + kTickUs >= 3000000) {
      EXPECT_EQ(pl.estimate().state, AcTargetState::acquired);
      return pl.estimate().pos_rel_ne_m.x() - (0.0 - pos_at(ts).x());
    }
  }
  return NAN;
}

TEST(AcPrecLand, FusedAtArrivalMinusLagIgnoringTimeUsec) {
  // PLND_LAG = latency: the estimate follows the pad.
  EXPECT_NEAR(north_error_m(0.1, 0.1, false), 0.0, 0.01);
  // PLND_LAG 0.02 s against 0.1 s: the pad is placed 16 cm ahead (each
  // measurement is 0.08 s older than the filter takes it to be, and the
  // vehicle flies 2 m/s), whatever time_usec says.
  const double e = north_error_m(0.02, 0.1, false);
  EXPECT_NEAR(e, 0.16, 0.02);
  EXPECT_DOUBLE_EQ(north_error_m(0.02, 0.1, true), e);
}

TEST(AcPrecLand, RawSensorEstimatorFollowsTheLastMeasurement) {
  AcPrecLandParams p;
  p.est_type = AcEstimatorType::raw_sensor;
  AcPrecLand pl(p);
  run(pl, 0, 2.5, 0.1, still, always);
  ASSERT_TRUE(pl.estimate().acquired());
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.x(), 0.5, 1e-6);
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.y(), -0.3, 1e-6);
}

TEST(AcPrecLand, CameraLeverArmMeasuresFromTheCgAndTheLensLandsOnTheTarget) {
  // Camera 10 cm forward and 5 cm right of the CG; the pad straight under
  // the lens: 10 cm north, 5 cm east of the CG.
  AcPrecLandParams p;
  p.cam_pos_body_m = {0.10, 0.05, 0.08};
  AcPrecLand pl(p);
  uint64_t t = 0;
  for (; t < 2600000; t += kTickUs) {
    std::vector<ReceivedLandingTarget> ts;
    if (t % 100000 == 0) ts.push_back(target(t, {0, 0, 4.92}));
    pl.update(hover(t), ts, false);
  }
  ASSERT_TRUE(pl.estimate().acquired());
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.x(), 0.10, 1e-3);
  EXPECT_NEAR(pl.estimate().pos_rel_ne_m.y(), 0.05, 1e-3);
  // LAND steers the CG to where the vehicle is now: the lens is over the pad.
  EXPECT_NEAR(pl.estimate().land_pos_ne_m.x(), 0.0, 1e-3);
  EXPECT_NEAR(pl.estimate().land_pos_ne_m.y(), 0.0, 1e-3);
}

TEST(AcPrecLand, LandOffsetPutsTheCameraForwardOfTheTargetInTheBodyFrame) {
  // PLND_LAND_OFS_X 6 cm, vehicle yawed 90° (nose east): the camera lands
  // 6 cm east of the pad, so the CG steers 6 cm east of where it is.
  AcPrecLandParams p;
  p.land_ofs_body_m = {0.06, 0.0};
  AcPrecLand pl(p);
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  for (uint64_t t = 0; t < 2600000; t += kTickUs) {
    FcInput in = hover(t);
    in.q_ned_body = yaw90;
    std::vector<ReceivedLandingTarget> ts;
    if (t % 100000 == 0) ts.push_back(target(t, {0, 0, 5}));
    pl.update(in, ts, false);
  }
  ASSERT_TRUE(pl.estimate().acquired());
  EXPECT_NEAR(pl.estimate().land_pos_ne_m.x(), 0.0, 1e-3);
  EXPECT_NEAR(pl.estimate().land_pos_ne_m.y(), 0.06, 1e-3);
}

TEST(AcPrecLand, AnglesAndDistanceGiveTheSameTargetAsXyz) {
  AcPrecLand a, b;
  const Eigen::Vector3d rel(0.4, -0.2, 4.0);
  for (uint64_t t = 0; t < 2600000; t += kTickUs) {
    std::vector<ReceivedLandingTarget> ta, tb;
    if (t % 100000 == 0) {
      ta.push_back(target(t, rel));
      ReceivedLandingTarget m = target(t, rel);
      m.msg.position_valid = 0;
      m.msg.x = m.msg.y = m.msg.z = 0;
      m.msg.angle_x = static_cast<float>(std::atan2(rel.y(), rel.z()));
      m.msg.angle_y = static_cast<float>(std::atan2(-rel.x(), rel.z()));
      tb.push_back(m);
    }
    a.update(hover(t), ta, false);
    b.update(hover(t), tb, false);
  }
  ASSERT_TRUE(a.estimate().acquired() && b.estimate().acquired());
  EXPECT_NEAR(a.estimate().pos_rel_ne_m.x(), b.estimate().pos_rel_ne_m.x(), 1e-4);
  EXPECT_NEAR(a.estimate().pos_rel_ne_m.y(), b.estimate().pos_rel_ne_m.y(), 1e-4);
}

TEST(AcPrecLand, OrientationIsIgnoredAndOtherFramesAreRejected) {
  AcPrecLand pl;
  ReceivedLandingTarget m = target(0, {0, 0, 5});
  m.msg.frame = 1;  // MAV_FRAME_LOCAL_NED
  pl.update(hover(0), {m}, false);
  EXPECT_EQ(pl.counters().bad_frame, 1u);
  EXPECT_EQ(pl.estimate().state, AcTargetState::none);
}

TEST(AcPrecLand, LandEnteredWithAnAcquiredTargetFliesToIt) {
  AcPrecLand pl;
  const uint64_t t = run(pl, 0, 2.5, 0.1, still, always);
  ASSERT_TRUE(pl.estimate().acquired());
  pl.take_events();
  pl.update(hover(t), {target(t, Eigen::Vector3d(0.5, -0.3, 5))}, true);
  EXPECT_TRUE(pl.take_events().empty());  // no "Init Failed"
  const auto sp = pl.land_setpoint(hover(t));
  ASSERT_TRUE(sp && sp->pos_ne_m);
  EXPECT_NEAR(sp->pos_ne_m->x(), 0.5, 0.01);
  EXPECT_NEAR(sp->pos_ne_m->y(), -0.3, 0.01);
  EXPECT_FALSE(sp->descent_mps);  // LAND's own descent schedule
  EXPECT_FALSE(sp->yaw_rad);      // no yaw alignment
}

TEST(AcPrecLand, StepReportsThroughTheControllersStatusText) {
  FlightController fc(params_x8());
  AcPrecLand pl;
  fc.update(hover(0));
  ASSERT_EQ(fc.set_mode(Mode::guided), CommandResult::accepted);
  ASSERT_EQ(fc.arm(), CommandResult::accepted);
  ASSERT_EQ(fc.set_mode(Mode::land), CommandResult::accepted);
  fc.take_status_texts();
  pl.step(fc, {});
  bool init_failed = false;
  for (const StatusText& s : fc.take_status_texts())
    init_failed = init_failed || (s.text.rfind("PrecLand: Init Failed", 0) == 0 && s.severity == 4);
  EXPECT_TRUE(init_failed);
}

}  // namespace
}  // namespace perch::fc
