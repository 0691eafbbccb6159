// SPDX-License-Identifier: BSD-3-Clause
#include "perch/structure/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace perch::structure {

bool parse_setups(const std::string& spec, std::vector<std::vector<int>>* setups,
                  std::string* error) {
  setups->clear();
  std::string normalised = spec;
  for (char& c : normalised) {
    if (c == ';') c = '/';
  }
  std::stringstream groups(normalised);
  std::string group;
  while (std::getline(groups, group, '/')) {
    std::vector<int> locations;
    std::stringstream items(group);
    std::string item;
    while (std::getline(items, item, ',')) {
      size_t used = 0;
      int value = 0;
      try {
        value = std::stoi(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != item.size() || value < 1) {
        *error = "setup " + std::to_string(setups->size() + 1) + ": \"" + item +
                 "\" is not a location id (integer >= 1)";
        return false;
      }
      locations.push_back(value);
    }
    if (locations.empty()) {
      *error = "setup " + std::to_string(setups->size() + 1) + " lists no location";
      return false;
    }
    setups->push_back(locations);
  }
  if (setups->empty()) {
    *error = "no setup given";
    return false;
  }
  return true;
}

std::string validate(const ExperimentConfig& c, const MissionPositions* mission) {
  const int n_loc = static_cast<int>(c.nominal_pos_m.size());
  for (size_t s = 0; s < c.setups.size(); ++s) {
    for (int loc : c.setups[s]) {
      if (loc < 1 || loc > n_loc) {
        return "setup " + std::to_string(s + 1) + " uses location " + std::to_string(loc) +
               " but only " + std::to_string(n_loc) + " locations are defined";
      }
    }
  }
  if (!(c.beam.length_m > 0.0) || !std::isfinite(c.beam.length_m)) {
    return "beam length must be positive";
  }
  for (double x : c.nominal_pos_m) {
    if (!(x > 0.0 && x < c.beam.length_m)) return "a nominal position is outside the beam";
  }
  for (double x : c.beam.support_pos_m) {
    if (!(x > 0.0 && x < c.beam.length_m)) return "an intermediate support is outside the beam";
  }
  if (mission != nullptr) {
    for (const auto& [loc, x] : mission->true_pos_m) {
      if (!(x > 0.0 && x < c.beam.length_m)) {
        return "mission log: landing at location " + std::to_string(loc) + " is off the beam";
      }
    }
  }
  if (c.sim.duration_s <= 0.0) return "duration must be positive";
  if (c.sim.damping_ratio <= 0.0 || c.sim.damping_ratio >= 1.0) return "damping must be in (0, 1)";
  if (c.basis_size < 2) return "at least 2 modes are needed";
  if (c.excitation.ambient_band_hz >= c.sim.sim_rate_hz / 2.0) return "ambient band above Nyquist";
  if (c.node.anti_alias_cutoff_hz >= c.sim.sim_rate_hz / 2.0)
    return "anti-alias cutoff above Nyquist";
  return "";
}

Experiment run_experiment(const ExperimentConfig& c, const MissionPositions* mission) {
  Experiment ex;
  std::mt19937_64 rng(c.seed * 7919ULL + 17ULL);
  std::uniform_real_distribution<double> landing(-c.landing_error_m, c.landing_error_m);
  std::normal_distribution<double> registration(0.0, c.registration_error_m);
  for (size_t i = 0; i < c.nominal_pos_m.size(); ++i) {
    LocationTruth lt;
    lt.location = static_cast<int>(i + 1);
    lt.nominal_pos_m = c.nominal_pos_m[i];
    lt.true_pos_m = lt.nominal_pos_m + landing(rng);
    const double registration_error_m = registration(rng);
    bool registered_in_log = false;
    if (mission != nullptr) {
      if (auto it = mission->true_pos_m.find(lt.location); it != mission->true_pos_m.end()) {
        lt.true_pos_m = it->second;
      }
      if (auto it = mission->registered_pos_m.find(lt.location);
          it != mission->registered_pos_m.end()) {
        lt.registered_pos_m = it->second;
        registered_in_log = true;
      }
    }
    // Without a registration in the log, registration is simulated around the true position.
    if (!registered_in_log) lt.registered_pos_m = lt.true_pos_m + registration_error_m;
    ex.locations.push_back(lt);
  }

  for (size_t s = 0; s < c.setups.size(); ++s) {
    std::vector<SensorPlacement> sensors;
    std::vector<PointMass> masses;
    for (size_t j = 0; j < c.setups[s].size(); ++j) {
      const LocationTruth& lt = ex.locations[static_cast<size_t>(c.setups[s][j] - 1)];
      SensorPlacement p;
      p.name = "s" + std::to_string(j + 1);
      p.location = lt.location;
      p.nominal_pos_m = lt.nominal_pos_m;
      p.true_pos_m = lt.true_pos_m;
      p.clock_offset_s = static_cast<double>(j) * c.clock_offset_step_s;
      sensors.push_back(p);
      if (c.uav_mass_kg > 0.0) masses.push_back({lt.true_pos_m, c.uav_mass_kg});
    }
    const BeamModes modes = BeamModes::build(c.beam, c.basis_size, masses);
    const int setup_id = static_cast<int>(s + 1);
    ex.records.push_back(simulate_setup(setup_id, modes, sensors, c.node, c.excitation, c.sim,
                                        c.seed * 1000003ULL + static_cast<uint64_t>(setup_id)));
    SetupTruth truth;
    for (int i = 0; i < modes.count(); ++i) {
      truth.frequency_hz.push_back(modes.frequency_hz(i));
      std::vector<double> at;
      for (const SensorPlacement& p : sensors)
        at.push_back(modes.shape(i, p.true_pos_m));
      truth.shape_at_sensor.push_back(at);
    }
    ex.truth.push_back(truth);
  }
  return ex;
}

}  // namespace perch::structure
