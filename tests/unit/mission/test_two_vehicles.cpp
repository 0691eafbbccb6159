// SPDX-License-Identifier: BSD-3-Clause
// The paper's two-UAV experiment on the pure core: two missions, two fake
// flight controllers, one world. Each vehicle's milestones are relayed to the
// other as events ("uav1 landed L1"), and UAV 2 registers UAV 1 by hovering
// over its top tag (id 500).
#include <gtest/gtest.h>

#include <string>

#include "fake_copter.hpp"
#include "perch/mission/mission.hpp"

namespace perch::mission {
namespace {

using testing::FakeCopter;
using testing::FakePad;

constexpr int kTopTag = 500;
const Vec3f kPad[3] = {{3.0F, 0.0F, -0.5F}, {3.0F, 0.9F, -0.5F}, {3.0F, 1.8F, -0.5F}};

Location land_at(const std::string& name, int pad, float dwell_s, const std::string& wait_for) {
  Location l;
  l.name = name;
  l.tag_ids = {10 * (pad + 1), 10 * (pad + 1) + 1};
  l.approx_pos_ned_m = kPad[pad];
  l.approx_pos_ned_m[0] += 0.5F;
  l.dwell_s = dwell_s;
  l.wait_for = wait_for;
  return l;
}

Location register_at(const std::string& name, int pad, const std::string& wait_for) {
  Location l = land_at(name, pad, 3.0F, wait_for);
  l.action = LocationAction::kRegister;
  l.tag_ids = {kTopTag};
  return l;
}

MissionConfig base() {
  MissionConfig c;
  c.search_height_m = 3.0F;
  c.approach_height_m = 1.2F;
  c.search.half_width_m = 1.5F;
  c.search.lane_spacing_m = 1.0F;
  return c;
}

void add_structure_pads(FakeCopter& fc) {
  for (int i = 0; i < 3; ++i) {
    fc.pads.push_back(FakePad{{10 * (i + 1), 10 * (i + 1) + 1}, kPad[i], 0.0F, true});
  }
}

// The operator's start, one step.
void start(Mission& m, FakeCopter& fc) {
  StepInput in = fc.input();
  in.start_requested = true;
  fc.step(m, 0.05F, in);
}

std::vector<std::string> prefixed(const std::string& who, const std::vector<std::string>& e) {
  std::vector<std::string> out;
  for (const std::string& s : e)
    out.push_back(who + " " + s);
  return out;
}

TEST(TwoVehicles, FollowThePaperExperiment) {
  MissionConfig c1 = base();
  c1.name = "uav1";
  c1.failsafe.finish = FinishAction::kStayLanded;
  c1.locations = {land_at("L1", 0, 20.0F, ""), land_at("L3", 2, 20.0F, "uav2 landed L2")};
  MissionConfig c2 = base();
  c2.name = "uav2";
  c2.locations = {register_at("R1", 0, "uav1 landed L1"), land_at("L2", 1, 10.0F, ""),
                  register_at("R3", 2, "uav1 landed L3")};

  Mission m1(c1);
  Mission m2(c2);
  FakeCopter f1;
  FakeCopter f2;
  add_structure_pads(f1);
  add_structure_pads(f2);
  f2.pads.push_back(FakePad{{kTopTag}, f1.pos_ned_m, 0.0F, true});  // UAV 1 seen from UAV 2
  f1.now_us = f2.now_us = 1'000'000;

  std::vector<std::string> to1;
  std::vector<std::string> to2;
  std::vector<std::string> order;
  bool first = true;
  while ((!m1.finished() || !m2.finished()) && f1.now_us < 1'200'000'000ULL) {
    f2.pads.back().pos_ned_m = f1.pos_ned_m;
    f2.pads.back().visible = f1.on_ground;  // the top tag is registered on the structure
    StepInput i1 = f1.input();
    StepInput i2 = f2.input();
    i1.start_requested = i2.start_requested = first;
    first = false;
    i1.events = to1;
    i2.events = to2;
    const StepOutput o1 = f1.step(m1, 0.05F, i1);
    const StepOutput o2 = f2.step(m2, 0.05F, i2);
    for (const std::string& e : prefixed("uav1", o1.events)) {
      to2.push_back(e);
      order.push_back(e);
    }
    for (const std::string& e : prefixed("uav2", o2.events)) {
      to1.push_back(e);
      order.push_back(e);
    }
  }
  ASSERT_TRUE(m1.finished() && m2.finished());
  EXPECT_EQ(m1.state(), State::kDone) << m1.abort_reason();
  EXPECT_EQ(m2.state(), State::kDone) << m2.abort_reason();
  const std::vector<std::string> expected = {
      "uav1 landed L1", "uav2 registered R1", "uav2 landed L2",    "uav1 left L1",
      "uav1 landed L3", "uav2 left L2",       "uav2 registered R3"};
  // uav2 leaves L2 after its 10 s dwell, but waits for uav1 landing at L3.
  std::vector<std::string> seen;
  for (const std::string& e : order) {
    if (std::find(expected.begin(), expected.end(), e) != expected.end()) seen.push_back(e);
  }
  EXPECT_EQ(seen, expected);
  EXPECT_EQ(m2.outcomes()[0].result, LocationOutcome::Result::kRegistered);
  EXPECT_EQ(m2.outcomes()[2].result, LocationOutcome::Result::kRegistered);
  ASSERT_TRUE(m2.outcomes()[2].pad_estimate_ned_m.has_value());
  // What UAV 2 registered at R3 is where UAV 1 sits.
  EXPECT_LT(distance_m(*m2.outcomes()[2].pad_estimate_ned_m, f1.pos_ned_m), 0.01F);
  EXPECT_LT(horizontal_distance_m(f1.pos_ned_m, kPad[2]), 0.2F);
}

// The awaited milestone cannot come once its vehicle reports that location
// skipped: the waiting location is skipped at once, and the vehicle goes on.
TEST(WaitFor, AnAwaitedLocationSkippedByItsVehicleIsSkippedAtOnce) {
  MissionConfig c = base();
  c.limits.wait_event_s = 300.0F;
  c.locations = {register_at("R1", 0, "uav1 landed L1"), land_at("L2", 1, 5.0F, ""),
                 register_at("R3", 2, "uav1 landed L3")};
  Mission m(c);
  FakeCopter fc;
  add_structure_pads(fc);
  start(m, fc);
  // At home, waiting for R1.
  fc.run(m, 5.0F);
  ASSERT_EQ(m.state(), State::kPreflight);
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), 0);
  StepInput in = fc.input();
  in.events = {"uav1 skipped L1", "uav1 skipped L3"};
  const StepOutput out = fc.step(m, 0.05F, in);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[0].reason, "'uav1 landed L1' cannot come: uav1 skipped L1");
  EXPECT_NE(std::find(out.events.begin(), out.events.end(), "skipped R1"), out.events.end());
  // L2 is flown; R3, waited for from the pad, is skipped when leaving it.
  ASSERT_TRUE(fc.run(m, 300.0F));
  EXPECT_EQ(m.state(), State::kDone) << m.abort_reason();
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[2].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[2].reason, "'uav1 landed L3' cannot come: uav1 skipped L3");
  // Well within the 300 s it would have waited.
  EXPECT_LT(static_cast<double>(fc.now_us) * 1e-6, 200.0);
}

