// SPDX-License-Identifier: BSD-3-Clause
// perch-hil-beam and perch-modal end to end, as a user runs them (short records).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

std::string bin(const std::string& name) {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  return std::string(dir != nullptr ? dir : "build/bin") + "/" + name;
}

struct ProgramRun {
  int status = -1;
  std::string err;
};

ProgramRun run(const std::string& args, const fs::path& dir) {
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = args + " > " + (dir / "stdout.txt").string() + " 2> " + err.string();
  const int rc = std::system(cmd.c_str());
  ProgramRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

class Programs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("perch-modal-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

nlohmann::json load_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_F(Programs, SimulateThenIdentify) {
  const fs::path out = dir_ / "beam";
  ProgramRun r = run(bin("perch-hil-beam") + " --setups 1,2/3,2 --out " + out.string() +
                         " --duration-s 60 --seed 2 --landing-error-m 0.03",
                     dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"setup1.csv", "setup2.csv", "truth.json", "registered_positions.json",
                        "true_positions.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
  }
  r = run(bin("perch-modal") + " " + (out / "setup1.csv").string() + " " +
              (out / "setup2.csv").string() + " --positions " +
              (out / "registered_positions.json").string() + " --out " + (out / "m").string(),
          dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = load_json(out / "m" / "modal.json");
  ASSERT_EQ(j["modes"].size(), 2u);
  EXPECT_NEAR(j["modes"][0]["frequency_hz"].get<double>(), 10.72, 0.05);
  EXPECT_NEAR(j["modes"][1]["frequency_hz"].get<double>(), 42.89, 0.2);
  EXPECT_EQ(j["modes"][0]["table"][0]["position_source"], "positions file");
  // The plotting script ran (python3-matplotlib is a declared dependency).
  for (const char* f : {"accelerations.png", "singular_values.png", "mode_shapes.png"}) {
    EXPECT_TRUE(fs::exists(out / "m" / f)) << f << ": " << r.err;
  }
}

TEST_F(Programs, MissionLogGivesTheLandingAndRegisteredPositions) {
  const fs::path log = dir_ / "mission.jsonl";
  std::ofstream(log) << R"({"event": "takeoff", "time_us": 1})"
                        "\n"
                     << R"({"event": "landed", "location": 1, "true_pos_along_beam_m": 0.47})"
                        "\n"
                     << R"({"event": "registered", "location": 1, "pos_along_beam_m": 0.465})"
                        "\n"
                     << R"({"event": "landed", "location": "L2", "true_pos_along_beam_m": 0.93})"
                        "\n"
                     << R"({"type": "registration", "pad": "L3", "sensor_pad_m": [-0.02, 0, 0]})"
                        "\n";
  const fs::path out = dir_ / "beam";
  const ProgramRun r = run(bin("perch-hil-beam") + " --out " + out.string() +
                               " --duration-s 30 --mission-log " + log.string(),
                           dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json truth = load_json(out / "truth.json");
  EXPECT_DOUBLE_EQ(truth["locations"][0]["true_pos_m"].get<double>(), 0.47);
  EXPECT_DOUBLE_EQ(truth["locations"][0]["registered_pos_m"].get<double>(), 0.465);
  EXPECT_DOUBLE_EQ(truth["locations"][1]["true_pos_m"].get<double>(), 0.93);
  // Location 3 did not land in the log: nominal (no landing error by default); its
  // registration is the companion's record, relative to the pad's landing point.
  EXPECT_DOUBLE_EQ(truth["locations"][2]["true_pos_m"].get<double>(), 3.0 * 1.825 / 4.0);
  EXPECT_NEAR(truth["locations"][2]["registered_pos_m"].get<double>(), 3.0 * 1.825 / 4.0 - 0.02,
              1e-12);
  const nlohmann::json reg = load_json(out / "registered_positions.json");
  EXPECT_DOUBLE_EQ(reg["positions"][0]["pos_along_beam_m"].get<double>(), 0.465);
  // Landed but not registered in the log: registration simulated around the logged landing
  // (1 cm sigma by default).
  EXPECT_NEAR(reg["positions"][1]["pos_along_beam_m"].get<double>(), 0.93, 0.05);
}

TEST_F(Programs, PerchModalTakesThePositionsFromTheMissionLog) {
  const fs::path out = dir_ / "beam";
  ProgramRun r = run(bin("perch-hil-beam") + " --out " + out.string() + " --duration-s 60", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path log = dir_ / "mission.jsonl";
  std::ofstream(log) << R"({"event": "landed", "location": 1, "true_pos_along_beam_m": 0.47})"
                        "\n"
                     << R"({"event": "registered", "location": 1, "pos_along_beam_m": 0.465})"
                        "\n"
                     << R"({"type": "registration", "location": "R1", "pad": "L2", )"
                        R"("sensor_pad_m": [0.0175, 0.002, -0.05], "along_axis_m": 0.47})"
                        "\n"
                     << R"({"event": "landed", "location": "L3", "true_pos_along_beam_m": 1.35})"
                        "\n";
  const std::string records = (out / "setup1.csv").string() + " " + (out / "setup2.csv").string();
  r = run(bin("perch-modal") + " " + records + " --no-plots --mission-log " + log.string() +
              " --out " + (out / "m").string(),
          dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json report = load_json(out / "m" / "modal.json");
  nlohmann::json table = report["modes"][0]["table"];
  ASSERT_EQ(table.size(), 3u);
  EXPECT_DOUBLE_EQ(table[0]["pos_along_beam_m"].get<double>(), 0.465);
  EXPECT_EQ(table[0]["position_source"], "mission log (registered)");
  EXPECT_NEAR(table[1]["pos_along_beam_m"].get<double>(), 0.9125 + 0.0175, 1e-12);
  // Location 3 was not registered: the record header's (nominal) position, with a warning.
  EXPECT_EQ(table[2]["position_source"], "record header");
  EXPECT_NE(report["warnings"].dump().find("location 3: not in the mission log (registered)"),
            std::string::npos)
      << report["warnings"].dump();

  r = run(bin("perch-modal") + " " + records + " --no-plots --mission-positions landed " +
              "--mission-log " + log.string() + " --out " + (out / "t").string(),
          dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  table = load_json(out / "t" / "modal.json")["modes"][0]["table"];
  EXPECT_DOUBLE_EQ(table[0]["pos_along_beam_m"].get<double>(), 0.47);
  EXPECT_DOUBLE_EQ(table[2]["pos_along_beam_m"].get<double>(), 1.35);
  EXPECT_EQ(table[2]["position_source"], "mission log (landed)");

  r = run(bin("perch-modal") + " " + records + " --mission-log " + log.string() + " --positions " +
              (out / "true_positions.json").string(),
          dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("give --positions or --mission-log, not both"), std::string::npos) << r.err;
  const fs::path empty = dir_ / "empty.jsonl";
  std::ofstream(empty) << R"({"event": "takeoff"})"
                       << "\n";
  r = run(bin("perch-modal") + " " + records + " --mission-log " + empty.string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(empty.string() + ": no \"registered\" position in the mission log"),
            std::string::npos)
      << r.err;
}

TEST_F(Programs, BadArgumentsAndInputsAreNamed) {
  ProgramRun r = run(bin("perch-hil-beam") + " --setups 1,x --out " + (dir_ / "o").string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--setups: setup 1: \"x\" is not a location id"), std::string::npos)
      << r.err;
  r = run(bin("perch-hil-beam") + " --setups 1,4 --out " + (dir_ / "o").string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("setup 1 uses location 4 but only 3 locations are defined"),
            std::string::npos)
      << r.err;

  const fs::path log = dir_ / "bad.jsonl";
  std::ofstream(log) << "{\"event\": \"landed\", \"location\": 1, \"true_pos_along_beam_m\": 0.4}\n"
                     << "{\"event\": \"landed\", \"location\": 2}\n";
  r = run(
      bin("perch-hil-beam") + " --mission-log " + log.string() + " --out " + (dir_ / "o").string(),
      dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(log.string() + ":2: missing key \"true_pos_along_beam_m\""),
            std::string::npos)
      << r.err;

  const fs::path csv = dir_ / "bad.csv";
  std::ofstream(csv) << "# perch-beam-record v1\n# sample_rate_hz: 100\n"
                     << "# sensor: name=s1 location=1 pos_along_beam_m=0.45\n"
                     << "time_s,s1_acc_mps2\n0.00,0.1\n0.01,0.2\n0.02,oops\n";
  r = run(bin("perch-modal") + " " + csv.string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(csv.string() + ":7: column 2: \"oops\" is not a finite number"),
            std::string::npos)
      << r.err;
}

// The paper's layout with the staying sensor exactly at midspan (mode 2's node): the sign of
// setup 2's part of mode 2 cannot be told, and the report says so instead of printing a MAC.
TEST_F(Programs, AnUndeterminedStitchIsReportedAsSuch) {
  const fs::path out = dir_ / "beam";
  ProgramRun r = run(bin("perch-hil-beam") + " --setups 1,2/3,2 --out " + out.string() +
                         " --duration-s 60 --seed 3 --registration-error-m 0",
                     dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run(bin("perch-modal") + " " + (out / "setup1.csv").string() + " " +
              (out / "setup2.csv").string() + " --out " + (out / "m").string(),
          dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream text(dir_ / "stdout.txt");
  std::stringstream ss;
  ss << text.rdbuf();
  EXPECT_NE(ss.str().find("MAC undetermined"), std::string::npos) << ss.str();
  EXPECT_NE(ss.str().find("stitching undetermined: setup 2 (location 3)"), std::string::npos)
      << ss.str();
  const nlohmann::json j = load_json(out / "m" / "modal.json");
  ASSERT_EQ(j["modes"].size(), 2u);
  EXPECT_EQ(j["modes"][0]["stitching"], "determined");
  const nlohmann::json& m2 = j["modes"][1];
  EXPECT_EQ(m2["stitching"], "undetermined");
  EXPECT_TRUE(m2["theory"]["mac"].is_null());
  EXPECT_EQ(m2["undetermined_setups"], nlohmann::json::array({2}));
  // Location 3 only setup 2 measured: no value; locations 1 and 2 keep theirs.
  for (const auto& row : m2["table"]) {
    EXPECT_EQ(row["experiment"].is_null(), row["location"] == 3) << row.dump();
  }
  // Both sign choices, with their consequence against theory: one matches, one does not.
  ASSERT_EQ(m2["sign_options"].size(), 2u);
  const double mac_a = m2["sign_options"][0]["mac_vs_theory"].get<double>();
  const double mac_b = m2["sign_options"][1]["mac_vs_theory"].get<double>();
  EXPECT_GT(std::max(mac_a, mac_b), 0.99);
  EXPECT_LT(std::min(mac_a, mac_b), 0.1);
  EXPECT_TRUE(fs::exists(out / "m" / "mode_shapes.png")) << r.err;
}

TEST_F(Programs, PlanPrintsALayoutThatAvoidsTheNode) {
  const ProgramRun r = run(
      bin("perch-modal") + " plan --compare 1,2/3,2 --out " + (dir_ / "plan.json").string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = load_json(dir_ / "plan.json");
  EXPECT_EQ(j["format"], "perch-layout-plan v1");
  ASSERT_EQ(j["references"].size(), 1u);
  EXPECT_NE(j["references"][0], 2);
  for (const auto& f : j["forecast"])
    EXPECT_TRUE(f["identifiable"].get<bool>());
  EXPECT_FALSE(j["compared"][0]["forecast"][1]["identifiable"].get<bool>());
  const ProgramRun bad = run(bin("perch-modal") + " plan --locations-m 0.5,3", dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("pad 2 at 3.000000 m is not on the beam"), std::string::npos) << bad.err;
}
