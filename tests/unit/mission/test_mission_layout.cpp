// SPDX-License-Identifier: BSD-3-Clause
// Mission core: the layout step (adaptive_layout). After each landed location's measurement the
// mission waits in REPLAN for the next setup's order: stay, move to a location, or finish; the
// order and what the step made of it reach the log before the mission acts. Fake clock.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "mission_flight.hpp"
#include "perch/mission/mission_log.hpp"
#include "perch/mission/mission_yaml.hpp"

namespace perch::mission {
namespace {

using testing::start;
using testing::step_until;
using MissionLayout = testing::MissionFlight;

LayoutOrder order(LayoutOrder::Action action, const std::string& location, int setup) {
  LayoutOrder o;
  o.action = action;
  o.location = location;
  o.setup = setup;
  o.reason = "test: setup " + std::to_string(setup);
  o.plan_json = R"({"setup":)" + std::to_string(setup) + R"(,"pads":[1,3]})";
  return o;
}

StepOutput give(testing::FakeCopter& fc, Mission& m, const LayoutOrder& o) {
  StepInput in = fc.input();
  in.layout_order = o;
  return fc.step(m, 0.05F, in);
}

TEST_F(MissionLayout, MeasurementDoneAsksForTheLayoutAndWaitsOnThePad) {
  c.adaptive_layout = true;
  Mission& m = fly();
  step_until(fc, m, State::kLanded);
  bool measured = false;
  while (m.state() == State::kLanded) {
    const StepOutput out = fc.step(m);
    for (const std::string& e : out.events)
      measured = measured || e == "measured L1";
  }
  EXPECT_TRUE(measured);
  EXPECT_EQ(m.state(), State::kReplan);
  for (int i = 0; i < 400; ++i)  // 20 s without an order: still on the pad, disarmed
    fc.step(m);
  EXPECT_EQ(m.state(), State::kReplan);
  EXPECT_FALSE(fc.armed);
  EXPECT_EQ(m.outcomes()[0].setups, 1);
}

TEST_F(MissionLayout, MoveOrderFliesToTheOrderedLocationSkippingTheOthers) {
  c.adaptive_layout = true;
  Mission& m = fly();
  step_until(fc, m, State::kReplan);
  const StepOutput out = give(fc, m, order(LayoutOrder::Action::kMove, "L3", 2));
  ASSERT_EQ(out.layout.size(), 1U);
  EXPECT_EQ(out.layout[0].outcome, "move L1 -> L3");
  EXPECT_EQ(m.state(), State::kArming);
  step_until(fc, m, State::kReplan);
  EXPECT_EQ(m.location_index(), 2);
  EXPECT_LT(horizontal_distance_m(fc.pos_ned_m, fc.pads[2].pos_ned_m), 0.2F);
  give(fc, m, order(LayoutOrder::Action::kFinish, "", 0));
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[1].reason, "not in the layout plan");
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kLanded);
}

TEST_F(MissionLayout, StayOrderDwellsAgainForTheNextSetup) {
  c.adaptive_layout = true;
  c.failsafe.finish = FinishAction::kStayLanded;
  Mission& m = fly();
  step_until(fc, m, State::kReplan);
  give(fc, m, order(LayoutOrder::Action::kStay, "", 2));
  EXPECT_EQ(m.state(), State::kLanded);
  for (int i = 0; i < 100; ++i)  // 5 s of the 10 s dwell
    fc.step(m);
  EXPECT_EQ(m.state(), State::kLanded);
  step_until(fc, m, State::kReplan);
  EXPECT_EQ(m.outcomes()[0].setups, 2);
  give(fc, m, order(LayoutOrder::Action::kFinish, "", 0));
  EXPECT_EQ(m.state(), State::kDone);  // stays on L1
  EXPECT_EQ(m.outcomes()[1].reason, "not in the layout plan");
}

TEST_F(MissionLayout, BadOrdersAreRefusedAndTheTimeoutFliesTheListedOrder) {
  c.adaptive_layout = true;
  c.limits.replan_s = 30.0F;
  Mission& m = fly();
  step_until(fc, m, State::kReplan);
  StepOutput out = give(fc, m, order(LayoutOrder::Action::kMove, "L9", 2));
  ASSERT_EQ(out.layout.size(), 1U);
  EXPECT_EQ(out.layout[0].outcome, "refused: 'L9' is not a location of this mission");
  out = give(fc, m, order(LayoutOrder::Action::kMove, "L1", 2));
  EXPECT_EQ(out.layout[0].outcome, "refused: L1 was already landed");
  EXPECT_EQ(m.state(), State::kReplan);
  std::string timeout;
  while (m.state() == State::kReplan) {
    out = fc.step(m);
    if (!out.layout.empty()) timeout = out.layout[0].outcome;
  }
  EXPECT_EQ(timeout, "timeout: no layout order in 30 s, next listed location");
  EXPECT_EQ(m.state(), State::kArming);
  step_until(fc, m, State::kTransit);
  EXPECT_EQ(m.location_index(), 1);
}