// In the air, a location whose awaited milestone became impossible fails
// like one whose pad is not found (location_failed decides what follows).
TEST(WaitFor, AnImpossibleWaitInTransitFailsTheLocation) {
  MissionConfig c = base();
  c.limits.wait_event_s = 300.0F;
  c.limits.search_s = 10.0F;
  // L1's pad is not there: skipped in the air, L2's wait is then checked in
  // transit, hovering.
  c.locations = {land_at("L1", 0, 5.0F, ""), land_at("L2", 1, 5.0F, "uav2 landed L9")};
  Mission m(c);
  FakeCopter fc;
  add_structure_pads(fc);
  fc.pads[0].visible = false;
  start(m, fc);
  while (!(m.state() == State::kTransit && m.location_index() == 1) && fc.now_us < 200'000'000ULL)
    fc.step(m);
  ASSERT_EQ(m.state(), State::kTransit);
  fc.run(m, 5.0F);
  ASSERT_EQ(m.state(), State::kTransit);  // hovering: the gate is closed
  EXPECT_FALSE(fc.on_ground);
  StepInput in = fc.input();
  in.events = {"uav2 skipped L9"};
  fc.step(m, 0.05F, in);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[1].reason, "'uav2 landed L9' cannot come: uav2 skipped L9");
  EXPECT_EQ(m.state(), State::kReturnHome);  // the last location: the mission ends
}

TEST(WaitFor, TimesOutAtHomeWithoutFlying) {
  MissionConfig c = base();
  c.limits.wait_event_s = 30.0F;
  c.locations = {land_at("L1", 0, 5.0F, "never")};
  Mission m(c);
  FakeCopter fc;
  add_structure_pads(fc);
  start(m, fc);
  ASSERT_TRUE(fc.run(m, 60.0F));
  EXPECT_EQ(m.state(), State::kAborted);
  EXPECT_EQ(m.abort_reason(), "waited 30 s for 'never'");
  EXPECT_EQ(fc.count<ArmDisarmIntent>(), 0);
}

TEST(WaitFor, TimesOutOnAPadAndFinishes) {
  MissionConfig c = base();
  c.limits.wait_event_s = 30.0F;
  c.locations = {land_at("L1", 0, 5.0F, ""), land_at("L2", 1, 5.0F, "never")};
  Mission m(c);
  FakeCopter fc;
  add_structure_pads(fc);
  start(m, fc);
  ASSERT_TRUE(fc.run(m, 600.0F));
  EXPECT_EQ(m.state(), State::kDone);
  EXPECT_EQ(m.outcomes()[0].result, LocationOutcome::Result::kLanded);
  EXPECT_EQ(m.outcomes()[1].result, LocationOutcome::Result::kSkipped);
  EXPECT_EQ(m.outcomes()[1].reason, "waited 30 s for 'never'");
  const double on_pad_s =
      static_cast<double>(m.outcomes()[0].leave_time_us - m.outcomes()[0].landed_time_us) * 1e-6;
  EXPECT_NEAR(on_pad_s, 35.0, 0.2);
}

}  // namespace
}  // namespace perch::mission
