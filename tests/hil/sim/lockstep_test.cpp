// SPDX-License-Identifier: BSD-3-Clause
// Lockstep precision landings (label hil): the simulated vehicle and flight
// controller hosting the firmware library, LANDING_TARGETs through the real
// encoder and parser, a few runs per case.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "perch/fc/precland_host.hpp"
#include "perch/hil/campaign.hpp"
#include "perch/hil/landing_run.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/scenario_params.hpp"

namespace perch::hil {
namespace {

std::string src(const std::string& rel) {
  const char* s = std::getenv("PERCH_SOURCE_DIR");
  return std::string(s ? s : ".") + "/" + rel;
}
std::string bin(const std::string& prog) {
  const char* b = std::getenv("PERCH_BIN_DIR");
  return std::string(b ? b : "build/bin") + "/" + prog;
}

Scenario scenario(const std::string& name) {
  const ScenarioLoad l = load_scenario_file(src("hil/scenarios/" + name + ".yaml"));
  EXPECT_TRUE(l.ok());
  return *l.scenario;
}

TEST(Lockstep, PaperX8RunsLandPreciselyAndReplayBitForBit) {
  const Scenario s = scenario("paper-x8");
  std::vector<RunResult> runs;
  for (uint32_t i = 0; i < 4; ++i)
    runs.push_back(run_landing(s, i));
  for (const RunResult& r : runs) {
    EXPECT_TRUE(r.landed) << r.run;
    EXPECT_TRUE(r.precision) << r.run;
    EXPECT_LT(r.landing_error_m, 0.10) << r.run;  // paper-x8 max over 100 runs: 9.7 cm
    EXPECT_LT(std::abs(r.yaw_error_deg), 6.0) << r.run;
    EXPECT_LT(r.est_rmse_m, 0.05) << r.run;
    EXPECT_GT(r.fused, 100u) << r.run;
    EXPECT_LT(r.time_to_land_s, 30.0) << r.run;
  }
  const RunResult again = run_landing(s, 2);
  EXPECT_EQ(again.landing_error_m, runs[2].landing_error_m);
  EXPECT_EQ(again.ticks, runs[2].ticks);
  EXPECT_EQ(again.fused, runs[2].fused);
}

TEST(ScenarioParams, AreSetBeforeTheRunAndBadOnesNameFileLineAndKey) {
  const ScenarioLoad l = load_scenario_string(
      "vehicle: x8\nparams:\n  PLND_FINAL_SPD: 0.4\n  PLND_NOPE: 1\n  PSC_VELXY_P: 99\n",
      "test.yaml");
  ASSERT_TRUE(l.ok());
  ASSERT_EQ(l.scenario->params.size(), 3u);
  const std::vector<util::Error> errs = check_scenario_params(*l.scenario);
  ASSERT_EQ(errs.size(), 2u);
  EXPECT_EQ(errs[0].file, "test.yaml");
  EXPECT_EQ(errs[0].line, 4);
  EXPECT_EQ(errs[0].key, "params.PLND_NOPE");
  EXPECT_NE(errs[0].problem.find("unknown parameter"), std::string::npos);
  EXPECT_EQ(errs[1].line, 5);
  EXPECT_NE(errs[1].problem.find("out of range"), std::string::npos) << errs[1].problem;
  // The shipped paper-x8 sets its descent schedule through params, and the
  // store then serves the value a ground station would read back.
  const Scenario s = scenario("paper-x8");
  EXPECT_TRUE(check_scenario_params(s).empty());
  fc::FlightController fc(fc::FcParams{});
  fc::PrecLandHost host(Eigen::Vector3d::Zero());
  fc::ParamStore store;
  store.add(fc.param_source());
  store.add(host.param_source());
  EXPECT_TRUE(apply_scenario_params(s, store).empty());
  EXPECT_NEAR(store.get(*store.find("PLND_SLOW_ALT")), 1.0, 1e-6);   // default 2
  EXPECT_NEAR(store.get(*store.find("PLND_FINAL_SPD")), 0.2, 1e-6);  // not set: the default
}

// The pre-LAND GUIDED hold follows the estimated pad: started 1.2 m off the
// pad in the paper's wind, the hold point is over the pad when LAND starts;
// holding the start point instead leaves it where it started. The start is
// 1.2 m west, the side from which the frame leaning in this wind keeps the
// pad in the C270's real view (43 deg across, the one camera model); from
// 1.2 m east it never sees the pad (issue 19's acquisition case).
TEST(Lockstep, PreLandHoldIsOverThePad) {
  Scenario s = scenario("paper-x8");
  s.start.scatter_m = 0;
  s.start.pos_ned_m = {0.0, -1.2, -5.0};
  RunOptions over;
  const RunResult a = run_landing(s, 0, over);
  RunOptions start_point;
  start_point.hold_over_pad = false;
  const RunResult b = run_landing(s, 0, start_point);
  EXPECT_LT(a.hold_offset_m, 0.10);
  EXPECT_GT(b.hold_offset_m, 1.0);
  EXPECT_TRUE(a.landed);
  EXPECT_LT(a.landing_error_m, 0.10);
}

TEST(Lockstep, LightQuadLandsOnTheBeam) {
  const Scenario s = scenario("paper-qav210-beam");
  for (uint32_t i = 0; i < 2; ++i) {
    const RunResult r = run_landing(s, i);
    EXPECT_TRUE(r.landed) << i;
    // On the 30.5 cm top: the feet (±7 cm) must be on it.
    EXPECT_LT(std::abs(r.landing_error_e_m), 0.08) << i;
  }
}

TEST(Lockstep, CorruptedSerialBytesAreCountedAndTheLandingStillSucceeds) {
  Scenario s = scenario("paper-x8");
  s.link.byte_corrupt_rate = 0.002;
  const RunResult r = run_landing(s, 0);
  EXPECT_GT(r.parser_crc_errors, 0u);
  EXPECT_TRUE(r.landed);
  EXPECT_LT(r.landing_error_m, 0.25);
}

TEST(Lockstep, CompanionKilledMidDescentHandsOverToTheLostPolicy) {
  Scenario s = scenario("paper-x8");
  s.timeout_s = 70;
  RunOptions opt;
  opt.vision_stops_after_land_s = 3.0;  // at about 3.5 m
  const RunResult r = run_landing(s, 0, opt);
  // PLND_FAILSAFE 0: after the retries the vehicle holds; it never crashes.
  EXPECT_FALSE(r.landed);
  EXPECT_EQ(r.final_target_state, "failsafe_hold");
}

TEST(Lockstep, ThirtyPercentFrameLossAndBlackoutsStillLand) {
  const Scenario s = scenario("dropouts");
  for (uint32_t i = 0; i < 2; ++i) {
    const RunResult r = run_landing(s, i);
    EXPECT_TRUE(r.landed) << i;
    EXPECT_TRUE(r.precision) << i;
    EXPECT_LT(r.landing_error_m, 0.3) << i;
  }
}

TEST(PerchHil, DispatcherListsAndRunsACampaign) {
  const std::string help = bin("perch-hil") + " --help > perch_hil_help.txt";
  ASSERT_EQ(std::system(help.c_str()), 0);
  std::ifstream h("perch_hil_help.txt");
  std::stringstream ss;
  ss << h.rdbuf();
  const std::string text = ss.str();
  EXPECT_NE(text.find("campaign"), std::string::npos);
  EXPECT_NE(text.find("land"), std::string::npos);
  std::remove("perch_hil_help.txt");

  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "perch_hil_campaign_test";
  std::filesystem::remove_all(out);
  const std::string cmd = bin("perch-hil") + " campaign --scenario " +
                          src("hil/scenarios/calm.yaml") + " --runs 3 --jobs 2 --no-plots --out " +
                          out.string() + " > " + (out.string() + ".txt") + " 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream f(out / "summary.json");
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j["runs"], 3);
  EXPECT_EQ(j["landed"], 3);
  for (const char* k : {"p50", "p95", "max"})
    EXPECT_TRUE(j["landing_error_m"].contains(k));
  EXPECT_TRUE(j["yaw_error_deg"].contains("p95"));
  EXPECT_TRUE(j.contains("est_rmse_m"));
  EXPECT_TRUE(j["time_to_land_s"].contains("p50"));
  EXPECT_TRUE(std::filesystem::exists(out / "runs" / "run_002.csv"));
  EXPECT_EQ(std::system((bin("perch-hil") + " nosuch 2>/dev/null").c_str()) >> 8, 2);
  EXPECT_EQ(std::system((bin("perch-hil") + " campaign --runs x 2>/dev/null").c_str()) >> 8, 2);
  std::filesystem::remove_all(out);
  std::remove((out.string() + ".txt").c_str());
}

TEST(Campaign, PercentilesAndSummary) {
  const Percentiles p = percentiles({4, 1, 3, 2, 5});
  EXPECT_DOUBLE_EQ(p.p50, 3);
  EXPECT_DOUBLE_EQ(p.max, 5);
  EXPECT_NEAR(p.p95, 4.8, 1e-12);
  std::vector<RunResult> rs(2);
  rs[0].landed = true;
  rs[0].landing_error_m = 0.04;
  rs[1].landed = false;
  const CampaignSummary s = summarize("x", "full", rs);
  EXPECT_EQ(s.landed, 1u);
  EXPECT_EQ(s.within_5cm, 1u);
  EXPECT_NE(to_json(s, 1.0, 1).find("\"landing_error_m\""), std::string::npos);
}

}  // namespace
}  // namespace perch::hil
