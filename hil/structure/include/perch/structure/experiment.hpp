// SPDX-License-Identifier: BSD-3-Clause
// The paper's relocated-sensor experiment on the beam (Section 4.2): several setups, each a
// set of locations holding one sensor node, sharing a reference location.
//
// Positions per location: nominal (the pad), true (where the sensor landed: from the mission
// log, or nominal + U(-e, e) with e = landing_error_m), registered (from the mission log, or
// true + N(0, registration_error_m^2)). A sensor that stays at a location between setups
// keeps its true position (one landing per location). Node j of a setup (j = 0, 1, ...) has
// clock offset j * clock_offset_step_s. With uav_mass_kg > 0 each setup's beam carries that
// mass at each of its sensors' true positions.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "perch/structure/beam.hpp"
#include "perch/structure/beam_sim.hpp"

namespace perch::structure {

// Positions per location from a mission (read by perch::modal::load_mission_logs, the one
// parser of the mission logs; see companion/modal/include/perch/modal/mission_log.hpp).
struct MissionPositions {
  std::map<int, double> true_pos_m;        // by location: where the sensor landed (HIL truth)
  std::map<int, double> registered_pos_m;  // by location: what registration measured
};

struct LocationTruth {
  int location = 0;
  double nominal_pos_m = 0.0;
  double true_pos_m = 0.0;
  double registered_pos_m = 0.0;
};

struct ExperimentConfig {
  BeamProperties beam;
  std::vector<std::vector<int>> setups = {{1, 2}, {3, 2}};
  std::vector<double> nominal_pos_m = {1.825 / 4.0, 1.825 / 2.0, 3.0 * 1.825 / 4.0};
  double landing_error_m = 0.0;
  double registration_error_m = 0.01;
  double uav_mass_kg = 0.0;
  double clock_offset_step_s = 0.0;
  int basis_size = 12;
  NodeParams node;
  Excitation excitation;
  SimParams sim;
  uint64_t seed = 1;
};

struct SetupTruth {
  std::vector<double> frequency_hz;                  // model modes with this setup's masses
  std::vector<std::vector<double>> shape_at_sensor;  // [mode][sensor], mass-normalised
};

struct Experiment {
  std::vector<LocationTruth> locations;
  std::vector<SetupRecord> records;
  std::vector<SetupTruth> truth;
};

/// Parses "1,2/3,2" (or "1,2;3,2"): setups separated by '/' or ';', locations by ','.
bool parse_setups(const std::string& spec, std::vector<std::vector<int>>* setups,
                  std::string* error);

/// Checks the configuration; returns an empty string or the reason it is invalid.
std::string validate(const ExperimentConfig& config, const MissionPositions* mission);

/// Runs every setup. mission may be null. Call validate() first.
Experiment run_experiment(const ExperimentConfig& config, const MissionPositions* mission);

}  // namespace perch::structure
