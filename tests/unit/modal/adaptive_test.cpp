// SPDX-License-Identifier: BSD-3-Clause
// Choosing the next setup from the FDD so far (companion/modal adaptive.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "perch/modal/adaptive.hpp"

namespace pm = perch::modal;

namespace {

constexpr double kL = 1.825;

pm::AdaptiveRequest paper_request() {
  pm::BeamTheory beam;
  pm::AdaptiveRequest q;
  q.plan.pads = {1, 2, 3};
  q.plan.pos_m = {kL / 4, kL / 2, 3 * kL / 4};
  q.plan.modes = {1, 2};
  q.plan.sensors = 2;
  q.plan.prior = pm::beam_prior(beam, q.plan.pos_m, q.plan.modes);
  return q;
}

// Identified modes at pads with the given entries (mode 1, mode 2 per pad).
std::vector<pm::IdentifiedMode> identified(const std::vector<int>& pads,
                                           const std::vector<double>& mode1,
                                           const std::vector<double>& mode2) {
  pm::IdentifiedMode a, b;
  a.mode = 1;
  b.mode = 2;
  a.pads = b.pads = pads;
  for (size_t i = 0; i < pads.size(); ++i) {
    a.shape.emplace_back(mode1[i]);
    b.shape.emplace_back(mode2[i]);
  }
  a.max_entry_stderr = b.max_entry_stderr = 0.002;
  return {a, b};
}

const pm::VehicleOrder& order_of(const pm::LayoutDecision& d, const std::string& vehicle) {
  for (const pm::VehicleOrder& o : d.orders) {
    if (o.vehicle == vehicle) return o;
  }
  throw std::runtime_error("no order for " + vehicle);
}

}  // namespace

TEST(Adaptive, FirstSetupFromThePriorSendsEveryVehicleOut) {
  pm::AdaptiveRequest q = paper_request();
  q.vehicle_pad = {{"uav1", 0}, {"uav2", 0}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(d.value().setup, 1);
  EXPECT_EQ(d.value().pads, (std::vector<int>{1, 2}));
  EXPECT_EQ(d.value().rest, (std::vector<std::vector<int>>{{1, 3}}));
  EXPECT_EQ(d.value().relocations, 2);
  for (const auto& o : d.value().orders)
    EXPECT_EQ(o.action, pm::VehicleOrder::Action::kMove);
}

TEST(Adaptive, DataLikeThePriorKeepsTheStrongReference) {
  pm::AdaptiveRequest q = paper_request();
  q.measured = {{1, 2}};
  q.identified = identified({1, 2}, {0.707, 1.0}, {1.0, 0.004});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 2}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(d.value().setup, 2);
  EXPECT_EQ(d.value().pads, (std::vector<int>{1, 3}));
  EXPECT_EQ(d.value().references, (std::vector<int>{1}));
  EXPECT_EQ(order_of(d.value(), "uav1").action, pm::VehicleOrder::Action::kStay);
  EXPECT_EQ(order_of(d.value(), "uav2").action, pm::VehicleOrder::Action::kMove);
  EXPECT_EQ(order_of(d.value(), "uav2").to_pad, 3);
  EXPECT_EQ(d.value().relocations, 1);
  EXPECT_FALSE(d.value().fallback);
  EXPECT_GT(d.value().identified[1].prior_mac, 0.99);
  EXPECT_EQ(d.value().reason.find("prior disagrees"), std::string::npos) << d.value().reason;
}

TEST(Adaptive, AReferenceOnARealNodeIsReplacedByAMeasuredPad) {
  // The data say pad 1 is on mode 2's node (the prior put it at the antinode): the reference
  // moves to pad 2, whose vehicle stays, and the vehicle on pad 1 goes to pad 3.
  pm::AdaptiveRequest q = paper_request();
  q.measured = {{1, 2}};
  q.identified = identified({1, 2}, {0.8, 1.0}, {0.003, 1.0});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 2}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(d.value().pads, (std::vector<int>{2, 3}));
  EXPECT_EQ(order_of(d.value(), "uav2").action, pm::VehicleOrder::Action::kStay);
  EXPECT_EQ(order_of(d.value(), "uav1").action, pm::VehicleOrder::Action::kMove);
  EXPECT_EQ(order_of(d.value(), "uav1").to_pad, 3);
  EXPECT_LT(d.value().identified[1].prior_mac, 0.9);
  EXPECT_NE(d.value().reason.find("mode 2: prior disagrees"), std::string::npos)
      << d.value().reason;
}

