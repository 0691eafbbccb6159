// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "fake_copter.hpp"
#include "perch/mission/mission_log.hpp"

namespace perch::mission {
namespace {

MissionConfig two_locations() {
  MissionConfig c;
  c.name = "log-test";
  c.search_height_m = 3.0F;
  c.approach_height_m = 1.2F;
  for (int i = 0; i < 2; ++i) {
    Location l;
    l.name = "L" + std::to_string(i + 1);
    l.tag_ids = {i + 1};
    l.approx_pos_ned_m = {3.0F, static_cast<float>(i), -0.5F};
    l.dwell_s = 5.0F;
    c.locations.push_back(l);
  }
  return c;
}

struct Flight {
  std::stringstream jsonl;
  std::stringstream console;
  MissionSummary summary;
  std::vector<Transition> transitions;
  std::uint64_t start_us = 0;
  std::uint64_t end_us = 0;
};

// Fly the mission with L2 missing, logging every step.
void fly(Flight& f) {
  const MissionConfig c = two_locations();
  Mission m(c);
  testing::FakeCopter fc;
  fc.pads.push_back({{1}, {3.0F, 0.0F, -0.5F}, 0.0F, true});
  MissionLog log(f.jsonl, &f.console);
  f.start_us = fc.now_us;
  bool first = true;
  while (!m.finished()) {
    StepInput in = fc.input();
    in.start_requested = first;
    first = false;
    const std::uint64_t now = fc.now_us;
    const StepOutput out = fc.step(m, 0.05F, in);
    log.record(now, m, in, out);
  }
  f.end_us = fc.now_us;
  f.transitions = fc.transitions;
  f.summary = log.finish(fc.now_us, m, {0.012F, std::nullopt});
}

TEST(MissionLog, EveryLineIsJsonWithUnitsInTheNames) {
  Flight f;
  fly(f);
  std::string line;
  int transitions = 0;
  int samples = 0;
  int events = 0;
  int summaries = 0;
  while (std::getline(f.jsonl, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);  // throws on a bad line
    const std::string type = j.at("type").get<std::string>();
    if (type == "transition") {
      ++transitions;
      EXPECT_TRUE(j.at("time_us").is_number_unsigned());
      EXPECT_TRUE(j.at("from").is_string());
      EXPECT_TRUE(j.at("to").is_string());
      EXPECT_TRUE(j.at("event").is_string());
      ASSERT_TRUE(j.at("pos_ned_m").is_array());
      EXPECT_EQ(j.at("pos_ned_m").size(), 3U);
      EXPECT_TRUE(j.at("battery_pct").is_number());
    } else if (type == "sample") {
      ++samples;
      EXPECT_TRUE(j.at("state").is_string());
    } else if (type == "event") {
      ++events;
    } else if (type == "summary") {
      ++summaries;
      EXPECT_EQ(j.at("landed").get<int>(), 1);
      EXPECT_EQ(j.at("locations").size(), 2U);
      EXPECT_NEAR(j.at("locations")[0].at("landing_error_m").get<double>(), 0.012, 1e-6);
      EXPECT_TRUE(j.at("locations")[1].at("landing_error_m").is_null());
    }
  }
  EXPECT_EQ(transitions, static_cast<int>(f.transitions.size()));
  EXPECT_EQ(summaries, 1);
  EXPECT_GE(events, 3);  // landed L1, left L1, skipped L2, done
  // One sample a second.
  const double duration_s = static_cast<double>(f.end_us - f.start_us) * 1e-6;
  EXPECT_NEAR(samples, duration_s, 2.0);
}

TEST(MissionLog, OneConsoleLinePerTransitionAndASummaryTable) {
  Flight f;
  fly(f);
  const std::string text = f.console.str();
  EXPECT_NE(text.find("TRANSIT -> APPROACH  L1  pad seen in transit  ("), std::string::npos)
      << text;
  EXPECT_NE(text.find("-> DONE  L2  home"), std::string::npos) << text;
  std::size_t arrows = 0;
  for (std::size_t p = text.find(" -> "); p != std::string::npos; p = text.find(" -> ", p + 1)) {
    ++arrows;
  }
  EXPECT_EQ(arrows, f.transitions.size());
  EXPECT_NE(text.find("mission log-test: DONE"), std::string::npos);
  EXPECT_NE(text.find("L2        skipped"), std::string::npos) << text;
}

TEST(MissionLog, SummaryNumbers) {
  Flight f;
  fly(f);
  const MissionSummary& s = f.summary;
  EXPECT_EQ(s.final_state, "DONE");
  ASSERT_EQ(s.locations.size(), 2U);
  const LocationSummary& l1 = s.locations[0];
  EXPECT_EQ(l1.result, "landed");
  ASSERT_TRUE(l1.time_to_land_s && l1.time_on_location_s && l1.battery_used_pct);
  EXPECT_GT(*l1.time_to_land_s, 5.0);
  EXPECT_NEAR(*l1.time_on_location_s, 5.0, 0.1);
  EXPECT_GT(*l1.battery_used_pct, 0.0);
  ASSERT_TRUE(l1.vision_offset_m);
  EXPECT_LT(*l1.vision_offset_m, 0.16);
  EXPECT_EQ(s.locations[1].result, "skipped");
  EXPECT_FALSE(s.locations[1].time_to_land_s);
  EXPECT_NEAR(s.duration_s, static_cast<double>(f.end_us - f.start_us) * 1e-6, 0.1);
}

}  // namespace
}  // namespace perch::mission

namespace perch::mission {
namespace {

TEST(MissionLog, RegistrationRecord) {
  std::stringstream jsonl;
  std::stringstream console;
  MissionLog log(jsonl, &console);
  RegistrationRecord rec;
  rec.location = "R1";
  rec.target = "uav1";
  rec.registration.sensor_structure_m = {0.456, 0.001, -0.002};
  rec.registration.references_used = 5;
  rec.registration.spread_m = 0.004;
  rec.frames = 12;
  rec.pad = "L2";
  rec.sensor_pad_m = Eigen::Vector3d(-0.457, 0.001, -0.002);
  rec.along_axis_m = 0.456;
  log.record_registration(12'000'000, rec);
  const nlohmann::json j = nlohmann::json::parse(jsonl.str());
  EXPECT_EQ(j.at("type"), "registration");
  EXPECT_EQ(j.at("target"), "uav1");
  EXPECT_DOUBLE_EQ(j.at("sensor_structure_m")[0].get<double>(), 0.456);
  EXPECT_EQ(j.at("references_used").get<int>(), 5);
  EXPECT_EQ(j.at("frames").get<int>(), 12);
  EXPECT_EQ(j.at("pad"), "L2");
  EXPECT_DOUBLE_EQ(j.at("sensor_pad_m")[0].get<double>(), -0.457);
  EXPECT_DOUBLE_EQ(j.at("along_axis_m").get<double>(), 0.456);
  EXPECT_EQ(console.str(),
            "registered uav1 at R1: (0.4560, 0.0010, -0.0020) m, 12 frames, 5 refs, spread "
            "0.0040 m, on L2 (-0.4570, 0.0010) m, 0.4560 m along the axis\n");
}

}  // namespace
}  // namespace perch::mission
