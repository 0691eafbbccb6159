// SPDX-License-Identifier: BSD-3-Clause
// Mission and pad files: the committed HIL missions load, and every kind of
// mistake is reported with file, line, key and problem.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fake_copter.hpp"
#include "perch/mission/mission.hpp"
#include "perch/mission/mission_yaml.hpp"

namespace perch::mission {
namespace {

namespace fs = std::filesystem;

std::string source_dir() {
  const char* d = std::getenv("PERCH_SOURCE_DIR");
  return d != nullptr ? d : ".";
}

// A scratch folder with a valid pad file in it.
class MissionYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("perch_mission_yaml_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    write("pad-a.yaml",
          "family: tag36h11\ntags:\n  - {id: 1, side_m: 0.1, centre_m: [0, 0], yaw_deg: 0}\n");
    write("pad-b.yaml",
          "family: tag36h11\ntags:\n  - {id: 2, side_m: 0.1, centre_m: [0, 0]}\n"
          "  - {id: 3, side_m: 0.1, centre_m: [0.2, 0]}\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }

  // Through the fleet loader, as perch-mission check and the companion read
  // a file (a single-vehicle mission is a fleet of one).
  std::vector<ConfigError> errors_of(const std::string& yaml) {
    FleetLoad r = parse_fleet(yaml, "m.yaml", dir_.string());
    if (std::holds_alternative<std::vector<VehicleMission>>(r)) return {};
    return std::get<std::vector<ConfigError>>(r);
  }

  fs::path dir_;
};

const char* kValid =
    "name: t\n"
    "search_height_m: 3\n"
    "locations:\n"
    "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n"
    "  - {name: B, pad: pad-b.yaml, approx_ned_m: [2, 0, 0], dwell_s: 5}\n";

TEST_F(MissionYaml, MinimalFileLoadsWithDefaults) {
  MissionLoad r = parse_mission(kValid, "m.yaml", dir_.string());
  ASSERT_TRUE(std::holds_alternative<MissionConfig>(r))
      << format_errors(std::get<std::vector<ConfigError>>(r));
  const MissionConfig& c = std::get<MissionConfig>(r);
  EXPECT_EQ(c.name, "t");
  ASSERT_EQ(c.locations.size(), 2U);
  EXPECT_EQ(c.locations[0].tag_ids, std::vector<int>{1});
  EXPECT_EQ(c.locations[1].tag_ids, (std::vector<int>{2, 3}));
  EXPECT_FLOAT_EQ(c.limits.search_s, TimeLimits{}.search_s);
  EXPECT_EQ(c.failsafe.location_failed, LocationFailedAction::kNextLocation);
  EXPECT_FLOAT_EQ(c.locations[0].yaw_deg, 0.0F);  // pads face north unless surveyed otherwise
}

TEST_F(MissionYaml, AcquisitionGateIsRead) {
  MissionLoad r = parse_mission(
      std::string(kValid) + "acquisition: {mode: off, tracked_s: 3, max_gap_s: 0.25}\n", "m.yaml",
      dir_.string());
  ASSERT_TRUE(std::holds_alternative<MissionConfig>(r))
      << format_errors(std::get<std::vector<ConfigError>>(r));
  const AcquisitionGate& g = std::get<MissionConfig>(r).acquisition;
  EXPECT_EQ(g.mode, GateMode::kOff);
  EXPECT_FLOAT_EQ(g.tracked_s, 3.0F);
  EXPECT_FLOAT_EQ(g.max_gap_s, 0.25F);
  EXPECT_EQ(
      std::get<MissionConfig>(parse_mission(kValid, "m.yaml", dir_.string())).acquisition.mode,
      GateMode::kAuto);
}

struct BadCase {
  const char* name;
  const char* yaml;
  int line;
  const char* key;
  const char* problem;
};

class MissionYamlErrors : public MissionYaml, public ::testing::WithParamInterface<BadCase> {};

TEST_P(MissionYamlErrors, NameTheKeyAndTheProblem) {
  const BadCase& b = GetParam();
  const std::vector<ConfigError> errors = errors_of(b.yaml);
  ASSERT_FALSE(errors.empty()) << "accepted: " << b.yaml;
  bool found = false;
  for (const ConfigError& e : errors) {
    if (e.key == b.key && e.problem.find(b.problem) != std::string::npos) {
      found = true;
      EXPECT_EQ(e.line, b.line) << e.message();
      EXPECT_EQ(e.file, "m.yaml");
    }
  }
  EXPECT_TRUE(found) << "wanted " << b.key << ": " << b.problem << "\ngot:\n"
                     << format_errors(errors);
}

const std::string kLocs =
    "locations:\n"
    "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, MissionYamlErrors,
    ::testing::Values(
        BadCase{"Typo",
                "name: t\nserch_height_m: 3\nsearch_height_m: 3\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                2, "serch_height_m", "unknown key"},
        BadCase{"Missing",
                "name: t\nlocations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], "
                "dwell_s: 5}\n",
                1, "search_height_m", "required key missing"},
        BadCase{"NegativeDwell",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: -3}\n",
                4, "locations[0].dwell_s", "must be within [0, 86400] s, got -3"},
        BadCase{"NotANumber",
                "name: t\nsearch_height_m: high\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                2, "search_height_m", "expected a number, got 'high'"},
        BadCase{"AcquisitionTooShortForArduCopter",
                "name: t\nsearch_height_m: 3\nacquisition: {mode: on, tracked_s: 1.5}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "acquisition.tracked_s", "must be within [2, 60] s, got 1.5"},
        BadCase{"AcquisitionGapTooLong",
                "name: t\nsearch_height_m: 3\nacquisition: {max_gap_s: 0.8}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "acquisition.max_gap_s", "must be in (0, 0.5] s, got 0.8"},
        BadCase{"AcquisitionMode",
                "name: t\nsearch_height_m: 3\nacquisition: {mode: sometimes}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "acquisition.mode", "expected one of auto, on, off, got 'sometimes'"},
        BadCase{"Pattern",
                "name: t\nsearch_height_m: 3\nsearch: {pattern: spiral}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "search.pattern", "expected one of lawn_mower, expanding_square, got 'spiral'"},
        BadCase{"ShortVector",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0], dwell_s: 5}\n",
                4, "locations[0].approx_ned_m", "expected a list of 3 numbers"},
        BadCase{"SharedTagIds",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n"
                "  - {name: B, tag_ids: [4, 1], approx_ned_m: [2, 0, 0], dwell_s: 5}\n",
                5, "locations[1]", "tag id 1 is also used by location 'A'"},
        BadCase{"MissingPadFile",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: nope.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                4, "locations[0].pad", "nope.yaml: cannot open: No such file or directory"},
        BadCase{"NoPad",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                4, "locations[0]", "pad (a pad file) or tag_ids"},
        BadCase{"PadTooHigh",
                "name: t\nsearch_height_m: 2\napproach_height_m: 1\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, -1.5], dwell_s: 5}\n",
                5, "locations[0].approx_ned_m", "is not below search_height_m 2 m"},
        BadCase{"LaneTooWide",
                "name: t\nsearch_height_m: 3\nsearch: {half_width_m: 0.5, lane_spacing_m: 2}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "search.lane_spacing_m", "must not exceed the search width"},
        BadCase{"Retries",
                "name: t\nsearch_height_m: 3\nfailsafe:\n  command_retries: 0\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                4, "failsafe.command_retries", "must be within [1, 100], got 0"},
        BadCase{"Reserve",
                "name: t\nsearch_height_m: 3\nfailsafe: {battery_reserve_pct: 120}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "failsafe.battery_reserve_pct", "must be in [0, 100), got 120"},
        BadCase{
            "PadYaw",
            "name: t\nsearch_height_m: 3\nlocations:\n"
            "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], yaw_deg: 400, dwell_s: 5}\n",
            4, "locations[0].yaw_deg", "must be in [-360, 360], got 400"},
        BadCase{"DuplicateName",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n"
                "  - {name: A, pad: pad-b.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                5, "locations[1].name", "duplicate location name 'A'"},
        BadCase{"Syntax", "name: t\nsearch_height_m: [3\n", 3, "", "not valid YAML"},
        // Issue 16: accepted nonsense, now refused.
        BadCase{"NanApprox",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [.nan, 0, 0], dwell_s: 5}\n",
                4, "locations[0].approx_ned_m[0]", "must be finite, got .nan"},
        BadCase{"NanHome",
                "name: t\nhome_ned_m: [0, .NaN, 0]\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                2, "home_ned_m[1]", "must be finite, got .NaN"},
        BadCase{"FarAway",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1e6, 0, 0], dwell_s: 5}\n",
                4, "locations[0].approx_ned_m[0]", "must be within [-10000, 10000] m, got 1e+06"},
        BadCase{"TinyLanes",
                "name: t\nsearch_height_m: 3\nsearch: {half_width_m: 0.5, lane_spacing_m: 1e-9}\n"
                "locations:\n  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "search.lane_spacing_m", "must be within [0.05, 1000] m, got 1e-09"},
        BadCase{"DuplicateKey",
                "name: t\nsearch_height_m: 3\nsearch_height_m: 30\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
                3, "search_height_m", "duplicate key"},
        BadCase{"DidYouMean",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwel_s: 5, dwell_s: 5}\n",
                4, "locations[0].dwel_s", "unknown key (did you mean 'dwell_s'?)"},
        BadCase{"WaitsForItself",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n"
                "  - {name: B, pad: pad-b.yaml, approx_ned_m: [2, 0, 0], dwell_s: 5,\n"
                "     wait_for: t landed A}\n",
                5, "locations[1].wait_for", "names this vehicle itself"},
        BadCase{"WaitMalformed",
                "name: t\nsearch_height_m: 3\nlocations:\n"
                "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5,\n"
                "     wait_for: uav2 arrived}\n",
                4, "locations[0].wait_for", "expected '<vehicle> landed|left|registered|skipped"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return std::string(i.param.name); });

TEST_F(MissionYaml, ReportsEveryErrorAtOnce) {
  const auto errors = errors_of(
      "name: t\nsearch_height_m: -1\nbogus: 1\nlocations:\n"
      "  - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: x}\n");
  EXPECT_EQ(errors.size(), 3U) << format_errors(errors);
}

TEST_F(MissionYaml, PadFileErrorsAreReportedAtThePadKey) {
  write("bad-pad.yaml",
        "family: tag36h11\ntags:\n  - {id: 7, side_m: 0.1, centre_m: [0, 0]}\n"
        "  - {id: 7, side_m: 0.1, centre_m: [1, 0]}\n");
  const auto errors = errors_of(
      "name: t\nsearch_height_m: 3\nlocations:\n"
      "  - {name: A, pad: bad-pad.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5}\n");
  ASSERT_EQ(errors.size(), 1U);
  EXPECT_EQ(errors[0].key, "locations[0].pad");
  EXPECT_EQ(errors[0].line, 4);
  EXPECT_NE(errors[0].problem.find("bad-pad.yaml"), std::string::npos) << errors[0].message();
  EXPECT_NE(errors[0].problem.find("duplicate id"), std::string::npos) << errors[0].message();
}

TEST_F(MissionYaml, UnreadableFileIsAnError) {
  auto r = load_mission_file((dir_ / "missing.yaml").string());
  ASSERT_TRUE(std::holds_alternative<std::vector<ConfigError>>(r));
  EXPECT_NE(std::get<std::vector<ConfigError>>(r)[0].problem.find("cannot open"),
            std::string::npos);
}

TEST_F(MissionYaml, FleetErrorsCarryTheVehiclePrefix) {
  write("fleet.yaml",
        "name: f\ndefaults: {search_height_m: 3}\nvehicles:\n"
        "  - {name: a, top_tag_id: 100, locations: [{name: A, pad: pad-a.yaml, approx_ned_m: [1, "
        "0, 0], dwell_s: 5}]}\n"
        "  - {name: a, top_tag_id: 100, locations: [{name: A, pad: pad-a.yaml, approx_ned_m: [1, "
        "0, 0], dwell_s: -5}]}\n");
  auto r = load_fleet_file((dir_ / "fleet.yaml").string());
  ASSERT_TRUE(std::holds_alternative<std::vector<ConfigError>>(r));
  const std::string text = format_errors(std::get<std::vector<ConfigError>>(r));
  EXPECT_NE(text.find("vehicles[1].locations[0].dwell_s: must be within [0, 86400] s, got -5"),
            std::string::npos)
      << text;
}

std::string fleet_with_waits(const std::string& wait_a, const std::string& wait_b) {
  return "name: f\ndefaults: {search_height_m: 3}\nvehicles:\n"
         "  - name: uav1\n    top_tag_id: 100\n    locations:\n"
         "      - {name: A, pad: pad-a.yaml, approx_ned_m: [1, 0, 0], dwell_s: 5" +
         wait_a +
         "}\n"
         "  - name: uav2\n    top_tag_id: 101\n    locations:\n"
         "      - {name: B, pad: pad-b.yaml, approx_ned_m: [2, 0, 0], dwell_s: 5" +
         wait_b + "}\n";
}

std::string fleet_errors(const std::string& dir, const std::string& text) {
  const FleetLoad r = parse_fleet(text, "f.yaml", dir);
  if (!std::holds_alternative<std::vector<ConfigError>>(r)) return "";
  return format_errors(std::get<std::vector<ConfigError>>(r));
}

TEST_F(MissionYaml, WaitForMustNameAnotherVehiclesLocationWithoutACycle) {
  EXPECT_EQ(fleet_errors(dir_.string(), fleet_with_waits("", ", wait_for: uav1 landed A")), "");
  const std::string unknown =
      fleet_errors(dir_.string(), fleet_with_waits("", ", wait_for: uav3 landed A"));
  EXPECT_NE(unknown.find("f.yaml:11: vehicles[1].locations[0].wait_for: 'uav3 landed A' names "
                         "vehicle 'uav3', which is not in this fleet (did you mean 'uav1'?)"),
            std::string::npos)
      << unknown;
  const std::string self =
      fleet_errors(dir_.string(), fleet_with_waits("", ", wait_for: uav2 landed B"));
  EXPECT_NE(self.find("vehicles[1].locations[0].wait_for: 'uav2 landed B' names this vehicle "
                      "itself"),
            std::string::npos)
      << self;
  const std::string no_loc =
      fleet_errors(dir_.string(), fleet_with_waits("", ", wait_for: uav1 landed Z"));
  EXPECT_NE(no_loc.find("vehicle 'uav1' has no location 'Z'"), std::string::npos) << no_loc;
  const std::string cycle = fleet_errors(
      dir_.string(), fleet_with_waits(", wait_for: uav2 landed B", ", wait_for: uav1 landed A"));
  EXPECT_NE(cycle.find("closes a cycle of waits"), std::string::npos) << cycle;
}

// A fleet whose defaults or vehicles are not maps is an error naming the
// entry (yaml-cpp threw BadSubscript from the merge: found by mission_fuzz).
TEST_F(MissionYaml, FleetEntriesThatAreNotMapsAreNamed) {
  const std::string scalar_defaults = fleet_errors(
      dir_.string(), "name: f\ndefaults: 3\nvehicles:\n  - {name: uav1, locations: []}\n");
  EXPECT_NE(scalar_defaults.find("f.yaml:2: defaults: expected a map"), std::string::npos)
      << scalar_defaults;
  const std::string scalar_vehicle =
      fleet_errors(dir_.string(), "name: f\nvehicles:\n  - uav1\n  - [a, b]\n");
  EXPECT_NE(scalar_vehicle.find("f.yaml:3: vehicles[0]: expected a map"), std::string::npos)
      << scalar_vehicle;
  EXPECT_NE(scalar_vehicle.find("f.yaml:4: vehicles[1]: expected a map"), std::string::npos)
      << scalar_vehicle;
}

// 5000 locations on one pad: every location after the first shares its ids.
// The errors are capped (the pairwise check kept 12.5 million of them).
TEST_F(MissionYaml, ManyLocationsSharingAPadGiveBoundedErrors) {
  std::string yaml = "name: t\nsearch_height_m: 3\nlocations:\n";
  for (int i = 0; i < 5000; ++i)
    yaml += "  - {name: L" + std::to_string(i) + ", pad: pad-a.yaml, approx_ned_m: [1, 0, 0], " +
            "dwell_s: 5}\n";
  const std::vector<ConfigError> errors = errors_of(yaml);
  ASSERT_EQ(errors.size(), 101U);
  EXPECT_EQ(errors[0].message(),
            "m.yaml:5: locations[1]: tag id 1 is also used by location 'L0': each pad needs its "
            "own ids");
  EXPECT_EQ(errors.back().message(), "m.yaml: 4899 more errors not shown");
}

// ---- the committed HIL missions ------------------------------------------------

TEST(HilMissions, BeamOneUavLoads) {
  auto r = load_mission_file(source_dir() + "/hil/missions/beam-one-uav.yaml");
  ASSERT_TRUE(std::holds_alternative<MissionConfig>(r))
      << format_errors(std::get<std::vector<ConfigError>>(r));
  const MissionConfig& c = std::get<MissionConfig>(r);
  ASSERT_EQ(c.locations.size(), 3U);
  // Equally spaced at quarter points of the 1.825 m span.
  const float span_m = 1.825F;
  for (int i = 0; i < 3; ++i) {
    const Location& l = c.locations[static_cast<std::size_t>(i)];
    EXPECT_NEAR(l.approx_pos_ned_m[0], 2.0F + span_m * static_cast<float>(i + 1) / 4.0F, 1e-3F);
    EXPECT_FLOAT_EQ(l.approx_pos_ned_m[1], 0.0F);
    EXPECT_EQ(l.tag_ids.size(), 5U);  // four corner tags and the centre one
    EXPECT_EQ(l.tag_ids[0], 10 * (i + 1));
  }
}

TEST(HilMissions, BeamTwoUavLoadsIntoEachVehiclesFrame) {
  auto r = load_fleet_file(source_dir() + "/hil/missions/beam-two-uav.yaml");
  ASSERT_TRUE(std::holds_alternative<std::vector<VehicleMission>>(r))
      << format_errors(std::get<std::vector<ConfigError>>(r));
  const auto& fleet = std::get<std::vector<VehicleMission>>(r);
  ASSERT_EQ(fleet.size(), 2U);
  EXPECT_EQ(fleet[0].name, "uav1");
  EXPECT_EQ(fleet[0].top_tag_id, 100);
  EXPECT_EQ(fleet[0].config.failsafe.finish, FinishAction::kStayLanded);
  EXPECT_EQ(fleet[1].config.failsafe.finish, FinishAction::kReturnHome);  // default kept
  EXPECT_FLOAT_EQ(fleet[1].config.limits.wait_event_s, 300.0F);
  EXPECT_FLOAT_EQ(fleet[1].config.failsafe.battery_reserve_pct, 30.0F);
  // uav2's home is 1.5 m west of the site origin: its local east is +1.5 m.
  EXPECT_FLOAT_EQ(fleet[1].config.locations[1].approx_pos_ned_m[1], 1.5F);
  EXPECT_EQ(fleet[1].config.locations[0].action, LocationAction::kRegister);
  EXPECT_EQ(fleet[1].config.locations[0].wait_for, "uav1 landed L1");
  EXPECT_EQ(fleet[0].config.locations[1].wait_for, "uav2 landed L2");
}

TEST(HilMissions, BeamOneUavFliesToCompletionOnTheFakeVehicle) {
  auto r = load_mission_file(source_dir() + "/hil/missions/beam-one-uav.yaml");
  ASSERT_TRUE(std::holds_alternative<MissionConfig>(r));
  const MissionConfig c = std::get<MissionConfig>(r);
  Mission m(c);
  testing::FakeCopter fc;
  for (const Location& l : c.locations)
    fc.pads.push_back({l.tag_ids, l.approx_pos_ned_m, 0.0F, true});
  StepInput in = fc.input();
  in.start_requested = true;
  fc.step(m, 0.05F, in);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
  for (const LocationOutcome& o : m.outcomes()) {
    EXPECT_EQ(o.result, LocationOutcome::Result::kLanded) << o.reason;
  }
}

}  // namespace
}  // namespace perch::mission
