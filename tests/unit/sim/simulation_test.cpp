// SPDX-License-Identifier: BSD-3-Clause
#include "perch/sim/simulation.hpp"

#include <gtest/gtest.h>

#include "perch/sim/presets.hpp"

namespace perch::sim {
namespace {

SimConfig windy_x8(uint64_t seed) {
  SimConfig c;
  c.airframe = preset_x8();
  c.wind.mean_mps = 4;
  c.wind.gust_mps = 6.7;
  c.seed = seed;
  c.initial = Vehicle::resting(c.airframe, c.terrain, 0, 0, 0);
  c.initial.pos_ned_m.z() -= 3;
  return c;
}

TEST(Simulation, SameSeedReplaysBitForBitAndOtherSeedsDiffer) {
  Simulation a(windy_x8(5)), b(windy_x8(5)), c(windy_x8(6));
  const std::vector<double> u(8, hover_command(preset_x8()));
  for (int i = 0; i < 400; ++i) {
    a.step(u);
    b.step(u);
    c.step(u);
  }
  EXPECT_EQ(a.time_us(), 1000000u);
  EXPECT_EQ(a.truth().body.pos_ned_m, b.truth().body.pos_ned_m);
  EXPECT_EQ(a.sensors().imu.gyro_body_radps, b.sensors().imu.gyro_body_radps);
  EXPECT_EQ(a.sensors().nav.pos_ned_m, b.sensors().nav.pos_ned_m);
  EXPECT_NE(a.truth().body.pos_ned_m, c.truth().body.pos_ned_m);
}

TEST(Simulation, DetectsTouchdownAfterFlight) {
  SimConfig cfg = windy_x8(1);
  cfg.wind = WindConfig{};
  cfg.initial.pos_ned_m.z() += 2.5;  // 0.5 m above the resting height
  Simulation sim(cfg);
  const std::vector<double> off(8, 0.0);
  for (int i = 0; i < 400 && !sim.truth().touchdown_time_us; ++i)
    sim.step(off);
  ASSERT_TRUE(sim.truth().touchdown_time_us.has_value());
  // Free fall of 0.5 m takes ≈ 0.32 s.
  EXPECT_NEAR(static_cast<double>(*sim.truth().touchdown_time_us) * 1e-6, 0.32, 0.01);
}

TEST(Simulation, ValidateNamesTheBadField) {
  SimConfig c = windy_x8(1);
  c.physics_dt_us = 700;
  EXPECT_NE(validate(c).find("physics_dt_us"), std::string::npos);
  c = windy_x8(1);
  c.wind.gust_mps = 1;
  EXPECT_NE(validate(c).find("wind.gust_mps"), std::string::npos);
  EXPECT_THROW(Simulation s(c), std::invalid_argument);
  EXPECT_EQ(validate(windy_x8(1)), "");
}

}  // namespace
}  // namespace perch::sim
