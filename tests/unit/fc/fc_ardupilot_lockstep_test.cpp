// SPDX-License-Identifier: BSD-3-Clause
// `--fc ardupilot` in lockstep: the HIL flight controller lands with stock
// ArduCopter's precision landing (perch/fc/ac_precland.hpp) and the
// synthetic camera; a scenario's parameters go to the table that knows them.
#include <gtest/gtest.h>

#include "perch/fc/ac_precland.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/scenario_params.hpp"

namespace perch::hil {
namespace {

Scenario scenario(const std::string& yaml) {
  const ScenarioLoad l = load_scenario_string(yaml, "test.yaml");
  EXPECT_TRUE(l.ok());
  return *l.scenario;
}

// Calm air, the start 0.6 m north and 0.4 m west of the pad, frames lost
// at `drop_rate`.
std::string calm(double drop_rate) {
  return "vehicle: x8\nwind: {mean_mps: 0, gust_mps: 0}\n"
         "camera: {rate_hz: 30, latency_ms: {mean: 40, std: 5}, drop_rate: " +
         std::to_string(drop_rate) +
         "}\n"
         "start: {pos_ned_m: [0.6, -0.4, -5.0], scatter_m: 0}\n";
}

TEST(ArduPilotLockstep, LandsOnThePadWithStockPrecisionLanding) {
  RunOptions opt;
  opt.fc = FcKind::ardupilot;
  const RunResult r = run_landing(scenario(calm(0.0)), 0, opt);
  EXPECT_TRUE(r.landed);
  EXPECT_TRUE(r.precision);
  // Calm air, 0.6 × 0.4 m off at the start: the target steers it in.
  EXPECT_LT(r.landing_error_m, 0.05);
  EXPECT_GT(r.fused, 100u);
}

TEST(ArduPilotLockstep, WithoutATargetItLandsWhereItHovered) {
  RunOptions opt;
  opt.fc = FcKind::ardupilot;
  // The camera drops every frame: no target, a normal landing where it hovered.
  const RunResult r = run_landing(scenario(calm(1.0)), 0, opt);
  EXPECT_TRUE(r.landed);
  EXPECT_FALSE(r.precision);
  // Where it hovered: 0.72 m from the pad plus the navigation's drift
  // (GPS-grade, ≈ 1 m σ over minutes), far from the pad in any case.
  EXPECT_GT(r.landing_error_m, 0.3);
  EXPECT_LT(r.landing_error_m, 2.0);
  EXPECT_EQ(r.final_target_state, "none");
}

TEST(ArduPilotLockstep, ScenarioParamsGoToTheTableThatKnowsThem) {
  const Scenario s =
      scenario("vehicle: x8\nparams:\n  PLND_SLOW_ALT: 1.0\n  PLND_LAG: 0.05\n  PLND_NOPE: 1\n");
  // PLND_SLOW_ALT is the firmware library's, PLND_LAG ArduCopter's: both
  // fine; PLND_NOPE is no one's.
  const std::vector<util::Error> errs = check_scenario_params(s);
  ASSERT_EQ(errs.size(), 1u);
  EXPECT_EQ(errs[0].key, "params.PLND_NOPE");
  EXPECT_EQ(errs[0].line, 5);

  fc::AcPrecLand ac;
  fc::ParamStore store;
  store.add(ac.param_source());
  apply_scenario_params(s, store, FcKind::ardupilot);
  EXPECT_DOUBLE_EQ(ac.params().lag_s, 0.05);
}

// perch's former PLND_YAW_ALIGN (a bool) and PLND_LAG_S are refused, naming
// the new names, for both kinds: PLND_YAW_ALIGN is also ArduCopter's sensor
// yaw in cdeg, and a file written for perch's switch must not set that.
TEST(ArduPilotLockstep, FormerPerchParameterNamesAreRefusedNamingTheNewOnes) {
  const Scenario s = scenario(
      "vehicle: x8\nparams:\n  PLND_YAW_ALIGN: 1\n  PLND_LAG_S: 0.05\n  PLND_YAW_TO_PAD: 0\n"
      "  PLND_FIXED_LAG_S: 0.05\n");
  const std::vector<util::Error> errs = check_scenario_params(s);
  ASSERT_EQ(errs.size(), 2u);
  EXPECT_EQ(errs[0].key, "params.PLND_YAW_ALIGN");
  EXPECT_EQ(errs[0].line, 3);
  EXPECT_NE(errs[0].problem.find("renamed to PLND_YAW_TO_PAD"), std::string::npos)
      << errs[0].problem;
  EXPECT_EQ(errs[1].key, "params.PLND_LAG_S");
  EXPECT_NE(errs[1].problem.find("renamed to PLND_FIXED_LAG_S"), std::string::npos)
      << errs[1].problem;
  fc::AcPrecLand ac;
  fc::ParamStore store;
  store.add(ac.param_source());
  EXPECT_EQ(apply_scenario_params(s, store, FcKind::ardupilot).size(), 2u);
  EXPECT_DOUBLE_EQ(ac.params().yaw_align_rad, 0.0);  // ArduCopter's was not set
}

// The companion's latency hold (companion/link latency_hold.hpp) in the
// lockstep path: with L above the pipeline's latency nothing is late and the
// FC's PLND_LAG is L; with L below it every frame is late (sent at once).
TEST(ArduPilotLockstep, TheCompanionsHoldFeedsStockPrecisionLanding) {
  RunOptions opt;
  opt.fc = FcKind::ardupilot;
  opt.latency_hold_us = 80'000;  // latency 40 ± 5 ms
  const RunResult r = run_landing(scenario(calm(0.0)), 0, opt);
  EXPECT_TRUE(r.landed);
  EXPECT_TRUE(r.precision);
  EXPECT_LT(r.landing_error_m, 0.05);
  EXPECT_GT(r.fused, 100u);
  EXPECT_EQ(r.hold_late, 0u);
  opt.latency_hold_us = 20'000;
  const RunResult late = run_landing(scenario(calm(0.0)), 0, opt);
  EXPECT_GT(late.hold_late, 100u);
  EXPECT_EQ(late.hold_late, late.camera.delivered);
}

// --fc-param: a parameter made wrong changes what the FC does; a name it
// does not have fails the run, saying which.
TEST(ArduPilotLockstep, FcParamOverridesAreAppliedOrNamed) {
  RunOptions opt;
  opt.fc = FcKind::ardupilot;
  std::string why;
  ASSERT_TRUE(parse_fc_param("PLND_TYPE=2", &opt, &why));  // no MAVLink back end
  const RunResult r = run_landing(scenario(calm(0.0)), 0, opt);
  EXPECT_FALSE(r.precision);
  EXPECT_EQ(r.fused, 0u);
  RunOptions bad;
  bad.fc = FcKind::ardupilot;
  ASSERT_TRUE(parse_fc_param("PLND_NOPE=1", &bad, &why));
  const RunResult b = run_landing(scenario(calm(0.0)), 0, bad);
  EXPECT_EQ(b.final_target_state, "BAD_FC_PARAM: PLND_NOPE: unknown parameter");
  EXPECT_FALSE(b.landed);
  EXPECT_FALSE(parse_fc_param("PLND_LAG", &bad, &why));
  EXPECT_NE(why.find("NAME=VALUE"), std::string::npos);
  EXPECT_FALSE(parse_fc_param("PLND_LAG=abc", &bad, &why));
  EXPECT_FALSE(parse_latency_hold_ms("300", &bad, &why));
  EXPECT_TRUE(parse_latency_hold_ms("80", &bad, &why));
  EXPECT_EQ(bad.latency_hold_us, 80'000);
}

}  // namespace
}  // namespace perch::hil
