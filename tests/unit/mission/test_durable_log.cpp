// SPDX-License-Identifier: BSD-3-Clause
#include <fcntl.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mission_flight.hpp"
#include "perch/mission/durable_log.hpp"
#include "perch/mission/mission_log.hpp"

namespace perch::mission {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("perch_durable_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string read_all(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

MissionConfig three_locations() {
  MissionConfig c;
  c.name = "durable-test";
  c.search_height_m = 3.0F;
  c.approach_height_m = 1.2F;
  for (int i = 0; i < 3; ++i) {
    Location l;
    l.name = "L" + std::to_string(i + 1);
    l.tag_ids = {i + 1};
    l.approx_pos_ned_m = {3.0F, static_cast<float>(i), -0.5F};
    l.dwell_s = 2.0F;
    c.locations.push_back(l);
  }
  return c;
}

std::string event_line(const std::string& e) {
  return nlohmann::json{{"type", "event"}, {"time_us", 1}, {"event", e}}.dump() + "\n";
}

ResumePlan plan_of(const std::string& text, const MissionConfig& c) {
  auto p = plan_resume(text, c);
  EXPECT_TRUE(std::holds_alternative<ResumePlan>(p))
      << (std::holds_alternative<std::string>(p) ? std::get<std::string>(p) : "");
  return std::holds_alternative<ResumePlan>(p) ? std::get<ResumePlan>(p) : ResumePlan{};
}

TEST(DurableLog, EachLineReachesTheFileWhenItsNewlineIsWrittenAndFlushFsyncs) {
  const std::string path = temp_path("lines.jsonl");
  DurableLineFile f;
  ASSERT_TRUE(f.open(path, true));
  f << R"({"type":"sample",)";
  EXPECT_EQ(read_all(path), "");  // half a record stays in the process
  f << R"("time_us":1})" << '\n';
  EXPECT_EQ(read_all(path), "{\"type\":\"sample\",\"time_us\":1}\n");  // no flush needed
  EXPECT_EQ(f.buffer().lines_written(), 1U);
  EXPECT_EQ(f.buffer().fsyncs(), 0U);
  f << event_line("landed L1");
  f.flush();
  EXPECT_EQ(f.buffer().lines_written(), 2U);
  EXPECT_EQ(f.buffer().fsyncs(), 1U);
  EXPECT_TRUE(f.good());
  f.close();
  DurableLineFile again;  // appending keeps what is there
  ASSERT_TRUE(again.open(path, false));
  again << event_line("left L1");
  again.close();
  EXPECT_EQ(plan_of(read_all(path), three_locations()).first_location, 1);
}

TEST(DurableLog, OpenFailureIsReportedWithItsErrno) {
  DurableLineFile f;
  EXPECT_FALSE(f.open("/nonexistent-dir/x.jsonl", true));
  EXPECT_FALSE(f.good());
  EXPECT_NE(f.buffer().first_error(), 0);
}

TEST(DurableLog, MissionLogFsyncsEveryStateChangeButNotSamples) {
  const MissionConfig c = three_locations();
  const std::string path = temp_path("flight.jsonl");
  DurableLineFile f;
  ASSERT_TRUE(f.open(path, true));
  Mission m(c);
  testing::FakeCopter fc;
  for (int i = 0; i < 3; ++i)
    fc.pads.push_back({{i + 1}, {3.0F, static_cast<float>(i), -0.5F}, 0.0F, true});
  MissionLog log(f, nullptr);
  bool first = true;
  while (!m.finished()) {
    StepInput in = fc.input();
    in.start_requested = first;
    first = false;
    const std::uint64_t now = fc.now_us;
    const StepOutput out = fc.step(m, 0.05F, in);
    log.record(now, m, in, out);
  }
  log.finish(fc.now_us, m);
  int transitions = 0, events = 0, samples = 0;
  std::istringstream lines(read_all(path));
  for (std::string line; std::getline(lines, line);) {
    const auto j = nlohmann::json::parse(line);
    const std::string t = j.at("type");
    transitions += t == "transition";
    events += t == "event";
    samples += t == "sample";
  }
  EXPECT_EQ(f.buffer().lines_written(),
            static_cast<std::uint64_t>(transitions + events + samples + 1));
  EXPECT_GT(samples, 10);
  // One fsync per step that changed state, one for the summary: at most
  // one per transition or event, and never one per sample.
  EXPECT_GE(f.buffer().fsyncs(), 4U);
  EXPECT_LE(f.buffer().fsyncs(), static_cast<std::uint64_t>(transitions + events + 1));
}

TEST(DurableLog, ResumeCountsLeftSkippedAndRecordedRegistrations) {
  const MissionConfig c = three_locations();
  const ResumePlan p =
      plan_of(event_line("landed L1") + event_line("left L1") + event_line("landed L2"), c);
  EXPECT_EQ(p.first_location, 1);  // landed on L2 but never left: fly it again
  EXPECT_EQ(describe(p, c), "resuming at location 2 of 3 (L2): 1 finished (L1)");

  const ResumePlan all =
      plan_of(event_line("skipped L1") + event_line("left L2") + event_line("left L3"), c);
  EXPECT_EQ(all.first_location, 3);
  EXPECT_EQ(describe(all, c),
            "all 3 locations finished in the previous log (L1, L2, L3): nothing left to fly");

  // "registered" without its record (a kill between the two writes): the
  // registration is not in the log, so the location is flown again.
  const ResumePlan lost = plan_of(event_line("left L1") + event_line("registered L2"), c);
  EXPECT_EQ(lost.first_location, 1);
  ASSERT_EQ(lost.warnings.size(), 1U);
  EXPECT_NE(lost.warnings[0].find("L2: registered, but its registration record"),
            std::string::npos);
  const std::string record = R"({"type":"registration","time_us":2,"location":"L2"})"
                             "\n";
  EXPECT_EQ(plan_of(event_line("left L1") + event_line("registered L2") + record, c).first_location,
            2);

  // How each finished, for the resumed mission's summary.
  const ResumePlan mixed = plan_of(event_line("skipped L1") + event_line("landed L2") +
                                       event_line("left L2") + event_line("registered L3") +
                                       R"({"type":"registration","time_us":2,"location":"L3"})"
                                       "\n" +
                                       event_line("left L3"),
                                   c);
  EXPECT_EQ(mixed.finished_as, (std::vector<std::string>{"skipped", "landed", "registered"}));
  EXPECT_EQ(lost.finished_as, (std::vector<std::string>{"landed", "", ""}));
  Mission resumed(c, 2, {"skipped", "landed"});
  ASSERT_EQ(resumed.outcomes().size(), 3U);
  EXPECT_EQ(resumed.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(resumed.outcomes()[1].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(resumed.outcomes()[1].reason, "before restart");
  EXPECT_EQ(resumed.outcomes()[2].result, LocationOutcome::Result::kPending);

  // Finished out of order: flown again, and said.
  const ResumePlan gap = plan_of(event_line("left L1") + event_line("left L3"), c);
  EXPECT_EQ(gap.first_location, 1);
  ASSERT_EQ(gap.warnings.size(), 1U);
  EXPECT_EQ(gap.warnings[0], "L3: finished after L2, which is not: flown again");
}

TEST(DurableLog, ATornLastLineIsReportedAndCutOffAMiddleOneIsAnError) {
  const MissionConfig c = three_locations();
  const std::string good = event_line("left L1");
  const std::string cut = R"({"type":"event","time_us":2,"ev)";
  const std::string torn = good + cut;
  const ResumePlan p = plan_of(torn, c);
  EXPECT_EQ(p.first_location, 1);
  ASSERT_TRUE(p.torn.has_value());
  const std::string said =
      "line 2: " + std::to_string(cut.size()) + " bytes without a newline (cut short by a kill)";
  EXPECT_EQ(*p.torn, said);
  EXPECT_EQ(p.complete_bytes, good.size());
  EXPECT_NE(describe(p, c).find(said + ": dropped"), std::string::npos);

  const auto bad = plan_resume(good + "not json\n" + good, c);
  ASSERT_TRUE(std::holds_alternative<std::string>(bad));
  EXPECT_EQ(std::get<std::string>(bad), "line 2: not a JSON object");

  // The adapter cuts the torn line off, so the next record starts a line,
  // and a second resume reads the file cleanly.
  const std::string path = temp_path("torn.jsonl");
  std::ofstream(path, std::ios::binary) << torn;
  auto first = prepare_resume(path, c);
  ASSERT_TRUE(std::holds_alternative<ResumePlan>(first));
  EXPECT_EQ(read_all(path), good);
  DurableLineFile f;
  ASSERT_TRUE(f.open(path, false));
  f << event_line("left L2");
  f.close();
  auto second = prepare_resume(path, c);
  ASSERT_TRUE(std::holds_alternative<ResumePlan>(second));
  EXPECT_EQ(std::get<ResumePlan>(second).first_location, 2);
  EXPECT_FALSE(std::get<ResumePlan>(second).torn.has_value());

  // A whole last record without its newline is kept and its line ended.
  std::ofstream(path, std::ios::binary | std::ios::trunc) << good << R"({"type":"event"})";
  ASSERT_TRUE(std::holds_alternative<ResumePlan>(prepare_resume(path, c)));
  EXPECT_EQ(read_all(path), good + R"({"type":"event"})" + "\n");

  auto missing = prepare_resume(temp_path("never-written.jsonl"), c);
  ASSERT_TRUE(std::holds_alternative<ResumePlan>(missing));
  EXPECT_EQ(std::get<ResumePlan>(missing).first_location, 0);
}

// Kill anywhere, in the pure core: the vehicle flies on (the fake copter
// keeps its state) while the companion is killed after a pseudo-random
// number of steps, with a pseudo-random prefix of the record it was
// writing left torn, and a new Mission starts where prepare_resume says
// (on_restart: resume). Every location is finished exactly once in the one
// log, none is lost, and no torn line survives.
TEST(DurableLog, KilledAtRandomInstantsEveryLocationIsFinishedExactlyOnce) {
  MissionConfig c = testing::three_pads();
  c.failsafe.on_restart = RestartAction::kResume;
  const std::string path = temp_path("killed.jsonl");
  std::uint64_t lcg = 12345;
  auto next = [&](std::uint64_t n) {
    lcg = lcg * 6364136223846793005ULL + 1442695040888963407ULL;
    return (lcg >> 33) % n;
  };
  int total_kills = 0;
  for (int trial = 0; trial < 8; ++trial) {
    fs::remove(path);
    testing::FakeCopter fc = testing::copter_with_pads(c);
    int kills = 0;
    for (;;) {
      auto plan = prepare_resume(path, c);
      ASSERT_TRUE(std::holds_alternative<ResumePlan>(plan)) << std::get<std::string>(plan);
      Mission m(c, std::get<ResumePlan>(plan).first_location);
      DurableLineFile f;
      ASSERT_TRUE(f.open(path, false));
      MissionLog log(f, nullptr);
      const std::uint64_t life = 20 + next(800);  // steps of 50 ms until the kill
      for (std::uint64_t k = 0; !m.finished() && k < life; ++k) {
        StepInput in = fc.input();
        in.start_requested = k == 0;
        const std::uint64_t now = fc.now_us;
        const StepOutput out = fc.step(m, 0.05F, in);
        log.record(now, m, in, out);
      }
      if (m.finished()) break;
      f.close();
      ++kills;
      const std::string partial = R"({"type":"sample","time_us":99999,"state":"TRANSIT")";
      const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND);
      ASSERT_GE(fd, 0);
      const std::size_t cut = next(partial.size());
      ASSERT_EQ(::write(fd, partial.data(), cut), static_cast<ssize_t>(cut));
      ::close(fd);
      ASSERT_LT(kills, 400);
    }
    total_kills += kills;
    std::map<std::string, int> finished;
    std::istringstream lines(read_all(path));
    for (std::string line; std::getline(lines, line);) {
      const auto j = nlohmann::json::parse(line);  // throws on a torn line
      if (j.at("type") != "event") continue;
      const std::string e = j.at("event");
      for (const char* verb : {"left ", "skipped "})
        if (e.rfind(verb, 0) == 0) ++finished[e.substr(std::string(verb).size())];
    }
    EXPECT_EQ(finished, (std::map<std::string, int>{{"L1", 1}, {"L2", 1}, {"L3", 1}}))
        << "trial " << trial << " kills " << kills;
  }
  EXPECT_GT(total_kills, 24);  // about 5 a trial
}

}  // namespace
}  // namespace perch::mission
