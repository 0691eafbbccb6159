// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One precision landing in lockstep: simulated vehicle, the flight-controller
// core with its MAVLink endpoint hosting the firmware library, and a vision
// source whose LANDING_TARGETs travel through the real encoder and parser
// (with the scenario's latency and link faults). Deterministic for a seed.
// With `RunOptions::fc = FcKind::ardupilot` the flight controller lands with
// stock ArduCopter's precision landing instead of perch's library (the
// LANDING_TARGETs are the same; ArduCopter ignores their time_usec and q).
//
// Sequence (landing_sequence.hpp): GUIDED, arm, NAV_TAKEOFF to the start
// height, hold over the estimated pad for `hold_s`, then LAND (precision
// landing when the library has the target). The run ends when the vehicle
// disarms or at the scenario's timeout.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "perch/fc/hosted_precland.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/hil/synthetic_camera.hpp"
#include "perch/sim/simulation.hpp"

namespace perch::hil {

/// Which flight controller lands: perch's firmware library hosted in the
/// HIL flight controller (default), or stock ArduCopter's precision landing
/// rebuilt from its documented behaviour (hil/fc ac_precland.hpp).
using FcKind = fc::PrecLandKind;  // hil/fc hosted_precland.hpp
std::string_view to_string(FcKind k);
std::optional<FcKind> fc_kind_from_string(std::string_view s);

/// Makes the vision source of a run (default: the synthetic camera).
using VisionFactory = std::function<std::unique_ptr<VisionSource>(
    const Scenario& s, const sim::SimConfig& cfg, uint64_t run_seed)>;

struct RunOptions {
  VisionFactory vision;
  FcKind fc = FcKind::perch;
  /// Companion-side latency compensation for a flight controller that fuses
  /// on arrival (companion/link latency_hold.hpp, the code `perch-companion`
  /// flies): each LANDING_TARGET is held to capture + this [us] before it
  /// goes on the link (0: sent when the pipeline is done). With
  /// FcKind::ardupilot the FC's PLND_LAG is set to match (the lockstep link
  /// has no transit), unless fc_params sets it.
  int64_t latency_hold_us = 0;
  /// Flight-controller parameters set after the scenario's (`--fc-param
  /// NAME=VALUE`), in order; a name the FC does not have or a value out of
  /// range fails the run with the reason in final_target_state.
  std::vector<std::pair<std::string, double>> fc_params;
  double hold_s = 3.0;
  /// Pre-LAND hold follows the estimated pad (landing_sequence.hpp).
  bool hold_over_pad = true;
  /// Per-tick CSV (every `csv_every` ticks) when non-null.
  std::ostream* csv = nullptr;
  int csv_every = 4;
  /// Kill the vision source at this time after LAND (companion dies); < 0 never.
  double vision_stops_after_land_s = -1;
  /// Live status, every `status_every` ticks (perch-hil-land's status line).
  struct Status {
    double time_s;
    const char* phase;
    const char* mode;
    double height_m;     // truth, CG above the pad
    double offset_m;     // truth, horizontal distance to the pad
    const char* target;  // firmware TargetState
    uint64_t observations;
  };
  std::function<void(const Status&)> status;
  int status_every = 40;
};

struct RunResult {
  uint32_t run = 0;
  uint64_t seed = 0;
  bool landed = false;     // disarmed on its feet before the timeout
  bool precision = false;  // the library's setpoints were flying at touchdown
  double landing_error_m = 0;
  double landing_error_n_m = 0, landing_error_e_m = 0;
  double yaw_error_deg = 0;
  double time_to_land_s = 0;  // LAND to touchdown
  double est_rmse_m = 0;      // horizontal, while the estimate was valid in LAND
  double hold_offset_m = 0;   // pre-LAND hold point to the pad (truth) at the switch
  uint64_t observations = 0, fused = 0, rejected = 0;
  uint64_t parser_crc_errors = 0;
  std::string final_target_state;
  uint32_t max_retries = 0;     // the target-lost policy's retry count, highest seen
  uint32_t states_seen = 0;     // bit (1 << fw::TargetState) for every state visited
  uint64_t blackout_ticks = 0;  // ticks inside camera.blackout.after_land_s's window
  CameraCounters camera;        // the vision source's counters at the end
  uint64_t hold_late = 0;       // LANDING_TARGETs older than the hold when ready: sent at once
  double sim_time_s = 0;
  uint64_t ticks = 0;
};

/// `--fc-param NAME=VALUE` and `--latency-hold-ms N` of perch-hil lockstep
/// and campaign, into `opt`; false with the reason in *why.
bool parse_fc_param(const std::string& text, RunOptions* opt, std::string* why);
bool parse_latency_hold_ms(const std::string& text, RunOptions* opt, std::string* why);

/// The CSV header written by run_landing.
const char* landing_csv_header();

RunResult run_landing(const Scenario& s, uint32_t run, const RunOptions& opt = {});

}  // namespace perch::hil
