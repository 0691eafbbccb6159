// SPDX-License-Identifier: BSD-3-Clause
// Closed-loop tests: the flight-controller core flying the simulated vehicle.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "perch/fc/tuning.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/sim/presets.hpp"

namespace perch::hil {
namespace {

struct Vehicle {
  const char* name;
  sim::Airframe (*airframe)();
  fc::FcParams (*params)();
};
const Vehicle kVehicles[] = {{"x8", sim::preset_x8, fc::params_x8},
                             {"qav210", sim::preset_qav210, fc::params_qav210}};

sim::SimConfig config(const Vehicle& v, uint64_t seed, double wind_mean = 0, double gust = 0) {
  sim::SimConfig c;
  c.airframe = v.airframe();
  c.wind.mean_mps = wind_mean;
  c.wind.gust_mps = std::max(gust, wind_mean);
  c.wind.direction_deg = 270;
  c.seed = seed;
  c.initial = sim::Vehicle::resting(c.airframe, c.terrain, 0, 0, 0);
  return c;
}

void take_off(ClosedLoop& loop, double alt_m) {
  ASSERT_EQ(loop.fc().set_mode(fc::Mode::guided), fc::CommandResult::accepted);
  ASSERT_EQ(loop.fc().arm(), fc::CommandResult::accepted);
  ASSERT_EQ(loop.fc().takeoff(alt_m), fc::CommandResult::accepted);
}

class ClosedLoopTest : public ::testing::TestWithParam<Vehicle> {};

TEST_P(ClosedLoopTest, TakesOffToFiveMetresAndHovers) {
  ClosedLoop loop(config(GetParam(), 1), GetParam().params());
  take_off(loop, 5.0);
  loop.run_for(12.0);
  const auto& truth = loop.sim().truth();
  const double alt = -truth.body.pos_ned_m.z();
  const double ground_cg = -sim::Vehicle::resting(GetParam().airframe(), {}, 0, 0, 0).pos_ned_m.z();
  EXPECT_EQ(loop.fc().status().landed_state, fc::LandedState::in_air);
  // The altitude is held on the navigation solution: truth differs by the
  // change of its vertical error since arming.
  const double nav_alt =
      -(loop.fc().last_input().pos_ned_m.z() - loop.fc().status().home_ned_m.z());
  EXPECT_NEAR(nav_alt, 5.0, 0.1);
  EXPECT_NEAR(alt - ground_cg, 5.0, 1.0);
  EXPECT_LT(truth.body.vel_ned_mps.norm(), 0.1);
  // Hover throttle learnt from the initial MOT_THST_HOVER 0.35.
  EXPECT_GT(loop.fc().status().thr_hover, 0.2);
  EXPECT_LT(loop.fc().status().thr_hover, 0.34);
}

TEST_P(ClosedLoopTest, LandsVerticallyAtArduCopterSpeedsAndDisarms) {
  ClosedLoop loop(config(GetParam(), 2), GetParam().params());
  take_off(loop, 15.0);
  loop.run_for(12.0);
  const Eigen::Vector2d entry = loop.sim().truth().body.pos_ned_m.head<2>();
  ASSERT_EQ(loop.fc().set_mode(fc::Mode::land), fc::CommandResult::accepted);
  double max_high = 0, max_low = 0;
  const bool landed = loop.run_until(
      [&] {
        const double h = -loop.fc().last_input().pos_ned_m.z() + loop.fc().status().home_ned_m.z();
        const double vd = loop.sim().truth().body.vel_ned_mps.z();
        if (h > 11) max_high = std::max(max_high, vd);
        if (h < 9 && h > 1) max_low = std::max(max_low, vd);
        return !loop.fc().status().armed;
      },
      60.0);
  ASSERT_TRUE(landed);
  EXPECT_NEAR(max_high, 1.5, 0.15);  // WPNAV_SPEED_DN above LAND_ALT_LOW
  EXPECT_NEAR(max_low, 0.5, 0.1);    // LAND_SPEED below
  EXPECT_EQ(loop.sim().truth().feet_in_contact, 4);
  ASSERT_TRUE(loop.sim().truth().touchdown_time_us.has_value());
  // Disarmed within a few seconds of touchdown, not after DISARM_DELAY.
  EXPECT_LT(loop.time_s() - *loop.sim().truth().touchdown_time_us * 1e-6, 4.0);
  // Vertical: the horizontal drift is the navigation error's wander only.
  EXPECT_LT((loop.sim().truth().touchdown_pos_ned_m.head<2>() - entry).norm(), 0.3);
  bool saw_land_complete = false;
  for (const auto& t : loop.fc().take_status_texts())
    saw_land_complete |= t.text == "Land complete";
  EXPECT_TRUE(saw_land_complete);
}

TEST_P(ClosedLoopTest, HoldsPositionInThePapersWind) {
  ClosedLoop loop(config(GetParam(), 3, 5.4, 6.7), GetParam().params());
  take_off(loop, 5.0);
  loop.run_for(15.0);
  // Truth error against the target, with the navigation error (what the
  // controller cannot know about) removed.
  double sum_sq = 0, worst = 0;
  int n = 0;
  while (loop.time_s() < 75.0) {
    loop.step();
    const Eigen::Vector3d nav_err = loop.sim().nav().pos_error_ned_m();
    const Eigen::Vector3d e =
        loop.sim().truth().body.pos_ned_m + nav_err - loop.fc().status().pos_target_ned_m;
    sum_sq += e.head<2>().squaredNorm();
    worst = std::max(worst, e.head<2>().norm());
    ++n;
  }
  const double rms = std::sqrt(sum_sq / n);
  EXPECT_LT(rms, 0.35) << GetParam().name;
  EXPECT_LT(worst, 1.0) << GetParam().name;
  EXPECT_GT(rms, 0.005) << GetParam().name;  // the wind does move it
  EXPECT_EQ(loop.fc().status().landed_state, fc::LandedState::in_air);
}

TEST_P(ClosedLoopTest, ReturnsToLaunchAndLands) {
  ClosedLoop loop(config(GetParam(), 4), GetParam().params());
  take_off(loop, 5.0);
  loop.run_for(8.0);
  const Eigen::Vector3d home = loop.fc().status().home_ned_m;
  ASSERT_EQ(loop.fc().set_guided_position(home + Eigen::Vector3d(10, 5, -5), std::nullopt),
            fc::CommandResult::accepted);
  loop.run_for(10.0);
  ASSERT_EQ(loop.fc().set_mode(fc::Mode::rtl), fc::CommandResult::accepted);
  double max_alt = 0;
  const bool done = loop.run_until(
      [&] {
        max_alt = std::max(max_alt, home.z() - loop.fc().last_input().pos_ned_m.z());
        return !loop.fc().status().armed;
      },
      90.0);
  ASSERT_TRUE(done);
  EXPECT_NEAR(max_alt, 15.0, 0.5);  // RTL_ALT
  const Eigen::Vector2d err = loop.fc().last_input().pos_ned_m.head<2>() - home.head<2>();
  EXPECT_LT(err.norm(), 0.5);
}

TEST_P(ClosedLoopTest, GuidedVelocityTimesOutToAHold) {
  ClosedLoop loop(config(GetParam(), 5), GetParam().params());
  take_off(loop, 5.0);
  loop.run_for(8.0);
  ASSERT_EQ(loop.fc().set_guided_velocity({1.0, 0, 0}, std::nullopt), fc::CommandResult::accepted);
  loop.run_for(2.5);
  EXPECT_NEAR(loop.fc().last_input().vel_ned_mps.x(), 1.0, 0.15);
  loop.run_for(4.0);  // GUID_TIMEOUT 3 s: stops and holds
  EXPECT_LT(loop.sim().truth().body.vel_ned_mps.norm(), 0.15);
}

TEST_P(ClosedLoopTest, StabilizeLevelsWithCentredSticks) {
  ClosedLoop loop(config(GetParam(), 6), GetParam().params());
  take_off(loop, 5.0);
  loop.run_for(8.0);
  fc::PilotInput pilot;
  pilot.throttle = loop.fc().status().thr_hover;
  pilot.roll = 0.5;  // 15°
  loop.fc().set_pilot(pilot);
  ASSERT_EQ(loop.fc().set_mode(fc::Mode::stabilize), fc::CommandResult::accepted);
  loop.run_for(0.6);
  EXPECT_NEAR(sim::euler_rpy_rad(loop.sim().truth().body.q_ned_body).x(), 15.0 * M_PI / 180, 0.03);
  pilot.roll = 0;
  loop.fc().set_pilot(pilot);
  loop.run_for(1.0);
  EXPECT_NEAR(sim::euler_rpy_rad(loop.sim().truth().body.q_ned_body).x(), 0.0, 0.01);
}

TEST_P(ClosedLoopTest, IdleOnTheGroundAutoDisarmsAfterTheDelay) {
  ClosedLoop loop(config(GetParam(), 7), GetParam().params());
  ASSERT_EQ(loop.fc().set_mode(fc::Mode::loiter), fc::CommandResult::accepted);
  ASSERT_EQ(loop.fc().arm(), fc::CommandResult::accepted);
  loop.run_for(9.5);
  EXPECT_TRUE(loop.fc().status().armed);
  for (double u : loop.fc().update(to_fc_input(loop.sim().sensors(), std::nullopt)))
    EXPECT_DOUBLE_EQ(u, GetParam().params().output.spin_arm);
  loop.run_for(1.0);
  EXPECT_FALSE(loop.fc().status().armed);
  EXPECT_EQ(loop.sim().truth().feet_in_contact, 4);
}

INSTANTIATE_TEST_SUITE_P(Presets, ClosedLoopTest, ::testing::ValuesIn(kVehicles),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace perch::hil