TEST_F(MissionLayout, AnOrderDuringALinkLossIsKeptUntilTheLinkIsBack) {
  c.adaptive_layout = true;
  Mission& m = fly();
  step_until(fc, m, State::kReplan);
  fc.heartbeat = false;
  for (int i = 0; i < 100; ++i)  // 5 s: the heartbeat is stale
    fc.step(m);
  const StepOutput out = give(fc, m, order(LayoutOrder::Action::kMove, "L2", 2));
  EXPECT_TRUE(out.layout.empty());
  EXPECT_EQ(m.state(), State::kReplan);
  fc.heartbeat = true;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kArming);
  step_until(fc, m, State::kTransit);
  EXPECT_EQ(m.location_index(), 1);
}

TEST_F(MissionLayout, BatteryReserveOnThePadStillReturnsHome) {
  c.adaptive_layout = true;
  Mission& m = fly();
  step_until(fc, m, State::kReplan);
  fc.battery_pct = 20.0F;
  fc.step(m);
  EXPECT_EQ(m.state(), State::kArming);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
}

TEST_F(MissionLayout, TheOrderAndItsPlanAreLoggedAndSummarised) {
  c.adaptive_layout = true;
  c.locations.resize(2);
  Mission& m = build();
  std::ostringstream jsonl, console;
  MissionLog log(jsonl, &console);
  auto step = [&](StepInput in) {
    const std::uint64_t t = fc.now_us;
    const StepOutput out = fc.step(m, 0.05F, in);
    log.record(t, m, in, out);
  };
  StepInput first = fc.input();
  first.start_requested = true;
  step(first);
  while (m.state() != State::kReplan)
    step(fc.input());
  StepInput in = fc.input();
  in.layout_order = order(LayoutOrder::Action::kMove, "L2", 2);
  step(in);
  while (!m.finished()) {
    StepInput next = fc.input();
    if (m.state() == State::kReplan) next.layout_order = order(LayoutOrder::Action::kFinish, "", 0);
    step(next);
  }
  const MissionSummary s = log.finish(fc.now_us, m);
  std::istringstream lines(jsonl.str());
  std::string line;
  int layouts = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    if (j["type"] != "layout") continue;
    ++layouts;
    if (layouts == 1) {
      EXPECT_EQ(j["location"], "L1");
      EXPECT_EQ(j["action"], "move");
      EXPECT_EQ(j["to"], "L2");
      EXPECT_EQ(j["outcome"], "move L1 -> L2");
      EXPECT_EQ(j["plan"]["pads"], (std::vector<int>{1, 3}));
      EXPECT_EQ(j["reason"], "test: setup 2");
    }
  }
  EXPECT_EQ(layouts, 2);
  ASSERT_EQ(s.layout.size(), 2U);
  EXPECT_EQ(s.layout[1].outcome, "finish");
  EXPECT_NE(summary_table(s).find("layout ["), std::string::npos);
  EXPECT_NE(console.str().find("layout: move L1 -> L2: test: setup 2"), std::string::npos);
  EXPECT_EQ(to_json(s)["layout"].size(), 2U);
}

TEST(MissionLayoutYaml, AdaptiveLayoutAndReplanLimitAreRead) {
  const std::string yaml =
      "name: t\nsearch_height_m: 3\nadaptive_layout: true\ntime_limits_s: {replan: 45}\n"
      "locations:\n  - {name: A, tag_ids: [1], approx_ned_m: [1, 0, 0], dwell_s: 5}\n";
  const MissionLoad r = parse_mission(yaml, "m.yaml", ".");
  ASSERT_TRUE(std::holds_alternative<MissionConfig>(r))
      << format_errors(std::get<std::vector<ConfigError>>(r));
  EXPECT_TRUE(std::get<MissionConfig>(r).adaptive_layout);
  EXPECT_FLOAT_EQ(std::get<MissionConfig>(r).limits.replan_s, 45.0F);
  const MissionLoad bad = parse_mission(
      "name: t\nsearch_height_m: 3\nadaptive_layout: maybe\n"
      "locations:\n  - {name: A, tag_ids: [1], approx_ned_m: [1, 0, 0], dwell_s: 5}\n",
      "m.yaml", ".");
  ASSERT_TRUE(std::holds_alternative<std::vector<ConfigError>>(bad));
  EXPECT_NE(format_errors(std::get<std::vector<ConfigError>>(bad)).find("adaptive_layout"),
            std::string::npos);
}

}  // namespace
}  // namespace perch::mission
