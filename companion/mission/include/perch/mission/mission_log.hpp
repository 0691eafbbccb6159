// SPDX-License-Identifier: BSD-3-Clause
// Mission progress for people and programs.
//
//   JSON lines (one object per line; every field has its unit in its name):
//     {"type":"transition","time_us":..,"from":"SEARCH","to":"APPROACH",
//      "location":"L1","event":"pad found","pos_ned_m":[n,e,d],"battery_pct":87.5}
//     {"type":"sample", ... the same without from/to/event, at most 1 per sample_period}
//     {"type":"event","time_us":..,"event":"landed L1"}
//     {"type":"registration", ... record_registration()}
//     {"type":"layout","time_us":..,"location":"L1","setup":2,"action":"move","to":"L3",
//      "outcome":"move L1 -> L3","reason":..,"plan":{...}}   (adaptive_layout: the order the
//      step acted on, and the whole decision with its reasons; flushed before acting)
//     {"type":"summary", ... to_json(summarize())}
//   Console: one line per transition,
//     "[  42.10 s] SEARCH -> APPROACH  L1  pad found  (2.41, 0.02, -2.50) m  87%"
//   STATUSTEXT: the core already emits one per transition.
//
// The formatters are pure; MissionLog writes them to an injected stream and
// flushes it after every state-change record (a DurableLineFile then fsyncs:
// durable_log.hpp).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <istream>
#include <optional>
#include <ostream>
#include <string>
#include <variant>
#include <vector>

#include "perch/mission/inputs.hpp"
#include "perch/mission/mission.hpp"
#include "perch/mission/registration.hpp"

namespace perch::mission {

nlohmann::json transition_record(const Transition& t, const MissionConfig& config,
                                 const VehicleStatus& vehicle);
std::string console_line(const Transition& t, const MissionConfig& config,
                         const VehicleStatus& vehicle, std::uint64_t start_us);

// A landed vehicle's sensor registered from a hover over it (what the modal
// analysis uses). Structure frame S = the site frame of the fleet file.
struct RegistrationRecord {
  std::string location;                         // the register location (e.g. "R1")
  std::string target;                           // what was registered (e.g. "top tag 100")
  Registration registration;                    // p_S (mean over frames), pads per frame, spread
  int frames = 0;                               // frames that registered
  std::string pad;                              // the structure pad nearest the sensor
  std::optional<Eigen::Vector3d> sensor_pad_m;  // in that pad's frame
  std::optional<double> along_axis_m;           // along the structure axis
};

nlohmann::json to_json(const RegistrationRecord& record);

// Per location: result, reason, times, battery used, the vision estimate of
// the landing point versus the touchdown position and, when the caller knows
// the truth (HIL), the landing error.
struct LocationSummary {
  std::string name;
  std::string action;  // "land" / "register"
  std::string result;  // "landed" / "registered" / "skipped" / "pending"
  std::string reason;
  int landing_attempts = 0;
  std::optional<double> time_to_land_s;      // left for it -> touchdown
  std::optional<double> time_on_location_s;  // touchdown -> take-off
  std::optional<double> battery_used_pct;    // left for it -> touchdown
  std::optional<double> vision_offset_m;     // touchdown vs vision landing point (self-check)
  std::optional<Vec3f> pad_estimate_ned_m;
  std::optional<double> landing_error_m;           // from the truth, when known (HIL)
  std::optional<RegistrationRecord> registration;  // register locations
};

// One layout order the mission acted on (adaptive_layout).
struct LayoutSummary {
  double time_s = 0.0;  // since the start of the log
  std::string location;
  int setup = 0;
  std::string action;
  std::string outcome;
  std::string reason;
};

struct MissionSummary {
  std::string mission;
  std::string final_state;
  std::string abort_reason;
  double duration_s = 0.0;
  int landed = 0;
  std::uint64_t ignored_observations = 0;
  std::vector<LocationSummary> locations;
  std::vector<LayoutSummary> layout;
};

// `landing_error_m[i]` is optional per location (empty vector: none known).
MissionSummary summarize(const Mission& mission, std::uint64_t start_us, std::uint64_t end_us,
                         const std::vector<std::optional<float>>& landing_error_m = {});
nlohmann::json to_json(const MissionSummary& summary);
// Fixed-width table for the console.
std::string summary_table(const MissionSummary& summary);

class MissionLog {
 public:
  // `console` may be null. Samples are written every `sample_period_us`.
  MissionLog(std::ostream& jsonl, std::ostream* console,
             std::uint64_t sample_period_us = 1'000'000);

  // Call after every Mission::step with its input and output.
  void record(std::uint64_t now_us, const Mission& mission, const StepInput& input,
              const StepOutput& output);
  // A registration of a landed UAV's sensor (what the modal analysis uses):
  // {"type":"registration","time_us":..,"location":..,"target":..,
  //  "sensor_structure_m":[x,y,z],"references_used":n,"spread_m":..,
  //  "frames":n,"pad":..,"sensor_pad_m":[x,y,z]|null,"along_axis_m":..|null}
  // It is also kept for the summary of its location.
  void record_registration(std::uint64_t now_us, const RegistrationRecord& record);
  // Write the summary record (and the table to the console).
  MissionSummary finish(std::uint64_t now_us, const Mission& mission,
                        const std::vector<std::optional<float>>& landing_error_m = {});

 private:
  std::ostream& jsonl_;
  std::ostream* console_;
  std::uint64_t sample_period_us_;
  std::uint64_t start_us_ = 0;
  std::uint64_t last_sample_us_ = 0;
  bool started_ = false;
  std::vector<RegistrationRecord> registrations_;
  std::vector<LayoutSummary> layout_;
};

// Resuming after a restart from a previous log: durable_log.hpp.

}  // namespace perch::mission
