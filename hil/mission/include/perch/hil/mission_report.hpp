// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a mission campaign reports: per run the truth the HIL kept (JSON), per
// vehicle and location over all runs the statistics of the Must-show table
// (landed / skipped, landing error, registration error, time and battery),
// and the positions the modal analysis reads (perch-modal --mission-log).
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "perch/hil/mission_runner.hpp"

namespace perch::hil {

nlohmann::json to_json(const MissionRunResult& run);
/// Back from to_json (truth.json of a run); errors name the missing field.
companion::Expected<MissionRunResult> run_from_json(const nlohmann::json& j);
/// The world's geometry (structure and pads, site frame) for the plots.
nlohmann::json to_json(const WorldConfig& world);

/// Statistics of a sample (NaN-free); empty: count 0 and zeros.
struct SampleStats {
  std::size_t count = 0;
  double p50 = 0, p95 = 0, max = 0, mean = 0;
};
SampleStats stats_of(std::vector<double> v);

struct LocationCampaignStats {
  std::string vehicle, location, action;
  std::size_t runs = 0, landed = 0, registered = 0, skipped = 0;
  std::size_t unplanned = 0;  // adaptive layout: never ordered there (not a failure)
  std::size_t on_structure = 0, within_5cm = 0, registration_within_2cm = 0;
  SampleStats landing_error_m, registration_error_m, time_to_land_s, time_on_location_s,
      battery_used_pct;
};

struct MissionCampaignSummary {
  std::string mission;
  std::size_t runs = 0, hangs = 0, finished = 0;
  std::size_t crashes = 0;  // vehicles that tilted past 60 deg (lost control)
  std::size_t landings = 0, landings_within_5cm = 0, landings_on_structure = 0;
  std::size_t registrations = 0, registrations_within_2cm = 0;
  SampleStats mission_time_s, cpu_s, wall_s;
  std::vector<LocationCampaignStats> locations;  // vehicle by vehicle, in mission order
  /// Every landing on the structure within 5 cm, every registration within
  /// 2 cm, no hang, no crash, every location landed or registered.
  bool pass() const;
};

MissionCampaignSummary summarize_missions(const std::string& mission,
                                          const std::vector<MissionRunResult>& runs);
nlohmann::json to_json(const MissionCampaignSummary& s);
/// The fixed-width table printed on stdout.
std::string summary_table(const MissionCampaignSummary& s);

/// JSON lines for `perch-modal --mission-log` (hil/structure/README.md):
/// per landed location of the structure, {"event":"landed","location":k,
/// "true_pos_along_beam_m":x}; per registration, {"event":"registered",
/// "location":k,"pos_along_beam_m":x}; k is the 1-based index of the
/// world's pad nearest the sensor.
void write_modal_positions(const WorldConfig& world, const MissionRunResult& run,
                           std::ostream& out);

}  // namespace perch::hil
