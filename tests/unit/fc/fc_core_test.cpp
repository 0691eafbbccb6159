// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the flight-controller building blocks and command handling.
#include <cmath>

#include <gtest/gtest.h>

#include "perch/fc/control_math.hpp"
#include "perch/fc/flight_controller.hpp"
#include "perch/fc/mixer.hpp"
#include "perch/fc/modes.hpp"
#include "perch/fc/tuning.hpp"
#include "perch/sim/presets.hpp"
#include "perch/sim/rotor.hpp"

namespace perch::fc {
namespace {

TEST(SqrtController, LinearNearAndSqrtFarAndNeverOvershoots) {
  EXPECT_DOUBLE_EQ(sqrt_controller(0.1, 2.0, 4.0, 0.0025), 0.2);  // linear below a/k² = 1
  // Far: a velocity the vehicle can stop from at accel_max.
  const double v = sqrt_controller(10.0, 2.0, 4.0, 0.0025);
  EXPECT_NEAR(v, std::sqrt(2 * 4.0 * (10.0 - 0.5)), 1e-12);
  EXPECT_DOUBLE_EQ(sqrt_controller(-10.0, 2.0, 4.0, 0.0025), -v);
  // Continuous at the switch point.
  EXPECT_NEAR(sqrt_controller(1.0 + 1e-9, 2.0, 4.0, 0.0025), 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(sqrt_controller(1e-4, 2.0, 4.0, 1.0), 1e-4);  // ≤ e/dt
}

TEST(Pid, IntegratorLimitsAndAntiWindup) {
  Pid pid({1.0, 2.0, 0.0, 0.0, 0.5, 0.0, 20.0});
  for (int i = 0; i < 1000; ++i)
    pid.update(1.0, 0.0, 0.01);
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.5);  // imax
  pid.reset();
  for (int i = 0; i < 10; ++i)
    pid.update(1.0, 0.0, 0.01, +1);  // saturated high
  EXPECT_DOUBLE_EQ(pid.integrator(), 0.0);
  for (int i = 0; i < 10; ++i)
    pid.update(-1.0, 0.0, 0.01, +1);  // may unwind
  EXPECT_LT(pid.integrator(), 0.0);
}

TEST(Mixer, FactorsProducePureTorquesOnTheSimulatedFrames) {
  struct Case {
    FrameClass f;
    sim::Airframe a;
  };
  for (const Case& c : {Case{FrameClass::quad_x, sim::preset_qav210()},
                        Case{FrameClass::octa_quad_x, sim::preset_x8()}}) {
    const std::vector<MotorFactor> f = frame_factors(c.f);
    ASSERT_EQ(f.size(), c.a.rotors.size());
    // Roll demand on the simulated geometry: torque about x only, positive.
    auto torque = [&](double r, double p, double y) {
      Eigen::Vector3d tau = Eigen::Vector3d::Zero();
      for (size_t i = 0; i < f.size(); ++i) {
        const double dt =
            (r * f[i].roll + p * f[i].pitch + y * f[i].yaw) * c.a.rotors[i].thrust_max_n;
        const sim::RotorSpec& s = c.a.rotors[i];
        tau += s.pos_body_m.cross(Eigen::Vector3d(0, 0, -dt));
        tau.z() += static_cast<int>(s.spin) * s.torque_per_thrust_m * dt;
      }
      return tau;
    };
    const Eigen::Vector3d tr = torque(0.1, 0, 0), tp = torque(0, 0.1, 0), ty = torque(0, 0, 0.1);
    EXPECT_GT(tr.x(), 0);
    EXPECT_NEAR(tr.y(), 0, 1e-9);
    EXPECT_GT(tp.y(), 0);
    EXPECT_NEAR(tp.x(), 0, 1e-9);
    EXPECT_GT(ty.z(), 0);
    EXPECT_NEAR(ty.x(), 0, 1e-9);
    EXPECT_NEAR(ty.y(), 0, 1e-9);
  }
}

TEST(Mixer, SaturationKeepsAttitudeAndReportsLimits) {
  Mixer m(FrameClass::quad_x, OutputParams{});
  const std::vector<double> u = m.mix(0.0, 0.0, 0.0, 0.5);
  for (double x : u)
    EXPECT_DOUBLE_EQ(x, m.thrust_to_actuator(0.5));
  EXPECT_FALSE(m.limits().roll_pitch);
  const std::vector<double> hi = m.mix(0.3, 0.0, 0.0, 1.0);
  EXPECT_TRUE(m.limits().throttle_upper);
  // Roll difference preserved: right motors (factor −0.5) below left (+0.5).
  EXPECT_LT(hi[0], hi[2]);
  for (double x : hi)
    EXPECT_LE(x, OutputParams{}.spin_max + 1e-12);
  m.mix(0.0, 0.0, 0.0, -0.2);
  EXPECT_TRUE(m.limits().throttle_lower);
  m.mix(0.5, 0.0, 1.0, 0.5);
  EXPECT_TRUE(m.limits().yaw);
}

// Throttle priority (touchdown): a yaw demand that does not fit under the
// collective is shrunk, not given room by raising the collective (which
// would unload the feet); a demand that fits is mixed as without it.
TEST(Mixer, ThrottlePriorityShrinksAttitudeInsteadOfRaisingTheCollective) {
  Mixer m(FrameClass::quad_x, OutputParams{});
  const std::vector<double> raised = m.mix(0.0, 0.0, 0.6, 0.1);
  EXPECT_TRUE(m.limits().throttle_lower);  // the collective was raised
  const std::vector<double> kept = m.mix(0.0, 0.0, 0.6, 0.1, true);
  EXPECT_FALSE(m.limits().throttle_lower);
  EXPECT_TRUE(m.limits().yaw);
  double kept_max = 0, raised_max = 0, kept_min = 1;
  for (size_t i = 0; i < kept.size(); ++i) {
    kept_max = std::max(kept_max, kept[i]);
    kept_min = std::min(kept_min, kept[i]);
    raised_max = std::max(raised_max, raised[i]);
  }
  EXPECT_LT(kept_max, raised_max);
  EXPECT_GE(kept_min, m.thrust_to_actuator(0.0) - 1e-12);
  EXPECT_GT(kept_max, m.thrust_to_actuator(0.1));  // yaw kept, only smaller
  const std::vector<double> small = m.mix(0.0, 0.0, 0.05, 0.3);
  EXPECT_EQ(m.mix(0.0, 0.0, 0.05, 0.3, true), small);
}

TEST(Modes, CustomModeNumbersAndBaseModeFlags) {
  EXPECT_EQ(static_cast<uint32_t>(Mode::stabilize), 0u);
  EXPECT_EQ(static_cast<uint32_t>(Mode::guided), 4u);
  EXPECT_EQ(static_cast<uint32_t>(Mode::loiter), 5u);
  EXPECT_EQ(static_cast<uint32_t>(Mode::rtl), 6u);
  EXPECT_EQ(static_cast<uint32_t>(Mode::land), 9u);
  EXPECT_EQ(mode_from_custom(9), Mode::land);
  EXPECT_FALSE(mode_from_custom(3).has_value());  // AUTO is not simulated
  EXPECT_EQ(base_mode(Mode::guided, true), 1 | 8 | 16 | 64 | 128);
  EXPECT_EQ(base_mode(Mode::stabilize, false), 1 | 16 | 64);
}

TEST(Commands, ArduCopterPreconditions) {
  FlightController fc(params_qav210());
  FcInput in;
  fc.update(in);
  EXPECT_EQ(fc.takeoff(5), CommandResult::denied);  // not GUIDED, not armed
  EXPECT_EQ(fc.set_mode(Mode::land), CommandResult::accepted);
  EXPECT_EQ(fc.arm(), CommandResult::denied);  // LAND is not armable
  EXPECT_EQ(fc.set_mode(Mode::guided), CommandResult::accepted);
  EXPECT_EQ(fc.set_guided_position({0, 0, -5}, std::nullopt), CommandResult::temporarily_rejected);
  EXPECT_EQ(fc.arm(), CommandResult::accepted);
  EXPECT_TRUE(fc.status().armed);
  EXPECT_EQ(fc.takeoff(-1), CommandResult::denied);
  EXPECT_EQ(fc.takeoff(5), CommandResult::accepted);
  in.time_us = 2500;
  fc.update(in);
  EXPECT_EQ(fc.status().landed_state, LandedState::takeoff);
  EXPECT_EQ(fc.disarm(), CommandResult::denied);  // flying: needs force
  EXPECT_EQ(fc.disarm(true), CommandResult::accepted);
  in.nav_healthy = false;
  in.time_us = 5000;
  fc.update(in);
  EXPECT_EQ(fc.set_mode(Mode::loiter), CommandResult::denied);  // needs position
  EXPECT_EQ(fc.set_mode(Mode::stabilize), CommandResult::accepted);
  bool saw_arming = false;
  for (const StatusText& t : fc.take_status_texts())
    saw_arming |= t.text == "Arming motors";
  EXPECT_TRUE(saw_arming);
  EXPECT_TRUE(fc.take_status_texts().empty());
}

TEST(Commands, CrashCheckDisarmsAVehicleOnItsBackAfterTwoSeconds) {
  // ArduCopter's crash check: > 30° off the attitude target for 2 s, slower
  // than 10 m/s, outside STABILIZE. Here the vehicle lies on its back.
  FlightController fc(params_qav210());
  FcInput in;
  fc.update(in);
  ASSERT_EQ(fc.set_mode(Mode::guided), CommandResult::accepted);
  ASSERT_EQ(fc.arm(), CommandResult::accepted);
  ASSERT_EQ(fc.takeoff(3), CommandResult::accepted);
  in.q_ned_body = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  auto run = [&](double seconds) {
    for (double t = 0; t < seconds; t += 0.0025) {
      in.time_us += 2500;
      fc.update(in);
    }
  };
  run(1.9);
  EXPECT_TRUE(fc.status().armed);
  run(0.2);
  EXPECT_FALSE(fc.status().armed);
  EXPECT_EQ(fc.status().crash_disarms, 1u);
  bool saw_crash = false;
  for (const StatusText& t : fc.take_status_texts())
    saw_crash |= t.text == "Crash: Disarming";
  EXPECT_TRUE(saw_crash);

  // Tumbling through the air faster than 10 m/s is not a crash (yet).
  FlightController fast(params_qav210());
  in = FcInput{};
  fast.update(in);
  ASSERT_EQ(fast.set_mode(Mode::guided), CommandResult::accepted);
  ASSERT_EQ(fast.arm(), CommandResult::accepted);
  ASSERT_EQ(fast.takeoff(3), CommandResult::accepted);
  in.q_ned_body = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));
  in.vel_ned_mps = {0, 0, -12};
  for (int i = 0; i < 1200; ++i) {
    in.time_us += 2500;
    fast.update(in);
  }
  EXPECT_TRUE(fast.status().armed);
  EXPECT_EQ(fast.status().crash_disarms, 0u);
}

}  // namespace
}  // namespace perch::fc
