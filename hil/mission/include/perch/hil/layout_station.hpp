// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The base station of an adaptive mission (issue 18) in the HIL: it holds the sensors'
// records, and between setups it chooses the next layout for the fleet.
//
// Candidate pads: the world's pads in order along the structure, ids 1..N (the pad named L2
// is id 2 when it is the second from support A). When every vehicle still flying its mission
// is in REPLAN (landed, measurement done), those vehicles' pads are one setup: the station
// takes each pad's true sensor position (the HIL's truth at rest on it, first landing) and a
// registered one (true + N(0, registration_error_m^2): the adaptive missions do not fly the
// registration hover), simulates the setup's records on the beam at the true positions
// (structure::Survey, record_s long), identifies every setup so far at the registered
// positions, decides the next setup (companion/modal adaptive.hpp) and hands each vehicle its
// order (stay, move to L<id>, finish), with the decision as one JSON line. It then waits until
// every ordered vehicle has left REPLAN before the next round.
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "perch/hil/mission_world_config.hpp"
#include "perch/mission/inputs.hpp"
#include "perch/structure/survey.hpp"

namespace perch::hil {

struct LayoutStationOptions {
  std::vector<int> target_modes = {1, 2};
  double record_s = 120.0;  // simulated record per setup (the vehicles' dwell is the file's)
  int segment_length = 2048;
  double registration_error_m = 0.01;
  std::vector<double> support_m;  // intermediate supports of the simulated beam (prior: none)
};

struct StationVehicle {
  std::string name;
  bool in_replan = false;
  bool finished = false;
  std::string location;                // where it stands (REPLAN)
  std::optional<double> true_along_m;  // its sensor along the structure, at rest (truth)
};

class LayoutStation {
 public:
  LayoutStation(const WorldConfig& world, const LayoutStationOptions& options, std::uint64_t seed);

  // Orders by vehicle name when a round is due (above); empty otherwise.
  std::map<std::string, mission::LayoutOrder> poll(const std::vector<StationVehicle>& vehicles);

  const std::vector<std::string>& decisions() const { return decisions_; }  // JSON lines
  // The identification of every setup measured, as one JSON line (after the last round).
  std::string final_identification() const;
  // Each decision and the final identification for people, a line each.
  std::vector<std::string> text() const;
  const structure::Survey& survey() const { return survey_; }
  const std::vector<std::string>& pad_names() const { return names_; }

 private:
  std::vector<std::string> names_;  // by id - 1
  std::vector<double> along_m_;
  double registration_sigma_m_ = 0.01;
  structure::Survey survey_;
  std::mt19937_64 rng_;
  std::vector<std::string> waiting_;  // ordered, not yet out of REPLAN
  std::vector<std::string> decisions_;
  std::vector<std::string> text_;
  bool done_ = false;
};

}  // namespace perch::hil
