// SPDX-License-Identifier: BSD-3-Clause
// The sensor-layout planner (companion/modal planner.hpp) and the honest report of a stitch
// whose sign cannot be told (analysis.hpp, TheoryComparison::determined).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "perch/modal/planner.hpp"

namespace pm = perch::modal;
namespace fs = std::filesystem;

namespace {

pm::PlanRequest beam_request(const std::vector<double>& pos_m, const std::vector<int>& modes,
                             int sensors, double length_m = 1.825) {
  pm::BeamTheory beam;
  beam.length_m = length_m;
  pm::PlanRequest r;
  for (size_t i = 0; i < pos_m.size(); ++i)
    r.pads.push_back(static_cast<int>(i + 1));
  r.pos_m = pos_m;
  r.modes = modes;
  r.sensors = sensors;
  r.prior = pm::beam_prior(beam, pos_m, modes);
  return r;
}

pm::PlanRequest paper_request() {
  const double l = 1.825;
  return beam_request({l / 4, l / 2, 3 * l / 4}, {1, 2}, 2);
}

}  // namespace

TEST(Planner, PaperPadsKeepTheReferenceOffModeTwosNode) {
  const auto plan = pm::plan_layout(paper_request());
  ASSERT_TRUE(plan.ok()) << plan.error();
  const pm::LayoutPlan& p = plan.value();
  ASSERT_EQ(p.references.size(), 1u);
  EXPECT_NE(p.references[0], 2) << "midspan is mode 2's node";
  ASSERT_EQ(p.setups.size(), 2u);
  EXPECT_EQ(p.relocations, 1);
  // Every pad is measured, the reference in both setups.
  for (int pad : {1, 2, 3}) {
    int seen = 0;
    for (const auto& s : p.setups)
      seen += static_cast<int>(std::count(s.pads.begin(), s.pads.end(), pad));
    EXPECT_EQ(seen, pad == p.references[0] ? 2 : 1) << "pad " << pad;
  }
  ASSERT_EQ(p.modes.size(), 2u);
  for (const auto& f : p.modes) {
    EXPECT_TRUE(f.identifiable) << "mode " << f.mode;
    EXPECT_GT(f.sign_margin, 50.0) << "mode " << f.mode;
  }
}

TEST(Planner, ForecastsThePapersOwnLayoutAsUndeterminedForModeTwo) {
  const auto f = pm::forecast_layout(paper_request(), {{1, 2}, {3, 2}});
  ASSERT_TRUE(f.ok()) << f.error();
  EXPECT_TRUE(f.value()[0].identifiable);
  EXPECT_FALSE(f.value()[1].identifiable);
  EXPECT_LT(f.value()[1].sign_margin, 1e-6);
  EXPECT_LT(f.value()[1].reference_strength, 1e-12);
}

TEST(Planner, SevenPadsThreeModesAvoidEveryNode) {
  // A 4 m beam with pads at L/8 .. 7L/8: mode 2's node at pad 4, mode 3's near L/3 and 2L/3.
  std::vector<double> pos;
  for (int i = 1; i <= 7; ++i)
    pos.push_back(4.0 * i / 8.0);
  const auto plan = pm::plan_layout(beam_request(pos, {1, 2, 3}, 2, 4.0));
  ASSERT_TRUE(plan.ok()) << plan.error();
  const pm::LayoutPlan& p = plan.value();
  ASSERT_EQ(p.references.size(), 1u);
  // The best single reference has the largest smallest |phi| over the three modes: L/4 or 3L/4
  // (0.71, 1.0, 0.71), never 4 (mode 2's node).
  EXPECT_TRUE(p.references[0] == 2 || p.references[0] == 6) << p.references[0];
  EXPECT_EQ(p.setups.size(), 6u);
  EXPECT_EQ(p.relocations, 5);
  for (const auto& f : p.modes)
    EXPECT_TRUE(f.identifiable) << "mode " << f.mode;
}

