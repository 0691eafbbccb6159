// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/scenario.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "perch/hil/scenario_setup.hpp"

namespace perch::hil {
namespace {

std::string scenario_dir() {
  const char* src = std::getenv("PERCH_SOURCE_DIR");
  return std::string(src ? src : ".") + "/hil/scenarios";
}

std::string all_errors(const ScenarioLoad& l) {
  std::string s;
  for (const util::Error& e : l.errors)
    s += e.to_string() + "\n";
  return s;
}

// camera.clock_offset_ms was parsed but never used; it is gone, and a file
// that still sets it is told so (the real-time mode has a real offset between
// the companion's CLOCK_MONOTONIC and the flight controller's boot clock,
// which TIMESYNC absorbs). A params: entry must be a number.
TEST(Scenario, RemovedAndMalformedKeysAreErrors) {
  const ScenarioLoad l = load_scenario_string(
      "vehicle: x8\ncamera:\n  clock_offset_ms: 20\nparams:\n  PLND_FIXED_LAG_S: soon\n",
      "old.yaml");
  EXPECT_FALSE(l.ok());
  const std::string e = all_errors(l);
  EXPECT_NE(e.find("old.yaml:3: camera.clock_offset_ms: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("old.yaml:5: params.PLND_FIXED_LAG_S: expected a number, got 'soon'"),
            std::string::npos)
      << e;
}

// A key that is a flow list or map is an error, not an exception from the
// unknown-key check (found by scenario_fuzz: it terminated the program).
TEST(Scenario, KeysThatAreNotPlainNamesAreErrors) {
  const ScenarioLoad l =
      load_scenario_string("vehicle: x8\npad: {[0, 1]: 2}\nparams:\n  {a: 1}: 3\n", "keys.yaml");
  EXPECT_FALSE(l.ok());
  const std::string e = all_errors(l);
  EXPECT_NE(e.find("keys.yaml:2: pad: a key must be a plain name"), std::string::npos) << e;
  EXPECT_NE(e.find("keys.yaml:4: params: a parameter name must be a plain name"), std::string::npos)
      << e;
}

// The rules of the one YAML reader (companion/util): a key twice in one
// mapping is refused (yaml-cpp kept the first silently), a typo gets the
// known key it is close to, and a key with no value leaves the default.
TEST(Scenario, TheOneYamlReadersRules) {
  const ScenarioLoad twice =
      load_scenario_string("vehicle: x8\nwind: {mean_mps: 1}\nwind: {mean_mps: 9}\n", "d.yaml");
  EXPECT_FALSE(twice.ok());
  EXPECT_NE(all_errors(twice).find("d.yaml:3: wind: duplicate key"), std::string::npos)
      << all_errors(twice);
  const ScenarioLoad typo = load_scenario_string("vehicle: x8\nwind:\n  mean_mpz: 3\n", "t.yaml");
  EXPECT_NE(
      all_errors(typo).find("t.yaml:3: wind.mean_mpz: unknown key (did you mean 'mean_mps'?)"),
      std::string::npos)
      << all_errors(typo);
  const ScenarioLoad empty =
      load_scenario_string("vehicle: x8\nwind:\ncamera:\n  rate_hz:\n", "e.yaml");
  ASSERT_TRUE(empty.ok()) << all_errors(empty);
  EXPECT_DOUBLE_EQ(empty.scenario->camera.rate_hz, 30.0);
}

// A scenario file larger than the YAML cap is refused before it is read.
TEST(Scenario, AFileLargerThanTheCapIsRefused) {
  const std::filesystem::path big =
      std::filesystem::temp_directory_path() / "perch_big_scenario.yaml";
  std::ofstream(big.string()) << "vehicle: x8\n";
  std::filesystem::resize_file(big, (std::uintmax_t{4} << 20) + 1);
  const ScenarioLoad l = load_scenario_file(big.string());
  std::filesystem::remove(big);
  EXPECT_FALSE(l.ok());
  EXPECT_NE(all_errors(l).find("4194305 bytes, more than the 4 MiB a scenario may have"),
            std::string::npos)
      << all_errors(l);
}

TEST(Scenario, EveryShippedFileLoadsAndTheRequiredOnesExist) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(scenario_dir())) {
    if (entry.path().extension() != ".yaml") continue;
    const ScenarioLoad l = load_scenario_file(entry.path().string());
    ASSERT_TRUE(l.ok()) << all_errors(l);
    names.insert(l.scenario->name);
    EXPECT_EQ(l.scenario->name, entry.path().stem().string());
    // Every scenario maps onto a valid simulation.
    EXPECT_EQ(sim::validate(sim_config(*l.scenario, 0)), "") << entry.path();
  }
  for (const char* n :
       {"paper-x8", "paper-qav210-beam", "calm", "gusty", "latency-stress", "dropouts"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(Scenario, PaperX8HasThePapersConditions) {
  const ScenarioLoad l = load_scenario_file(scenario_dir() + "/paper-x8.yaml");
  ASSERT_TRUE(l.ok()) << all_errors(l);
  const Scenario& s = *l.scenario;
  EXPECT_EQ(s.vehicle, VehicleKind::x8);
  EXPECT_EQ(s.runs, 25u);
  EXPECT_LE(s.wind.mean_mps, 5.4);
  EXPECT_DOUBLE_EQ(s.wind.gust_mps, 6.7);
  EXPECT_DOUBLE_EQ(s.camera.latency_mean_ms, 49.3);
  EXPECT_DOUBLE_EQ(s.camera.latency_std_ms, 11.1);
  EXPECT_NEAR(s.start.pos_ned_m[2] - s.pad.pos_ned_m[2], -5.0, 1e-12);
}

TEST(Scenario, BeamScenarioPutsThePadOnTheBeam) {
  const ScenarioLoad l = load_scenario_file(scenario_dir() + "/paper-qav210-beam.yaml");
  ASSERT_TRUE(l.ok()) << all_errors(l);
  const sim::Terrain t = terrain(*l.scenario);
  EXPECT_DOUBLE_EQ(t.surface_down_m(0, 0), -3.0);
  EXPECT_DOUBLE_EQ(t.surface_down_m(0, 0.16), 0.0);  // just off the 30.5 cm top
}

TEST(Scenario, DefaultsAndMinimalFile) {
  const ScenarioLoad l = load_scenario_string("vehicle: qav210\n", "<string>");
  ASSERT_TRUE(l.ok()) << all_errors(l);
  EXPECT_EQ(l.scenario->vehicle, VehicleKind::qav210);
  EXPECT_EQ(l.scenario->runs, 1u);
  EXPECT_DOUBLE_EQ(l.scenario->camera.rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(l.scenario->wind.gust_mps, 0.0);
}

TEST(Scenario, ErrorsNameFileLineKeyAndProblem) {
  const std::string yaml =
      "vehicle: x8\n"                 // 1
      "runs: 2.5\n"                   // 2
      "wind:\n"                       // 3
      "  mean_mps: 5\n"               // 4
      "  gust_mps: 3\n"               // 5
      "  speed: 4\n"                  // 6
      "camera:\n"                     // 7
      "  drop_rate: 1.5\n"            // 8
      "  latency_ms: {mean: fast}\n"  // 9
      "pad:\n"                        // 10
      "  pos_ned_m: [1, 2]\n"         // 11
      "estimator: kalman\n";          // 12
  const ScenarioLoad l = load_scenario_string(yaml, "bad.yaml");
  EXPECT_FALSE(l.ok());
  const std::string e = all_errors(l);
  EXPECT_NE(e.find("bad.yaml:2: runs: must be an integer in [1, 100000], got 2.5"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("bad.yaml:5: wind.gust_mps: must be at least wind.mean_mps (5), got 3"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("bad.yaml:6: wind.speed: unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.yaml:8: camera.drop_rate: must be in [0, 1], got 1.5"), std::string::npos)
      << e;
  EXPECT_NE(e.find("bad.yaml:9: camera.latency_ms.mean: expected a number, got 'fast'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("bad.yaml:11: pad.pos_ned_m: expected a list of 3 numbers"), std::string::npos)
      << e;
  EXPECT_NE(e.find("bad.yaml:12: estimator: must be full, fixed-lag or on-arrival, got 'kalman'"),
            std::string::npos)
      << e;
  EXPECT_EQ(l.errors.size(), 7u) << e;
}

TEST(Scenario, MissingVehicleSyntaxErrorsAndMissingFile) {
  EXPECT_NE(
      all_errors(load_scenario_string("runs: 3\n", "a.yaml")).find("a.yaml:1: vehicle: missing"),
      std::string::npos);
  const std::string syntax = all_errors(load_scenario_string("vehicle: x8\nwind: [1,\n", "b.yaml"));
  EXPECT_NE(syntax.find("b.yaml:"), std::string::npos);
  EXPECT_NE(syntax.find("not valid YAML"), std::string::npos) << syntax;
  EXPECT_NE(all_errors(load_scenario_file("/nonexistent/x.yaml")).find("cannot open"),
            std::string::npos);
  const std::string below =
      all_errors(load_scenario_string("vehicle: x8\nstart: {pos_ned_m: [0, 0, 1]}\n", "c.yaml"));
  EXPECT_NE(below.find("start.pos_ned_m: start must be at least 0.5 m above the pad"),
            std::string::npos)
      << below;
}

TEST(ScenarioSetup, RunSeedsAndScatterAreReproducible) {
  Scenario s;
  s.seed = 7;
  s.start.scatter_m = 1.0;
  EXPECT_NE(run_seed(s, 0), run_seed(s, 1));
  EXPECT_EQ(start_ned_m(s, 3), start_ned_m(s, 3));
  EXPECT_NE(start_ned_m(s, 3), start_ned_m(s, 4));
  for (uint32_t i = 0; i < 50; ++i)
    EXPECT_LE(std::hypot(start_ned_m(s, i).x(), start_ned_m(s, i).y()), 1.0);
}

}  // namespace
}  // namespace perch::hil
