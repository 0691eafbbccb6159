// SPDX-License-Identifier: BSD-3-Clause
// HIL missions in lockstep: the real MissionCompanion (vision pipeline with
// libapriltag on rendered frames, link core, mission state machine) flies the
// simulated vehicle and flight controller through the real MAVLink codec.
// Short test missions beside the beam (tests/hil/mission/data) exercise the
// failure paths of issue 6; each runs in seconds of CPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "perch/hil/mission_report.hpp"
#include "perch/hil/mission_runner.hpp"

namespace perch::hil {
namespace {

namespace fs = std::filesystem;

std::string data(const std::string& name) {
  const char* src = std::getenv("PERCH_SOURCE_DIR");
  return std::string(src ? src : ".") + "/tests/hil/mission/data/" + name;
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("perch-hil-mission-test-" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

struct Flown {
  MissionRunResult result;
  fs::path dir;
};

Flown fly(const std::string& mission, const std::string& world,
          std::optional<MissionRunOptions::Restart> restart = std::nullopt) {
  auto w = load_world_file(data(world));
  EXPECT_TRUE(w.ok()) << w.error();
  MissionRunOptions opt;
  opt.fleet_file = data(mission);
  opt.out_dir = scratch(fs::path(mission).stem().string() + "-" + fs::path(world).stem().string());
  opt.seed = 3;
  opt.sim_limit_s = 240;
  opt.restart = restart;
  auto r = run_mission(*w, opt);
  EXPECT_TRUE(r.ok()) << r.error();
  return {r.ok() ? r.value() : MissionRunResult{}, opt.out_dir};
}

std::vector<nlohmann::json> transitions(const fs::path& log) {
  std::vector<nlohmann::json> out;
  std::ifstream in(log);
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.value("type", "") == "transition") out.push_back(j);
  }
  return out;
}

// Horizontal distance of the vehicle from its home at the end (truth).
double last_distance_from_home_m(const fs::path& csv, const std::string& vehicle, double home_n,
                                 double home_e) {
  std::ifstream in(csv);
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("," + vehicle + ",") != std::string::npos) last = line;
  std::stringstream ss(last);
  std::vector<std::string> f;
  for (std::string c; std::getline(ss, c, ',');)
    f.push_back(c);
  if (f.size() < 4) return 1e9;
  return std::hypot(std::stod(f[2]) - home_n, std::stod(f[3]) - home_e);
}

// The mission ended (no hang) with the vehicle disarmed on its feet, never
// out of control on the way.
void expect_safe_and_done(const Flown& f) {
  ASSERT_EQ(f.result.vehicles.size(), 1u);
  const VehicleOutcome& v = f.result.vehicles[0];
  EXPECT_FALSE(f.result.hang) << f.result.hang_reason;
  EXPECT_EQ(v.final_state, "DONE");
  EXPECT_TRUE(v.at_rest);
  EXPECT_LT(v.max_tilt_deg, 35.0);
}

TEST(HilMission, ShortMissionLandsOnTheBeam) {
  const Flown f = fly("test-rt.yaml", "test-world.yaml");
  expect_safe_and_done(f);
  const LocationTruth& l1 = f.result.vehicles[0].locations.at(0);
  EXPECT_EQ(l1.result, "landed");
  EXPECT_TRUE(l1.on_structure);
  ASSERT_TRUE(l1.landing_error_m);
  EXPECT_LT(*l1.landing_error_m, 0.05);
  ASSERT_TRUE(l1.sensor_along_m);
  EXPECT_NEAR(*l1.sensor_along_m, 0.45625, 0.05);
  EXPECT_GT(f.result.frames_rendered, 50u);
  // The modal analysis reads the true position of the landed sensor.
  std::ostringstream modal;
  auto w = load_world_file(data("test-world.yaml"));
  write_modal_positions(*w, f.result, modal);
  const auto j = nlohmann::json::parse(modal.str());
  EXPECT_EQ(j.value("event", ""), "landed");
  EXPECT_EQ(j.value("location", 0), 1);
}

// The FC starts as a stock ArduCopter companion port (every stream rate 0):
// the companion asks for what it uses, and the mission flies as above.
TEST(HilMission, ShortMissionLandsAgainstAnFcWhoseStreamRatesAreAllZero) {
  auto w = load_world_file(data("test-world.yaml"));
  ASSERT_TRUE(w.ok()) << w.error();
  MissionRunOptions opt;
  opt.fleet_file = data("test-rt.yaml");
  opt.out_dir = scratch("test-rt-stock-streams");
  opt.seed = 3;
  opt.sim_limit_s = 240;
  opt.fc_streams_off = true;
  auto r = run_mission(*w, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  const Flown f{r.value(), opt.out_dir};
  expect_safe_and_done(f);
  const LocationTruth& l1 = f.result.vehicles[0].locations.at(0);
  EXPECT_EQ(l1.result, "landed");
  ASSERT_TRUE(l1.landing_error_m);
  EXPECT_LT(*l1.landing_error_m, 0.05);
}

// Stock ArduCopter (--fc ardupilot: its precision landing, acquired only after
// 2 s of LANDING_TARGETs no more than 0.5 s apart; identity; streams off;
// PLND_* as ardupilot-params writes them), the pad out of view at the start:
// the mission searches, hovers over the pad until it has been tracked long
// enough (the acquisition gate, on for ArduPilot) and turns to its yaw, so
// LAND starts with the target acquired, not blind. The same mission with the
// gate off enters LAND before ArduCopter has the target.
Flown fly_stock(const std::string& mission) {
  auto w = load_world_file(data("test-world.yaml"));
  EXPECT_TRUE(w.ok()) << w.error();
  MissionRunOptions opt;
  opt.fleet_file = data(mission);
  opt.out_dir = scratch(fs::path(mission).stem().string());
  opt.seed = 3;
  opt.sim_limit_s = 240;
  opt.fc = fc::PrecLandKind::ardupilot;
  auto r = run_mission(*w, opt);
  EXPECT_TRUE(r.ok()) << r.error();
  return {r.ok() ? r.value() : MissionRunResult{}, opt.out_dir};
}

TEST(HilMission, StockArduCopterAcquiresTheTargetBeforeLandAndLandsOnThePad) {
  const Flown f = fly_stock("test-stock.yaml");
  expect_safe_and_done(f);
  const VehicleOutcome& v = f.result.vehicles.at(0);
  EXPECT_EQ(v.fc, "ardupilot");
  EXPECT_GE(v.fc_acquisitions, 1u);
  EXPECT_EQ(v.fc_blind_lands, 0u);  // no "PrecLand: Init Failed, landing normally"
  const LocationTruth& l1 = v.locations.at(0);
  EXPECT_EQ(l1.result, "landed");
  EXPECT_TRUE(l1.on_structure);
  ASSERT_TRUE(l1.landing_error_m);
  EXPECT_LT(*l1.landing_error_m, 0.05);
  EXPECT_EQ(l1.landing_attempts, 1);
  bool searched = false, gated = false;
  for (const nlohmann::json& t : transitions(f.dir / "test-stock.jsonl")) {
    searched |= t.value("to", "") == "SEARCH" && t.value("from", "") == "TRANSIT";
    gated |= t.value("to", "") == "PRECISION_LAND" &&
             t.value("event", "").find("tracked") != std::string::npos;
  }
  EXPECT_TRUE(searched);  // the pad was out of view at first
  EXPECT_TRUE(gated);
  std::printf("stock ArduCopter: landed %.1f cm from L1, %u acquisition(s), %u blind LAND(s)\n",
              *l1.landing_error_m * 100, v.fc_acquisitions, v.fc_blind_lands);

  const Flown u = fly_stock("test-stock-ungated.yaml");
  expect_safe_and_done(u);
  EXPECT_EQ(u.result.vehicles.at(0).fc_blind_lands, 1u);  // what the gate prevented
}

// The companion's calibration off the rendering camera's (1 % focal, 3 px
// principal point, 1-sigma): the landing still within 5 cm.
TEST(HilMission, ShortMissionLandsWithAnImperfectCalibration) {
  auto w = load_world_file(data("test-world.yaml"));
  ASSERT_TRUE(w.ok()) << w.error();
  w->camera_error.focal_sigma_pct = 1.0;
  w->camera_error.centre_sigma_px = 3.0;
  MissionRunOptions opt;
  opt.fleet_file = data("test-rt.yaml");
  opt.out_dir = scratch("calibration-error");
  opt.seed = 3;
  opt.sim_limit_s = 240;
  auto r = run_mission(*w, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  const Flown f{r.value(), opt.out_dir};
  expect_safe_and_done(f);
  // The companion did fly with another calibration than the renderer's.
  const VehicleOutcome& v = f.result.vehicles.at(0);
  EXPECT_GT(std::abs(v.focal_error_pct) + v.centre_error_px, 0.1);
  EXPECT_LT(std::abs(v.focal_error_pct), 5.0);
  const LocationTruth& l1 = v.locations.at(0);
  EXPECT_EQ(l1.result, "landed");
  ASSERT_TRUE(l1.landing_error_m);
  EXPECT_LT(*l1.landing_error_m, 0.05);
  std::printf("calibration off by %.2f %% focal, %.2f px centre: landing error %.1f cm\n",
              v.focal_error_pct, v.centre_error_px, *l1.landing_error_m * 100);
}

// After a landing the flight controller re-homes at arming (as ArduCopter
// does), so an RTL would bring the vehicle back to the last pad; the mission
// returns in GUIDED to its own home and lands there instead.
TEST(HilMission, ReturnHomeEndsAtTheMissionsHome) {
  const Flown f = fly("test-one.yaml", "test-world.yaml");
  expect_safe_and_done(f);
  EXPECT_LT(last_distance_from_home_m(f.dir / "trajectory.csv", "test-one", 2.456, 1.0), 0.5);
}

TEST(HilMission, MissingPadIsSkippedAndTheMissionContinues) {
  const Flown f = fly("test-short.yaml", "test-world-no-l1.yaml");
  expect_safe_and_done(f);
  const auto& locs = f.result.vehicles[0].locations;
  EXPECT_EQ(locs.at(0).result, "skipped");
  EXPECT_NE(locs.at(0).reason.find("not found"), std::string::npos) << locs.at(0).reason;
  EXPECT_EQ(locs.at(1).result, "landed");
  EXPECT_TRUE(locs.at(1).on_structure);
}

TEST(HilMission, PadOccludedInDescentIsRetriedThenSkipped) {
  const Flown f = fly("test-short.yaml", "test-world-occluded.yaml");
  expect_safe_and_done(f);
  const auto& locs = f.result.vehicles[0].locations;
  EXPECT_EQ(locs.at(0).result, "skipped");
  EXPECT_EQ(locs.at(0).landing_attempts, 2);  // land_retries: 1
  int reacquires = 0;
  for (const auto& t : transitions(f.dir / "test-short.jsonl"))
    reacquires += t.value("to", "") == "REACQUIRE" && t.value("location", "") == "L1";
  EXPECT_GE(reacquires, 1);
  EXPECT_EQ(locs.at(1).result, "landed");
}

TEST(HilMission, BatteryReserveReachedMidMissionReturnsHome) {
  const Flown f = fly("test-battery.yaml", "test-world.yaml");
  expect_safe_and_done(f);
  bool battery_rtl = false;
  for (const auto& t : transitions(f.dir / "test-battery.jsonl"))
    battery_rtl |= t.value("to", "") == "RETURN_HOME" &&
                   t.value("event", "").find("below reserve") != std::string::npos;
  EXPECT_TRUE(battery_rtl);
  EXPECT_NE(f.result.vehicles[0].locations.at(0).result, "landed");
  // Home is still where it armed: RTL brings it back there.
  EXPECT_LT(last_distance_from_home_m(f.dir / "trajectory.csv", "test-battery", 2.456, 1.0), 1.0);
}

TEST(HilMission, CompanionRestartInFlightResumesTheMission) {
  const Flown f = fly("test-resume.yaml", "test-world.yaml",
                      MissionRunOptions::Restart{"test-resume", "left L1", 1.0, 2.0});
  expect_safe_and_done(f);
  const VehicleOutcome& v = f.result.vehicles[0];
  EXPECT_EQ(v.restarts, 1);
  EXPECT_EQ(v.locations.at(1).result, "landed");
  EXPECT_TRUE(v.locations.at(1).on_structure);
}

TEST(HilMission, CompanionRestartInFlightReturnsHomeWhenConfigured) {
  // Killed 6 s after the start, on the way to L1; back 2 s later.
  const Flown f = fly("test-short.yaml", "test-world.yaml",
                      MissionRunOptions::Restart{"test-short", "", 6.0, 2.0});
  expect_safe_and_done(f);
  const VehicleOutcome& v = f.result.vehicles[0];
  EXPECT_EQ(v.restarts, 1);
  EXPECT_NE(v.locations.at(0).result, "landed");
  EXPECT_LT(last_distance_from_home_m(f.dir / "trajectory.csv", "test-short", 2.456, 1.0), 1.0);
  bool restart_rtl = false;
  for (const auto& t : transitions(f.dir / "test-short.jsonl"))
    restart_rtl |= t.value("to", "") == "RETURN_HOME" &&
                   t.value("event", "").find("restarted") != std::string::npos;
  EXPECT_TRUE(restart_rtl);
}

// Over the pty: perch-hil mission --realtime runs the real perch-companion
// mission as a child process (pty serial, frames over the UNIX socket).
TEST(HilMissionRealtime, OneShortMissionOverThePty) {
  const char* bin = std::getenv("PERCH_BIN_DIR");
  ASSERT_NE(bin, nullptr);
  const fs::path out = scratch("realtime");
  const std::string cmd = std::string(bin) + "/perch-hil mission --realtime --mission " +
                          data("test-rt.yaml") + " --world " + data("test-world.yaml") + " --out " +
                          out.string() + " --sim-limit-s 90 --no-plots > " +
                          (out / "stdout.txt").string() + " 2> " + (out / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  EXPECT_EQ(status, 0) << cmd;
  std::ifstream f(out / "summary.json");
  const auto j = nlohmann::json::parse(f, nullptr, false);
  ASSERT_TRUE(j.is_object());
  const auto runs = j.find("run_results");
  ASSERT_NE(runs, j.end());
  auto r = run_from_json(runs->at(0));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_FALSE(r->hang) << r->hang_reason;
  ASSERT_EQ(r->vehicles.size(), 1u);
  const LocationTruth& l1 = r->vehicles[0].locations.at(0);
  EXPECT_EQ(l1.result, "landed");
  EXPECT_TRUE(l1.on_structure);
  ASSERT_TRUE(l1.landing_error_m);
  EXPECT_LT(*l1.landing_error_m, 0.05);
  EXPECT_GT(r->frames_rendered, 100u);
}

// One run of a campaign flown again on its own: --first-run K gives run K's
// vehicles and seed (seed * 1000003 + K) and its folder; --frame-log writes
// every processed frame's solve beside the mission log.
TEST(HilMissionCommand, FirstRunFliesThatRunWithItsFrameLog) {
  const char* bin = std::getenv("PERCH_BIN_DIR");
  ASSERT_NE(bin, nullptr);
  const fs::path out = scratch("first-run");
  const std::string cmd =
      std::string(bin) + "/perch-hil mission --mission " + data("test-rt.yaml") + " --world " +
      data("test-world.yaml") + " --runs 1 --first-run 2 --seed 3 --frame-log --no-plots --out " +
      out.string() + " > " + (out / "stdout.txt").string() + " 2> " + (out / "stderr.txt").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  ASSERT_FALSE(fs::exists(out / "run_000"));
  std::ifstream truth(out / "run_002" / "truth.json");
  const auto j = nlohmann::json::parse(truth, nullptr, false);
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.value("run", 0u), 2u);
  EXPECT_EQ(j.value("seed", std::uint64_t{0}), 3u * 1000003u + 2u);
  long frames = 0, solved = 0;
  for (const auto& e : fs::directory_iterator(out / "run_002")) {
    const std::string name = e.path().filename().string();
    if (name.size() < 13 || name.compare(name.size() - 13, 13, ".frames.jsonl") != 0) continue;
    std::ifstream in(e.path());
    for (std::string line; std::getline(in, line); ++frames) {
      const auto f = nlohmann::json::parse(line, nullptr, false);
      ASSERT_TRUE(f.is_object()) << e.path() << ": " << line;
      if (f.contains("pad_ned_m")) ++solved;
    }
  }
  EXPECT_GT(frames, 50);
  EXPECT_GT(solved, 20);
}

TEST(HilMissionWorld, FileErrorsNameFileLineAndKey) {
  const auto w = parse_world(
      "name: x\nconditions: nowhere.yaml\nstructure: {origin_ned_m: [0, 0], length_m: -1, "
      "width_m: 0.3, colour: red}\npads: []\ncamera_error: {focal_sigma_pct: 9, skew: 1}\n",
      "w.yaml", ".");
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.error().find("w.yaml:2: conditions:"), std::string::npos) << w.error();
  EXPECT_NE(w.error().find("structure.origin_ned_m: expected [north, east, down]"),
            std::string::npos);
  EXPECT_NE(w.error().find("structure.length_m: -1 is outside"), std::string::npos);
  EXPECT_NE(w.error().find("structure.colour: unknown key"), std::string::npos);
  EXPECT_NE(w.error().find("pads: expected a list of pads"), std::string::npos);
  EXPECT_NE(w.error().find("camera_error.focal_sigma_pct: 9 is outside"), std::string::npos)
      << w.error();
  EXPECT_NE(w.error().find("camera_error.skew: unknown key"), std::string::npos);
}

// Entries that are not maps are errors, not a yaml-cpp exception (found by
// world_fuzz: an occlusion given as a number terminated the program).
TEST(HilMissionWorld, EntriesThatAreNotMapsAreNamed) {
  const auto w = parse_world(
      "name: x\nconditions: nowhere.yaml\nstructure: 3\npads: [4]\nocclusions: [5]\n"
      "navigation: 6\n",
      "w.yaml", ".");
  ASSERT_FALSE(w.ok());
  for (const char* e :
       {"w.yaml:3: structure: expected a mapping", "pads[0]: expected a mapping",
        "w.yaml:5: occlusions[0]: expected a mapping", "w.yaml:6: navigation: expected a mapping"})
    EXPECT_NE(w.error().find(e), std::string::npos) << e << "\n" << w.error();
}

TEST(HilMissionWorld, TerrainPutsTheBeamUnderEachVehiclesOwnFrame) {
  WorldStructure s;
  s.origin_site_ned_m = {2.0, 0.0, -3.0};
  s.length_m = 1.825;
  s.width_m = 0.305;
  const sim::Terrain t = terrain_in_frame(s, {0.0, -1.5, 0.0});
  EXPECT_DOUBLE_EQ(t.surface_down_m(2.9125, 1.5), -3.0);  // beam centre, seen from east -1.5
  EXPECT_DOUBLE_EQ(t.surface_down_m(2.9125, 1.2), 0.0);   // beside it: the ground
  EXPECT_DOUBLE_EQ(t.surface_down_m(1.9, 1.5), 0.0);      // before the first support
}

// Adaptive layout (issue 18): two vehicles land setup 1 (L1, L2) from the file; the layout
// station simulates the beam's records at their landed positions, identifies them and orders
// setup 2; each decision is in the station's layout.jsonl and in each vehicle's durable log.
TEST(HilMission, AdaptiveLayoutChoosesTheSecondSetupFromTheData) {
  auto w = load_world_file(data("test-world.yaml"));
  ASSERT_TRUE(w.ok()) << w.error();
  MissionRunOptions opt;
  opt.fleet_file = data("test-adaptive.yaml");
  opt.out_dir = scratch("adaptive").string();
  opt.seed = 3;
  opt.sim_limit_s = 240;
  opt.layout.record_s = 90;  // FDD of 90 s records: 4 Welch segments at 100 Hz
  const auto r = run_mission(*w, opt);
  ASSERT_TRUE(r.ok()) << r.error();
  const MissionRunResult& m = r.value();
  ASSERT_FALSE(m.hang) << m.hang_reason;
  // Two decisions: after setup 1 the next setup (uav1 stays on L1, uav2 moves to L3), after
  // setup 2 every pad is measured and both finish.
  ASSERT_EQ(m.layout_decisions.size(), 2U);
  const auto first = nlohmann::json::parse(m.layout_decisions[0]);
  EXPECT_EQ(first["measured_setups"], nlohmann::json::parse("[[1,2]]"));
  EXPECT_EQ(first["pads"], nlohmann::json::parse("[1,3]"));
  EXPECT_EQ(first["orders"][0]["action"], "stay");
  EXPECT_EQ(first["orders"][1]["action"], "move");
  EXPECT_EQ(first["orders"][1]["to_pad"], 3);
  ASSERT_EQ(first["identified"].size(), 2U);  // both modes identified from setup 1
  EXPECT_TRUE(nlohmann::json::parse(m.layout_decisions[1])["finished"].get<bool>());
  // The vehicles flew it: uav2 landed on L2 and then L3, uav1 stayed on L1 throughout.
  ASSERT_EQ(m.vehicles.size(), 2U);
  EXPECT_EQ(m.vehicles[0].locations[0].result, "landed");
  EXPECT_EQ(m.vehicles[1].locations[0].result, "landed");
  EXPECT_EQ(m.vehicles[1].locations[1].result, "landed");
  EXPECT_EQ(m.vehicles[0].summary.layout.size(), 2U);
  // The pads never ordered are not failures; every landing within 5 cm on the beam.
  EXPECT_TRUE(summarize_missions("test-adaptive", {m}).pass())
      << summary_table(summarize_missions("test-adaptive", {m}));
  // The identification of both setups: both modes, determined.
  const auto id = nlohmann::json::parse(m.layout_identification);
  ASSERT_EQ(id["modes"].size(), 2U);
  for (const auto& mode : id["modes"]) {
    EXPECT_TRUE(mode["determined"].get<bool>());
    EXPECT_GT(mode["mac"].get<double>(), 0.99);
  }
  // uav2's durable log has the move order, with the plan, before its take-off from L2.
  std::ifstream in(fs::path(opt.out_dir) / "uav2.jsonl");
  bool order_seen = false, took_off_after = false;
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line);
    if (j.value("type", "") == "layout" && j.value("outcome", "") == "move L2 -> L3") {
      order_seen = true;
      EXPECT_EQ(j["plan"]["pads"], nlohmann::json::parse("[1,3]"));
    }
    if (order_seen && j.value("type", "") == "transition" && j.value("to", "") == "TAKING_OFF")
      took_off_after = true;
  }
  EXPECT_TRUE(order_seen);
  EXPECT_TRUE(took_off_after);
  EXPECT_TRUE(fs::exists(fs::path(opt.out_dir) / "layout.jsonl"));
}

}  // namespace
}  // namespace perch::hil