TEST(Planner, TakesTwoReferencesWhenNoSinglePadObservesEveryMode) {
  // Mode A vanishes at pads 1 and 2, mode B at pads 3 and 4: one reference cannot carry both.
  pm::PlanRequest r;
  r.pads = {1, 2, 3, 4, 5};
  r.pos_m = {1, 2, 3, 4, 5};
  r.modes = {1, 2};
  r.sensors = 3;
  r.prior.resize(5, 2);
  r.prior << 0.0, 1.0,  //
      0.0, 0.8,         //
      1.0, 0.0,         //
      0.7, 0.0,         //
      0.5, 0.5;
  r.z_min = 200.0;  // pad 5 alone (0.5, 0.5): margin 118, not enough; a pair: 235
  const auto plan = pm::plan_layout(r);
  ASSERT_TRUE(plan.ok()) << plan.error();
  EXPECT_EQ(plan.value().references.size(), 2u);
  for (const auto& f : plan.value().modes)
    EXPECT_TRUE(f.identifiable);
  // With two sensors there is no such layout, and the error says which mode fails.
  r.sensors = 2;
  const auto none = pm::plan_layout(r);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("makes every target mode identifiable"), std::string::npos)
      << none.error();
}

TEST(Planner, ReplanningCountsMovingAReferenceAndUsesOnlyMeasuredPads) {
  std::vector<double> pos;
  for (int i = 1; i <= 5; ++i)
    pos.push_back(3.0 * i / 6.0);
  pm::PlanRequest r = beam_request(pos, {1, 2}, 2, 3.0);
  r.already = {{3, 4}};  // a first setup at midspan (mode 2's node) and beside it
  const auto plan = pm::plan_layout(r);
  ASSERT_TRUE(plan.ok()) << plan.error();
  const pm::LayoutPlan& p = plan.value();
  ASSERT_EQ(p.references.size(), 1u);
  EXPECT_EQ(p.references[0], 4) << "the measured pad that observes both modes";
  EXPECT_EQ(p.setups.size(), 3u);  // pads 1, 2 and 5 remain
  EXPECT_EQ(p.relocations, 3);     // the reference stays where it is
  r.already = {{3, 2}};
  const auto moved = pm::plan_layout(r);
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved.value().references[0], 2);
}

TEST(Planner, RefusesBadRequestsWithTheirReason) {
  pm::PlanRequest r = paper_request();
  r.sensors = 1;
  EXPECT_EQ(pm::plan_layout(r).error(), "sensors 1: at least 2");
  r = paper_request();
  r.pos_m.pop_back();
  EXPECT_EQ(pm::plan_layout(r).error(), "pos_m has 2 entries for 3 pads");
  r = paper_request();
  r.prior.col(1).setZero();
  EXPECT_EQ(pm::plan_layout(r).error(), "mode 2: prior is zero at every pad");
  r = paper_request();
  r.already = {{1, 7}};
  EXPECT_EQ(pm::plan_layout(r).error(), "already-measured setup 1: pad 7 is not a candidate");
}

TEST(Planner, LoadsAPriorFileAndNamesTheBadLine) {
  const fs::path dir = fs::temp_directory_path() / "perch-planner-test";
  fs::create_directories(dir);
  const fs::path good = dir / "good.csv";
  std::ofstream(good) << "# perch-mode-prior v1\npad,pos_m,mode_1,mode_3\n1,0.5,0.38,0.92\n"
                         "2,1.0,0.71,0.71\n";
  const auto p = pm::load_prior(good.string());
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p.value().modes, (std::vector<int>{1, 3}));
  EXPECT_EQ(p.value().pads, (std::vector<int>{1, 2}));
  EXPECT_DOUBLE_EQ(p.value().prior(1, 1), 0.71);
  const fs::path bad = dir / "bad.csv";
  std::ofstream(bad) << "# perch-mode-prior v1\npad,pos_m,mode_1\n1,0.5,0.38\n2,x,0.71\n";
  EXPECT_EQ(pm::load_prior(bad.string()).error(),
            bad.string() + ":4: column 2: \"x\" is not a finite number");
  const fs::path nomagic = dir / "nomagic.csv";
  std::ofstream(nomagic) << "pad,pos_m,mode_1\n";
  EXPECT_EQ(pm::load_prior(nomagic.string()).error(),
            nomagic.string() + ":1: not a perch-mode-prior v1 file (first line)");
  fs::remove_all(dir);
}
