// SPDX-License-Identifier: BSD-3-Clause
// The mission-log reader of perch-modal and perch-hil-beam (companion/modal mission_log.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "perch/modal/mission_log.hpp"

namespace pm = perch::modal;

namespace {
pm::Result<pm::MissionPositions> parse(const std::string& text) {
  std::istringstream in(text);
  return pm::parse_mission_log(in, "m.jsonl");
}
}  // namespace

TEST(MissionLog, ReadsHilEventsAndCompanionRegistrationRecords) {
  const auto r = parse(
      R"({"type": "transition", "time_us": 5, "from": "SEARCH", "to": "APPROACH", "location": "L1"})"
      "\n\n"
      R"({"event": "landed", "location": 1, "true_pos_along_beam_m": 0.47})"
      "\n"
      R"({"event": "registered", "location": "L1", "pos_along_beam_m": 0.465})"
      "\n"
      R"({"type": "event", "time_us": 9, "event": "landed L2"})"
      "\n"
      R"({"type": "registration", "location": "R1", "pad": "L2", "along_axis_m": 0.47,)"
      R"( "sensor_pad_m": [0.018, -0.004, -0.05]})"
      "\n"
      R"({"type": "registration", "location": "R2", "pad": "L3", "sensor_pad_m": null})"
      "\n"
      R"({"event": "landed", "location": 1, "true_pos_along_beam_m": 0.48})"
      "\n");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().landed, (pm::PositionMap{{1, 0.48}}));  // the last landing counts
  EXPECT_EQ(r.value().registered, (pm::PositionMap{{1, 0.465}}));
  EXPECT_EQ(r.value().registered_offset_m, (pm::PositionMap{{2, 0.018}}));
  // The pad's landing point plus the offset along the beam (x of the pad frame).
  const auto reg = pm::registered_positions(r.value(), {{1, 0.456}, {2, 0.9125}, {3, 1.369}});
  ASSERT_TRUE(reg.ok()) << reg.error();
  EXPECT_EQ(reg.value(), (pm::PositionMap{{1, 0.465}, {2, 0.9125 + 0.018}}));
  const auto unknown = pm::registered_positions(r.value(), {{1, 0.456}});
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error(), "registration on pad L2: location 2 has no known pad position");
}

TEST(MissionLog, ReadsAMissionSummaryDocumentAndItsSummaryRecord) {
  const std::string summary = R"({
    "type": "summary", "mission": "beam-two-uav",
    "locations": [
      {"name": "L1", "result": "landed", "registration": null},
      {"name": "R1", "result": "registered",
       "registration": {"location": "R1", "pad": "L1", "sensor_pad_m": [-0.004, 0.0, 0.0]}},
      {"name": "R2", "result": "registered",
       "registration": {"location": "R2", "pad": "L3", "sensor_pad_m": [0.002, 0.01, 0.0]}}
    ]
  })";
  auto r = parse(summary);  // pretty-printed: one document
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().registered_offset_m, (pm::PositionMap{{1, -0.004}, {3, 0.002}}));
  // The same summary as the last line of a JSON-lines log.
  std::string line = summary;
  for (char& c : line)
    if (c == '\n') c = ' ';
  r = parse(R"({"event": "registered", "location": 1, "pos_along_beam_m": 0.4})"
            "\n" +
            line + "\n");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_TRUE(r.value().registered.empty());  // the later registration replaced location 1
  EXPECT_EQ(r.value().registered_offset_m, (pm::PositionMap{{1, -0.004}, {3, 0.002}}));
}

TEST(MissionLog, ReadsAPositionsFileAsRegistered) {
  const auto r = parse(R"({"format": "perch-positions v1",
      "positions": [{"location": 2, "pos_along_beam_m": 0.91}]})");
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().registered, (pm::PositionMap{{2, 0.91}}));
  EXPECT_TRUE(r.value().landed.empty());
}

TEST(MissionLog, BadRecordsAreNamedByLineAndKey) {
  auto r = parse(
      "{\"event\": \"landed\", \"location\": 1, \"true_pos_along_beam_m\": 0.4}\n"
      "\n{\"event\": \"registered\", \"location\": 2, \"pos_m\": 0.9}\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "m.jsonl:3: missing key \"pos_along_beam_m\"");
  r = parse("{\"event\": \"landed\", \"location\": \"middle\", \"true_pos_along_beam_m\": 1}\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(),
            "m.jsonl:1: \"landed\" without a \"location\" (an integer >= 1, or \"L<n>\" as in the "
            "mission files)");
  r = parse("{\"type\": \"registration\", \"pad\": \"L2\", \"sensor_pad_m\": [0.1, 0]}\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "m.jsonl:1: key \"sensor_pad_m\" must be [x, y, z] (m) or null");
  r = parse(R"({"locations": [{"name": "R1"}, {"registration": {"sensor_pad_m": [0, 0, 0]}}]})");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(),
            "m.jsonl: locations[1].registration: registration without a \"pad\" (\"L<n>\" or an "
            "integer >= 1)");
  r = parse("{\"event\": \"landed\"}\nnot json\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("m.jsonl:1: ", 0), 0u) << r.error();
  r = parse("{\"event\": \"takeoff\"}\n[1, 2]\n");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), "m.jsonl:2: not a JSON object");
}

TEST(MissionLog, FilesMergeInOrderLaterWins) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "perch-mission-log-test";
  fs::create_directories(dir);
  const std::string a = (dir / "uav1.jsonl").string(), b = (dir / "uav2.jsonl").string();
  std::ofstream(a) << "{\"event\": \"registered\", \"location\": 1, \"pos_along_beam_m\": 0.45}\n"
                   << "{\"event\": \"registered\", \"location\": 2, \"pos_along_beam_m\": 0.90}\n";
  std::ofstream(b) << "{\"event\": \"registered\", \"location\": 2, \"pos_along_beam_m\": 0.92}\n";
  const auto r = pm::load_mission_logs({a, b});
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r.value().registered, (pm::PositionMap{{1, 0.45}, {2, 0.92}}));
  const auto missing = pm::load_mission_logs({a, (dir / "none.jsonl").string()});
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), (dir / "none.jsonl").string() + ": cannot open");
  fs::remove_all(dir);
}
