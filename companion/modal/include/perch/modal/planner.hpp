// SPDX-License-Identifier: BSD-3-Clause
// Sensor-layout planning: which pads the sensors occupy in each setup so that every target
// mode can be identified and stitched, with the fewest relocations (the paper's future work).
//
// Model. P candidate pads with prior mode shapes phi_m,l (any scale per mode; normalised here
// to unit max magnitude over the candidates), S sensors. A plan keeps a set R of r reference
// pads occupied in every setup (1 <= r < S) and moves the other S - r sensors over the
// remaining pads, in order along the structure: n = ceil((P - r) / (S - r)) setups, and
// (n - 1) (S - r) relocations after the first placement (a last, partly filled setup also
// occupies already-measured pads, which only strengthens its reference).
//
// Each shape entry is measured with standard error sigma (relative to the mode's largest
// entry; perch-modal reports it per entry, 0.001-0.003 for the beam's ambient records). For a
// later setup the stitch (stitch.hpp) fits its scale on the shared entries; to first order
//   N = sum_R g_l phi_l ~ sum_R phi_l^2 = D,   var(N) ~ 2 sigma^2 D,
// so the sign is observable with margin z_m = N / sd(N) = sqrt(D_m / 2) / sigma, and
//   var(c) / c^2 ~ 2 sigma^2 / D_m   (both the anchor's and the setup's entries are noisy),
//   var(g_l) ~ sigma^2 (1 + 2 phi_l^2 / D_m)   for a roving pad l: its own noise plus the scale's.
// A mode is identifiable when z_m >= z_min (default 5: the stitch flags |N| < 3 sd(N), and
// landing errors move the reference off the prior's value). The score of a plan is the
// Fisher-information view of the same numbers: the largest predicted standard error of any
// stitched entry over the target modes (smaller is better).
//
// Choice: among the reference sets of the smallest size r that make every target mode
// identifiable, the one with the smallest score (ties: the larger min_m z_m, then the lower
// pad ids). Fewest relocations first, because with S sensors each extra reference costs
// setups. Exhaustive over C(P, r) sets; refused beyond max_candidate_sets.
//
// Replanning between setups (`already` not empty): the pads already measured keep their
// measured shapes in place of the prior (better: they carry the real structure), the sensors
// that stay must be a subset of the last setup's pads, and only the pads not yet measured are
// planned.
#pragma once

#include <Eigen/Dense>
#include <istream>
#include <string>
#include <vector>

#include "perch/modal/beam_theory.hpp"
#include "perch/modal/result.hpp"

namespace perch::modal {

struct PlanRequest {
  std::vector<int> pads;       // candidate pad ids
  std::vector<double> pos_m;   // per pad, along the structure (orders the roving sweep)
  Eigen::MatrixXd prior;       // pads x target modes: prior shape amplitudes
  std::vector<int> modes;      // labels of the target modes (columns of prior)
  int sensors = 2;             // per setup
  double entry_sigma = 0.003;  // standard error of a shape entry, relative to the max
  double z_min = 5.0;          // sign margin for a mode to count as identifiable
  long max_candidate_sets = 200000;
  // Replanning: the setups already measured (pad ids per setup, in order); empty: plan all.
  std::vector<std::vector<int>> already;
};

struct PlannedSetup {
  std::vector<int> pads;        // every occupied pad (references first)
  std::vector<int> references;  // pads shared with the setups before it
};

struct ModeForecast {
  int mode = 0;
  double reference_strength = 0.0;  // sqrt(D_m): norm of the reference entries (unit max)
  double sign_margin = 0.0;         // z_m
  double max_entry_stderr = 0.0;    // largest predicted standard error of a stitched entry
  bool identifiable = false;
};

struct LayoutPlan {
  std::vector<PlannedSetup> setups;  // the new setups (after `already`)
  std::vector<int> references;
  int relocations = 0;  // sensor moves after the first placement (or after `already`)
  std::vector<ModeForecast> modes;
  double score = 0.0;  // max over modes of max_entry_stderr
  std::string reason;  // one line: why this layout
};

// The plan, or an error naming what cannot be planned (too few sensors, a mode that no
// reference set makes identifiable, bad sizes).
Result<LayoutPlan> plan_layout(const PlanRequest& request);

// The forecast for a given layout (setups of pad ids; the first is the anchor), with the same
// model: used to show a fixed layout beside the planned one.
Result<std::vector<ModeForecast>> forecast_layout(const PlanRequest& request,
                                                  const std::vector<std::vector<int>>& setups);

// Prior shapes of the simply supported beam's modes at the pads' positions.
Eigen::MatrixXd beam_prior(const BeamTheory& beam, const std::vector<double>& pos_m,
                           const std::vector<int>& modes);

// A prior from a file, `perch-mode-prior v1` CSV (for a finite-element export):
//   # perch-mode-prior v1
//   pad,pos_m,mode_1,mode_2,...        (header: the mode labels after "mode_")
//   1,0.456,0.707,1.0,...
// Errors name file:line.
struct PriorFile {
  std::vector<int> pads;
  std::vector<double> pos_m;
  std::vector<int> modes;
  Eigen::MatrixXd prior;
};
Result<PriorFile> load_prior(const std::string& path);
/// The same from a stream; `path` names it in messages.
Result<PriorFile> parse_prior(std::istream& in, const std::string& path);

}  // namespace perch::modal
