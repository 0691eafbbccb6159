// SPDX-License-Identifier: BSD-3-Clause
// The "must show" on simulated ambient data (10 min at 100 Hz, 1 mg noise, 2 %
// damping), through the real CSV writer and parser. Each experiment simulates two setups of
// 600 s at 1 kHz and analyses them: well under a second in Release.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/modal/analysis.hpp"
#include "perch/structure/experiment.hpp"
#include "test_support.hpp"

namespace pm = perch::modal;
namespace ps = perch::structure;
using pm::testing::nominal_positions_of;
using pm::testing::positions_of;
using pm::testing::to_records;

namespace {

ps::ExperimentConfig paper_config(uint64_t seed, const std::vector<std::vector<int>>& setups) {
  ps::ExperimentConfig c;
  c.setups = setups;
  c.landing_error_m = 0.05;       // within 5 cm, as the paper's landings
  c.registration_error_m = 0.01;  // registration within 2 cm (2 sigma)
  c.clock_offset_step_s = 0.0005;
  c.seed = seed;
  return c;
}

struct Outcome {
  ps::Experiment ex;
  pm::ModalAnalysis analysis;
};

Outcome run(const ps::ExperimentConfig& c, bool use_true_positions) {
  Outcome o{ps::run_experiment(c, nullptr), {}};
  const std::vector<pm::Record> records = to_records(o.ex);
  EXPECT_EQ(records.size(), c.setups.size());
  const auto a =
      pm::analyse(records, use_true_positions ? positions_of(o.ex, false) : pm::PositionMap{},
                  pm::AnalysisOptions{});
  EXPECT_TRUE(a.ok()) << (a.ok() ? "" : a.error());
  if (a.ok()) o.analysis = a.value();
  return o;
}

// The model's shape of mode `mode` (0-based) at each setup's sensors, unit max magnitude.
Eigen::VectorXd true_setup_shape(const ps::Experiment& ex, size_t setup, int mode) {
  const auto& s = ex.truth[setup].shape_at_sensor[static_cast<size_t>(mode)];
  Eigen::VectorXd v =
      Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()));
  return v / v.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(BeamIdentification, FrequenciesShapesAndMacOnThePaperLayout) {
  // Setups 1,2 then 3,2: the paper's. Reference location 2 is at midspan.
  const Outcome out = run(paper_config(1, {{1, 2}, {3, 2}}), true);
  const pm::ModalAnalysis& a = out.analysis;
  ASSERT_EQ(a.modes.size(), 2u);
  for (int r = 0; r < 2; ++r) {
    const double f_model = out.ex.truth[0].frequency_hz[static_cast<size_t>(r)];
    EXPECT_NEAR(a.modes[r].freq_hz / f_model, 1.0, 0.005) << "mode " << r + 1;
    EXPECT_NEAR(a.modes[r].damping_ratio, 0.02, 0.004) << "mode " << r + 1;
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_GE(pm::mac(a.modes[r].per_setup[k].shape, true_setup_shape(out.ex, k, r)), 0.99)
          << "mode " << r + 1 << " setup " << k + 1;
    }
    EXPECT_GE(a.modes[r].comparison.mac, 0.99) << "mode " << r + 1;
  }
  // Mode 1 stitches through a strong reference (its antinode).
  EXPECT_LT(a.modes[0].comparison.max_abs_error, 0.02);
  // Mode 2's reference sits near its node (entry ~0.15 here): the scale of setup 2 combines
  // that small entry with the modal level (NodeReferenceScaleCombinesWithModalPower).
  EXPECT_LT(a.modes[1].comparison.max_abs_error, 0.02);
}

TEST(BeamIdentification, StitchedShapesWithin002WithAWellConditionedReference) {
  // Same beam, sensors and landings, but the sensor that stays is at location 1 (L/4), where
  // neither mode has a node: every stitched entry within 0.02 of theory at the true positions.
  for (uint64_t seed : {1u, 2u, 3u}) {
    const Outcome out = run(paper_config(seed, {{2, 1}, {3, 1}}), true);
    ASSERT_EQ(out.analysis.modes.size(), 2u);
    for (int r = 0; r < 2; ++r) {
      const pm::TheoryComparison& c = out.analysis.modes[r].comparison;
      EXPECT_NEAR(
          out.analysis.modes[r].freq_hz / out.ex.truth[0].frequency_hz[static_cast<size_t>(r)], 1.0,
          0.005);
      EXPECT_GE(c.mac, 0.99);
      EXPECT_LT(c.max_abs_error, 0.02) << "seed " << seed << " mode " << r + 1;
    }
    EXPECT_TRUE(out.analysis.warnings.empty());
  }
}

TEST(BeamIdentification, ReferenceAtTheNodeOfMode2IsFlagged) {
  // No landing error: location 2 is exactly at mode 2's node, so the reference carries no
  // information about setup 2's scale or sign for that mode. It must be flagged, not hidden.
  ps::ExperimentConfig c = paper_config(4, {{1, 2}, {3, 2}});
  c.landing_error_m = 0.0;
  const Outcome out = run(c, true);
  ASSERT_EQ(out.analysis.modes.size(), 2u);
  EXPECT_FALSE(out.analysis.modes[0].stitched.weak_reference[1]);
  EXPECT_TRUE(out.analysis.modes[1].stitched.weak_reference[1]);
  EXPECT_FALSE(out.analysis.warnings.empty());
}

