// SPDX-License-Identifier: BSD-3-Clause
// Choosing the next setup on the fly (issue 18): between two setups of a mission, the FDD of
// the setups measured so far replaces the prior where it has data, and the planner
// (planner.hpp) chooses the rest; the next setup is turned into one order per vehicle.
//
// Identified so far. The k-th identified mode (frequency order) is taken as the k-th target
// mode: the identification keeps as many peaks as there are target modes, and a wrong prior
// (a continuous or fixed-end beam planned as simply supported) still has its modes in
// frequency order. Its stitched shape at the measured pads is scaled so that its largest
// magnitude is the prior's largest over the candidates, and put in the prior's place there
// (the planner uses magnitudes only; a least-squares fit onto a wrong prior would shrink the
// data towards zero); entries whose sign the data cannot give (stitching undetermined) keep
// the prior. The largest reported
// entry standard error raises the planner's entry_sigma. The agreement of the prior with the
// data, MAC(prior, v) over the measured pads, is reported per mode: a low one says the prior
// was wrong there, and only the measured pads carry the structure's real shape.
//
// Why this is the adaptive part: the planner's sign margin depends only on the reference
// pads' amplitudes, and the references of the remaining setups must be pads already measured
// (replanning, planner.hpp), whose amplitudes are now measured. A reference the prior put on
// a node of the real structure is replaced by a measured pad that observes every mode.
//
// Orders. The next setup's pads P: a vehicle standing on a pad of P stays; the vehicles on
// other pads move to the pads of P nobody stands on, the nearest pad first (vehicles taken
// in name order); a vehicle left without a pad finishes (the mission's finish action). Every
// pad measured and nothing left to plan: every vehicle finishes. When no remaining layout
// makes every target mode identifiable (the planner's error), the sweep goes on with the
// measured pad of the last setup that has the largest smallest amplitude over the modes as
// reference, and the decision says so (fallback).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "perch/modal/analysis.hpp"
#include "perch/modal/planner.hpp"

namespace perch::modal {

// One identified mode, reduced to what the planner needs.
struct IdentifiedMode {
  int mode = 0;  // target mode label it is taken for
  double freq_hz = 0.0;
  std::vector<int> pads;                     // measured pads (ascending)
  std::vector<std::optional<double>> shape;  // per pad: stitched entry, none where undetermined
  double max_entry_stderr = 0.0;             // largest per-setup entry standard error
  bool determined = true;
  double prior_mac = 0.0;  // MAC of the prior against the data at the determined pads
};

// The k-th mode of `analysis` as the k-th target mode (above); at most modes.size().
std::vector<IdentifiedMode> identified_modes(const ModalAnalysis& analysis,
                                             const std::vector<int>& target_modes);

struct AdaptiveRequest {
  PlanRequest plan;                        // candidates, prior, modes, sensors, sigma, z_min
  std::vector<std::vector<int>> measured;  // pads per setup measured so far, in order
  std::vector<IdentifiedMode> identified;  // from the FDD of those setups (may be empty)
  std::map<std::string, int> vehicle_pad;  // where each vehicle stands now
};

struct VehicleOrder {
  enum class Action { kStay, kMove, kFinish };
  std::string vehicle;
  Action action = Action::kStay;
  int from_pad = 0;
  int to_pad = 0;  // kMove
};

const char* to_string(VehicleOrder::Action action);

struct LayoutDecision {
  int setup = 0;                       // number of the next setup (1-based); 0 when finished
  std::vector<int> pads;               // the next setup's pads
  std::vector<int> references;         // shared with the setups before it
  std::vector<VehicleOrder> orders;    // one per vehicle, in name order
  std::vector<std::vector<int>> rest;  // the planned setups after the next one (a forecast)
  std::vector<ModeForecast> forecast;  // of the measured setups plus the planned ones
  std::vector<IdentifiedMode> identified;
  int relocations = 0;  // of the next setup: vehicles that move
  bool finished = false;
  bool fallback = false;     // no plan made every mode identifiable: the sweep goes on
  double entry_sigma = 0.0;  // used by the planner
  std::string reason;        // one line
};

// The next setup and the orders, or an error naming the bad input (a vehicle on a pad that is
// not a candidate, two vehicles on one pad, a measured setup that names an unknown pad).
Result<LayoutDecision> decide_next_setup(const AdaptiveRequest& request);

// The decision as one line of JSON (no newline), for the mission log.
std::string to_json_line(const LayoutDecision& decision);

}  // namespace perch::modal
