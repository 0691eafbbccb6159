// SPDX-License-Identifier: BSD-3-Clause
// Bad records are refused with the file and line of the problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "perch/modal/analysis.hpp"
#include "perch/modal/mission_log.hpp"
#include "perch/modal/planner.hpp"
#include "perch/modal/positions.hpp"
#include "perch/modal/record.hpp"

namespace pm = perch::modal;

namespace {
const char* kHeader =
    "# perch-beam-record v1\n"
    "# setup: 2\n"
    "# sample_rate_hz: 100\n"
    "# sensor: name=s1 location=3 pos_along_beam_m=1.368750\n"
    "# sensor: name=s2 location=2 pos_along_beam_m=0.912500\n"
    "time_s,s1_acc_mps2,s2_acc_mps2\n";  // line 6

std::string error_of(const std::string& text) {
  std::stringstream in(text);
  const pm::Result<pm::Record> r = pm::parse_record(in, "rec.csv");
  return r.ok() ? std::string("accepted") : r.error();
}
}  // namespace

TEST(RecordParse, AcceptsAWellFormedRecord) {
  std::stringstream in(std::string(kHeader) + "0.00,1,2\n0.01,3,4\n0.02,5,6\n");
  const pm::Result<pm::Record> r = pm::parse_record(in, "rec.csv");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().setup, 2);
  EXPECT_DOUBLE_EQ(r.value().sample_rate_hz, 100.0);
  ASSERT_EQ(r.value().sensors.size(), 2u);
  EXPECT_EQ(r.value().sensors[0].location, 3);
  EXPECT_DOUBLE_EQ(r.value().sensors[1].pos_along_beam_m, 0.9125);
  EXPECT_EQ(r.value().acc_mps2.rows(), 3);
  EXPECT_DOUBLE_EQ(r.value().acc_mps2(2, 1), 6.0);
  EXPECT_EQ(r.value().last_line, 9);
}

TEST(RecordParse, WrongColumnCountNamesTheLine) {
  EXPECT_EQ(error_of(std::string(kHeader) + "0.00,1,2\n0.01,3\n"),
            "rec.csv:8: row has 2 columns, expected 3");
  EXPECT_EQ(error_of(std::string(kHeader) + "0.00,1,2,9\n"),
            "rec.csv:7: row has 4 columns, expected 3");
}

TEST(RecordParse, NonNumericValueNamesLineAndColumn) {
  EXPECT_EQ(error_of(std::string(kHeader) + "0.00,1,2\n0.01,abc,4\n"),
            "rec.csv:8: column 2: \"abc\" is not a finite number");
  EXPECT_EQ(error_of(std::string(kHeader) + "0.00,1,nan\n"),
            "rec.csv:7: column 3: \"nan\" is not a finite number");
}

TEST(RecordParse, NonUniformTimeNamesTheLine) {
  const std::string e = error_of(std::string(kHeader) + "0.00,1,2\n0.01,3,4\n0.03,5,6\n");
  EXPECT_EQ(e.rfind("rec.csv:9: non-uniform time", 0), 0u) << e;
}

TEST(RecordParse, HeaderProblemsAreNamed) {
  EXPECT_EQ(error_of("time_s,a\n"), "rec.csv:1: first line must be \"# perch-beam-record v1\"");
  EXPECT_EQ(error_of("# perch-beam-record v1\n# sensor: name=s1 location=1 pos_along_beam_m=0.4\n"
                     "time_s,s1_acc_mps2,s2_acc_mps2\n"),
            "rec.csv:3: 2 data columns but 1 \"# sensor:\" lines");
  EXPECT_EQ(error_of("# perch-beam-record v1\n# sensor: name=s1 location=x pos_along_beam_m=0.4\n"),
            "rec.csv:2: sensor location \"x\" is not an integer in [1, 1000000]");
  // Numbers beyond int were converted with undefined behaviour (found by modal_fuzz).
  EXPECT_EQ(error_of("# perch-beam-record v1\n# setup: 2.95e11\n"),
            "rec.csv:2: setup is not an integer in [-1000000, 1000000]");
  EXPECT_EQ(
      error_of("# perch-beam-record v1\n# sensor: name=s1 location=1e10 pos_along_beam_m=0.4\n"),
      "rec.csv:2: sensor location \"1e10\" is not an integer in [1, 1000000]");
  EXPECT_EQ(error_of("# perch-beam-record v1\n# sensor: name=s1 location=1 pos_along_beam_m=0.4\n"
                     "time_s,s2_acc_mps2\n"),
            "rec.csv:3: column 2 is \"s2_acc_mps2\", expected \"s1_acc_mps2\" (sensor lines and "
            "columns must be in the same order)");
}

TEST(RecordParse, TooShortForTheResolutionNamesFileAndLastLine) {
  std::string text = kHeader;
  for (int i = 0; i < 3000; ++i)
    text += std::to_string(i * 0.01) + "," + std::to_string(i % 7) + ",1\n";
  std::stringstream in(text);
  pm::Result<pm::Record> r = pm::parse_record(in, "rec.csv");
  ASSERT_TRUE(r.ok()) << r.error();
  pm::AnalysisOptions o;  // 2048-sample segments, at least 4 of them
  const auto a = pm::analyse({r.value()}, {}, o);
  ASSERT_FALSE(a.ok());
  EXPECT_EQ(a.error().rfind("rec.csv:3006: record too short for the requested resolution", 0), 0u)
      << a.error();
}

TEST(PositionsParse, ErrorsNameTheEntryAndKey) {
  std::stringstream ok(
      R"({"format": "perch-positions v1", "positions": [{"location": 2, "pos_along_beam_m": 0.93}]})");
  const auto p = pm::parse_positions(ok, "reg.json");
  ASSERT_TRUE(p.ok());
  EXPECT_DOUBLE_EQ(p.value().at(2), 0.93);
  std::stringstream bad(
      R"({"format": "perch-positions v1", "positions": [{"location": 2, "pos_along_beam_m": "x"}]})");
  const auto q = pm::parse_positions(bad, "reg.json");
  ASSERT_FALSE(q.ok());
  EXPECT_EQ(q.error(), "reg.json: positions[0]: key \"pos_along_beam_m\" must be a number");
}

// Every input file has a size cap, checked before reading (a sparse file of
// the claimed size: nothing is written to disk).
TEST(InputFiles, LargerThanTheirCapAreRefusedBeforeReading) {
  const std::filesystem::path big =
      std::filesystem::temp_directory_path() / ("perch_big_" + std::to_string(::getpid()));
  std::ofstream(big.string()) << "# perch-beam-record v1\n";
  std::filesystem::resize_file(big, (std::uintmax_t{1} << 30) + 1);
  const std::string name = big.string();
  EXPECT_EQ(pm::load_record(name).error(),
            name + ": 1073741825 bytes, more than the 1024 MiB such a file may have");
  EXPECT_NE(pm::load_positions(name).error().find("more than the 256 MiB"), std::string::npos);
  EXPECT_NE(pm::load_prior(name).error().find("more than the 256 MiB"), std::string::npos);
  EXPECT_NE(pm::load_mission_logs({name}).error().find("more than the 256 MiB"), std::string::npos);
  std::filesystem::remove(big);
  EXPECT_EQ(pm::load_record(name).error(), name + ": cannot open");
}