TEST(BeamIdentification, NominalPositionsInflateTheErrorRegistrationRemovesIt) {
  // +/-5 cm landing error; the same identified shapes compared with theory at the nominal,
  // the registered and the true positions. The error at mode 2's node (location 2) is what the
  // paper's Table 2 shows (up to 0.33); registration brings it back near the true-position one.
  double nominal_worst = 0.0, registered_worst = 0.0, true_worst = 0.0;
  for (uint64_t seed : {1u, 3u, 5u}) {
    const ps::ExperimentConfig c = paper_config(seed, {{1, 2}, {3, 2}});
    const ps::Experiment ex = ps::run_experiment(c, nullptr);
    const std::vector<pm::Record> records = to_records(ex);
    auto worst_error = [&](const pm::PositionMap& p) {
      const auto a = pm::analyse(records, p, pm::AnalysisOptions{});
      EXPECT_TRUE(a.ok());
      double e = 0.0;
      for (const auto& m : a.value().modes)
        e = std::max(e, m.comparison.max_abs_error);
      return e;
    };
    const double nominal = worst_error(nominal_positions_of(ex));
    const double registered = worst_error(positions_of(ex, true));
    const double truth = worst_error(positions_of(ex, false));
    EXPECT_GT(nominal, 2.0 * registered) << "seed " << seed;
    nominal_worst = std::max(nominal_worst, nominal);
    registered_worst = std::max(registered_worst, registered);
    true_worst = std::max(true_worst, truth);
  }
  EXPECT_GT(nominal_worst, 0.1);
  EXPECT_LT(registered_worst, 0.06);
  RecordProperty("nominal_worst", std::to_string(nominal_worst));
  RecordProperty("registered_worst", std::to_string(registered_worst));
  RecordProperty("true_worst", std::to_string(true_worst));
}

TEST(BeamIdentification, LandedUavMassesLowerTheFrequenciesAsTheModelSays) {
  // 0.5 kg at each sensor (a small UAV with its node): the identified frequencies follow the
  // Ritz model of the loaded beam, not the bare beam's theory.
  ps::ExperimentConfig c = paper_config(2, {{1, 2}, {3, 2}});
  c.uav_mass_kg = 0.5;
  const Outcome out = run(c, true);
  ASSERT_EQ(out.analysis.modes.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    for (int r = 0; r < 2; ++r) {
      const double f_model = out.ex.truth[k].frequency_hz[static_cast<size_t>(r)];
      EXPECT_NEAR(out.analysis.modes[r].per_setup[k].freq_hz / f_model, 1.0, 0.005);
      EXPECT_LT(f_model, 0.99 * ps::bare_beam_frequency_hz(c.beam, r + 1));
    }
  }
}

TEST(BeamIdentification, HammerImpulseRecordGivesTheSameFrequencies) {
  ps::ExperimentConfig c = paper_config(3, {{1, 2}});
  c.excitation.ambient = false;
  c.excitation.hammer = true;
  c.excitation.hammer_time_s = 0.5;
  c.sim.duration_s = 20.0;
  const ps::Experiment ex = ps::run_experiment(c, nullptr);
  // Nothing but sensor noise before the hammer (2 mg = 2 sigma of the noise + 1 LSB).
  for (int i = 0; i < 45; ++i) {
    EXPECT_LT(std::abs(ex.records[0].acc_mps2[0][static_cast<size_t>(i)]), 0.004 * 9.81 + 0.01);
  }
  pm::AnalysisOptions o;
  o.welch.segment_length = 512;  // 0.2 Hz: the response lasts a few seconds
  o.welch.min_segments = 2;
  o.peaks.max_modes = 2;
  const auto a = pm::analyse(to_records(ex), {}, o);
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_EQ(a.value().modes.size(), 2u);
  EXPECT_NEAR(a.value().modes[0].freq_hz / ex.truth[0].frequency_hz[0], 1.0, 0.01);
  EXPECT_NEAR(a.value().modes[1].freq_hz / ex.truth[0].frequency_hz[1], 1.0, 0.01);
}

TEST(BeamIdentification, NodeReferenceScaleCombinesWithModalPower) {
  // The paper's layout: the staying node at location 2, near mode 2's node. Seed 11 lands it
  // where mode 2's reference entry is 0.025, seed 6 where it is 0.167.
  // Stitching by the reference alone (or switching to the band energy of s_1 at a threshold,
  // as before) was off by 0.038 (seed 6) and 0.044 (seed 11); the inverse-variance
  // combination of the reference and modal-level scales keeps every entry within 0.02.
  struct Case {
    uint64_t seed;
    bool reference_dominates;
  };
  for (const Case& k : {Case{11, false}, Case{6, true}}) {
    const Outcome out = run(paper_config(k.seed, {{1, 2}, {3, 2}}), true);
    ASSERT_EQ(out.analysis.modes.size(), 2u);
    const pm::ModeEstimate& m2 = out.analysis.modes[1];
    EXPECT_EQ(m2.stitched.method[1], pm::ScaleMethod::kCombined);
    EXPECT_FALSE(m2.stitched.sign_undetermined[1]) << "seed " << k.seed;
    EXPECT_LT(m2.comparison.max_abs_error, 0.02) << "seed " << k.seed;
    if (k.reference_dominates) {
      EXPECT_GT(m2.stitched.reference_weight[1], 0.3) << "seed " << k.seed;
    } else {
      EXPECT_LT(m2.stitched.reference_weight[1], 0.1) << "seed " << k.seed;
    }
    // Mode 1's reference is its antinode: the reference carries the most weight.
    EXPECT_GT(out.analysis.modes[0].stitched.reference_weight[1], 0.5) << "seed " << k.seed;
    EXPECT_LT(out.analysis.modes[0].comparison.max_abs_error, 0.02) << "seed " << k.seed;
  }
}
