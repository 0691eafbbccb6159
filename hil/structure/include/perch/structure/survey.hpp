// SPDX-License-Identifier: BSD-3-Clause
// A modal survey set up by setups, for the adaptive layout (issue 18): the candidate pads, the
// sensors' true and registered positions per pad, the records of the setups measured so far
// (beam_sim.hpp at the true positions), their identification (companion/modal analysis.hpp at
// the registered positions) and the next setup chosen from it (companion/modal adaptive.hpp).
// The HIL's layout station (hil/mission) and the layout benchmark (tests/bench/modal) both
// drive one; it holds no clock and no I/O.
//
// Setup k (1-based) is simulated with seed `seed * 1000003 + k` (as run_experiment does), on
// the beam without added masses; a sensor that stays keeps its pad's true position. The prior
// is the simply supported beam of the same length at the pads' nominal positions, whatever
// the simulated beam is (intermediate supports make it wrong, on purpose).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "perch/modal/adaptive.hpp"
#include "perch/modal/analysis.hpp"
#include "perch/structure/beam.hpp"
#include "perch/structure/beam_sim.hpp"

namespace perch::structure {

struct SurveyConfig {
  BeamProperties beam;
  int basis_size = 12;
  NodeParams node;
  Excitation excitation;
  SimParams sim;
  std::vector<double> nominal_pos_m;  // candidate pads 1..N, from support A
  std::vector<int> target_modes = {1, 2};
  int sensors = 2;
  double entry_sigma = 0.003;  // the planner's before any data
  double z_min = 5.0;
  // Every prominent peak is identified (peaks.max_modes = 0) and the target modes are taken
  // as the lowest ones: the N highest peaks can include a higher mode that is strong at the
  // pads (mode 4 at L/8) and lose a target mode.
  modal::AnalysisOptions analysis;
  std::uint64_t seed = 1;
};

class Survey {
 public:
  explicit Survey(SurveyConfig config);

  // Where the sensor on pad `pad` is (true, from the landing) and where registration puts it.
  // The first call per pad counts; later ones are ignored (one landing per pad).
  void set_position(int pad, double true_pos_m, double registered_pos_m);
  // Simulates the next setup on these pads; every pad needs a position. Error: why not.
  modal::Result<int> measure(const std::vector<int>& pads);
  // The identification of every setup so far, at the registered positions.
  modal::Result<modal::ModalAnalysis> analyse() const;
  // The next setup and the vehicles' orders (pad 0: at home), from analyse() when there is a
  // setup (an identification that fails is reported in the decision's reason, the prior used).
  modal::Result<modal::LayoutDecision> decide(const std::map<std::string, int>& vehicle_pad) const;

  const SurveyConfig& config() const { return config_; }
  const std::vector<std::vector<int>>& setups() const { return setups_; }
  const std::map<int, double>& true_pos_m() const { return true_pos_m_; }
  const std::map<int, double>& registered_pos_m() const { return registered_pos_m_; }
  // The simulated beam's mode i (0-based, frequency order) at x: for scoring.
  double true_shape(int i, double x_m) const { return modes_.shape(i, x_m); }
  double true_frequency_hz(int i) const { return modes_.frequency_hz(i); }

 private:
  SurveyConfig config_;
  BeamModes modes_;
  std::map<int, double> true_pos_m_, registered_pos_m_;
  std::vector<std::vector<int>> setups_;
  std::vector<modal::Record> records_;
};

}  // namespace perch::structure
