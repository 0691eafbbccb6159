// SPDX-License-Identifier: BSD-3-Clause
// RTL to a home above the ground: the vehicle armed on a structure (the beam
// missions re-arm on a pad 3 m up, and the flight controller re-homes there,
// as ArduCopter does). The navigation solution then drifts (GPS-grade: the
// beam world has a 1 m horizontal bias), so the RTL's final descent above
// "home" comes down beside the beam or on its edge. The simulated vehicle and
// the real controller; only the navigation's horizontal error is set by the
// test (a step at the start of the RTL) instead of drawn, so that the
// vehicle reaches the case each test names.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "perch/fc/tuning.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/sim/presets.hpp"

namespace perch::hil {
namespace {

constexpr double kBeamTopDown_m = -3.0;  // top face 3 m above the ground
constexpr double kBeamWidth_m = 0.305;   // the paper's beam
constexpr double kQav210FootHalf_m = 0.07;

struct Flight {
  sim::Simulation sim;
  fc::FlightController fc;
  Eigen::Vector3d nav_error_ned_m = Eigen::Vector3d::Zero();
  // Worst moments, from truth.
  double max_soft_agl_in_air_m = 0;  // touchdown suspected with no foot down
  double max_tilt_rad = 0;

  explicit Flight(const sim::SimConfig& c) : sim(c), fc(fc::params_qav210()) {
    sim.step(std::vector<double>(c.airframe.rotors.size(), 0.0));
    fc.update(to_fc_input(sim.sensors(), std::nullopt));
  }
  void step() {
    fc::FcInput in = to_fc_input(sim.sensors(), std::nullopt);
    in.pos_ned_m += nav_error_ned_m;
    sim.step(fc.update(in));
    const sim::Truth& t = sim.truth();
    if (fc.status().touchdown_suspected && t.feet_in_contact == 0)
      max_soft_agl_in_air_m = std::max(max_soft_agl_in_air_m, sim.vehicle().cg_agl_m());
    max_tilt_rad = std::max(max_tilt_rad,
                            std::acos(std::min(1.0, t.body.q_ned_body.toRotationMatrix()(2, 2))));
  }
  void run_for(double s) {
    const uint64_t end = sim.time_us() + static_cast<uint64_t>(s * 1e6);
    while (sim.time_us() < end)
      step();
  }
  template <class Done>
  bool run_until(Done&& done, double timeout_s) {
    const uint64_t end = sim.time_us() + static_cast<uint64_t>(timeout_s * 1e6);
    while (sim.time_us() < end && !done())
      step();
    return done();
  }
};

sim::SimConfig beam_world() {
  sim::SimConfig c;
  c.airframe = sim::preset_qav210();
  c.nav.pos_h_sigma_m = 0;  // the test sets the horizontal error
  c.nav.pos_v_sigma_m = 0.02;
  sim::TerrainBox beam;
  beam.length_m = 1.825;
  beam.width_m = kBeamWidth_m;
  beam.top_down_m = kBeamTopDown_m;
  c.terrain.boxes.push_back(beam);
  c.initial = sim::Vehicle::resting(c.airframe, c.terrain, 0, 0, 0);
  return c;
}

// Armed on the beam, off to the side, then RTL with the navigation drifted
// `drift_east_m` (the vehicle believes it is west of where it is).
void arm_on_the_beam_fly_away_and_rtl(Flight& f, double drift_east_m) {
  ASSERT_EQ(f.fc.set_mode(fc::Mode::guided), fc::CommandResult::accepted);
  ASSERT_EQ(f.fc.arm(), fc::CommandResult::accepted);
  ASSERT_NEAR(f.fc.status().home_ned_m.z(), f.sim.truth().body.pos_ned_m.z(), 0.1);
  ASSERT_LT(f.fc.status().home_ned_m.z(), kBeamTopDown_m + 0.5);  // home 2.5+ m up
  ASSERT_EQ(f.fc.takeoff(3.0), fc::CommandResult::accepted);
  f.run_for(6.0);
  ASSERT_EQ(
      f.fc.set_guided_position(f.fc.status().home_ned_m + Eigen::Vector3d(6, 3, -3), std::nullopt),
      fc::CommandResult::accepted);
  f.run_for(8.0);
  f.nav_error_ned_m = Eigen::Vector3d(0, -drift_east_m, 0);
  ASSERT_EQ(f.fc.set_mode(fc::Mode::rtl), fc::CommandResult::accepted);
}

TEST(RaisedHome, RtlBesideTheStructureDescendsBelowHomeToTheGround) {
  Flight f(beam_world());
  ASSERT_NO_FATAL_FAILURE(arm_on_the_beam_fly_away_and_rtl(f, 1.0));
  const double home_down_m = f.fc.status().home_ned_m.z();
  double below_home_max_mps = 0, lowest_nav_below_home_m = 0;
  const bool disarmed = f.run_until(
      [&] {
        const double below_m = f.fc.last_input().pos_ned_m.z() - home_down_m;
        lowest_nav_below_home_m = std::max(lowest_nav_below_home_m, below_m);
        if (below_m > 0.5 && f.sim.vehicle().cg_agl_m() > 0.5)
          below_home_max_mps = std::max(below_home_max_mps, f.sim.truth().body.vel_ned_mps.z());
        return !f.fc.status().armed;
      },
      90.0);
  ASSERT_TRUE(disarmed);
  // It came down past the home altitude at LAND_SPEED, all the way.
  EXPECT_GT(lowest_nav_below_home_m, 2.7);
  EXPECT_NEAR(below_home_max_mps, 0.5, 0.1);
  // On the ground beside the beam, upright, within seconds of touching it.
  const sim::Truth& t = f.sim.truth();
  EXPECT_EQ(t.feet_in_contact, 4);
  EXPECT_NEAR(f.sim.vehicle().cg_agl_m(),
              sim::Vehicle::resting(f.sim.config().airframe, {}, 0, 0, 0).pos_ned_m.z() * -1, 0.02);
  ASSERT_TRUE(t.touchdown_time_us.has_value());
  EXPECT_LT(f.sim.time_us() * 1e-6 - *t.touchdown_time_us * 1e-6, 4.0);
  EXPECT_LT(f.max_tilt_rad, 0.6);
  // Touchdown is suspected at the impact (touchdown.hpp): the gear's
  // rebound may lift the feet off for a tick, at the resting height (the
  // QAV210's CG rests 7 cm up), never higher.
  EXPECT_LT(f.max_soft_agl_in_air_m,
            -sim::Vehicle::resting(f.sim.config().airframe, {}, 0, 0, 0).pos_ned_m.z() + 0.01);
  EXPECT_EQ(f.fc.status().crash_disarms, 0u);
}

TEST(RaisedHome, RtlOntoTheBeamsEdgeNeverSpoolsDownInTheAir) {
  // CG 4 cm past the edge: the west feet land on the beam, the east ones over
  // 3 m of air. The frame tips off the edge and falls; touchdown must not be
  // suspected while no foot is down (the old rule latched on "not sinking"
  // after the beam kicked the vehicle up, and spooled the motors to idle
  // 3.5 m above the ground).
  const double drift_m = kBeamWidth_m / 2 + 0.04;
  ASSERT_LT(drift_m - kQav210FootHalf_m, kBeamWidth_m / 2);  // west feet on the beam
  Flight f(beam_world());
  ASSERT_NO_FATAL_FAILURE(arm_on_the_beam_fly_away_and_rtl(f, drift_m));
  bool touched_the_beam = false;
  f.run_until(
      [&] {
        touched_the_beam |= f.sim.truth().feet_in_contact > 0 &&
                            f.sim.truth().body.pos_ned_m.z() < kBeamTopDown_m + 0.1;
        return !f.fc.status().armed;
      },
      60.0);
  EXPECT_TRUE(touched_the_beam);
  EXPECT_LT(f.max_soft_agl_in_air_m, 0.3) << "touchdown suspected in the air";
}

}  // namespace
}  // namespace perch::hil