TEST(Adaptive, APastSetupWhoseSignIsLostMakesTheSweepGoOnAndSaysSo) {
  // Four pads; setup 2 was stitched through pad 1, which the data put on mode 2's node: no
  // remaining layout can give that setup's sign, so no plan makes every mode identifiable.
  pm::BeamTheory beam;
  pm::AdaptiveRequest q;
  q.plan.pads = {1, 2, 3, 4};
  q.plan.pos_m = {kL / 5, 2 * kL / 5, 3 * kL / 5, 4 * kL / 5};
  q.plan.modes = {1, 2};
  q.plan.sensors = 2;
  q.plan.prior = pm::beam_prior(beam, q.plan.pos_m, q.plan.modes);
  q.measured = {{1, 2}, {1, 3}};
  q.identified = identified({1, 2, 3}, {0.6, 1.0, 1.0}, {0.0, 1.0, -1.0});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 3}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_TRUE(d.value().fallback);
  ASSERT_EQ(d.value().pads.size(), 2u);
  EXPECT_EQ(d.value().pads[1], 4);
  EXPECT_NE(d.value().pads[0], 1);  // the reference is not the node pad
  EXPECT_NE(d.value().reason.find("no layout of the remaining pads"), std::string::npos)
      << d.value().reason;
}

TEST(Adaptive, EveryPadMeasuredFinishesEveryVehicle) {
  pm::AdaptiveRequest q = paper_request();
  q.measured = {{1, 2}, {1, 3}};
  q.identified = identified({1, 2, 3}, {0.707, 1.0, 0.707}, {1.0, 0.0, -1.0});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 3}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_TRUE(d.value().finished);
  EXPECT_EQ(d.value().setup, 0);
  for (const auto& o : d.value().orders)
    EXPECT_EQ(o.action, pm::VehicleOrder::Action::kFinish);
}

TEST(Adaptive, AVehicleWithoutAPadInTheNextSetupFinishes) {
  pm::AdaptiveRequest q = paper_request();
  q.plan.sensors = 2;
  q.measured = {{1, 2}};
  q.identified = identified({1, 2}, {0.707, 1.0}, {1.0, 0.0});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 2}, {"uav3", 0}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok()) << d.error();
  EXPECT_EQ(order_of(d.value(), "uav1").action, pm::VehicleOrder::Action::kStay);
  // Pad 3 is free: the nearest vehicle not in the setup takes it (uav2 from pad 2), and
  // uav3 at home has nothing left.
  EXPECT_EQ(order_of(d.value(), "uav2").to_pad, 3);
  EXPECT_EQ(order_of(d.value(), "uav3").action, pm::VehicleOrder::Action::kFinish);
}

TEST(Adaptive, BadInputIsNamed) {
  pm::AdaptiveRequest q = paper_request();
  q.vehicle_pad = {{"uav1", 7}, {"uav2", 1}};
  auto d = pm::decide_next_setup(q);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("uav1 stands on pad 7"), std::string::npos);
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 1}};
  d = pm::decide_next_setup(q);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("two vehicles"), std::string::npos);
  q.vehicle_pad = {{"uav1", 1}};
  d = pm::decide_next_setup(q);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("1 vehicles for 2 sensors"), std::string::npos);
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 2}};
  q.measured = {{1, 9}};
  d = pm::decide_next_setup(q);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("pad 9"), std::string::npos);
}

TEST(Adaptive, TheDecisionIsOneLineOfJson) {
  pm::AdaptiveRequest q = paper_request();
  q.measured = {{1, 2}};
  q.identified = identified({1, 2}, {0.707, 1.0}, {1.0, 0.004});
  q.vehicle_pad = {{"uav1", 1}, {"uav2", 2}};
  const auto d = pm::decide_next_setup(q);
  ASSERT_TRUE(d.ok());
  const std::string line = pm::to_json_line(d.value());
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto j = nlohmann::json::parse(line);
  EXPECT_EQ(j["pads"], (std::vector<int>{1, 3}));
  EXPECT_EQ(j["orders"][1]["vehicle"], "uav2");
  EXPECT_EQ(j["orders"][1]["action"], "move");
  EXPECT_EQ(j["orders"][1]["to_pad"], 3);
  EXPECT_EQ(j["identified"][1]["shape"][0], 1.0);
  EXPECT_FALSE(j["reason"].get<std::string>().empty());
}
