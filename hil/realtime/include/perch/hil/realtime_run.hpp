// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One precision landing in real time over a pseudo-terminal, with the real
// companion program as a separate process.
//
//   perch-hil-realtime (this process)                 perch-companion run (child)
//   400 Hz loop on CLOCK_MONOTONIC:                   --serial /dev/pts/N
//     sim + FlightController + PrecLandHost           --camera unix:SOCK
//     MavlinkEndpoint <-> ByteFaultLink <-> pty master ==== pty slave
//     capture instants --> FrameStreamer thread ====== UNIX socket (frames,
//                          (render, delay, send)        capture times)
//
// The pty and the frame socket are the only things joining the processes.
// Flight-controller time is sim time, sim time 0 = CLOCK_MONOTONIC `epoch`;
// each frame carries epoch + capture time (the companion's own clock, which
// it maps back to the flight controller's with TIMESYNC).
//
// Sequence as the lockstep run (landing_run.hpp): GUIDED, arm, take off to
// the start height, hold `hold_s`, LAND; ends at disarm (+1 s settling) or at
// the scenario's timeout.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "perch/companion/expected.hpp"
#include "perch/fc/hosted_precland.hpp"
#include "perch/hil/byte_faults.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/mavlink/signing.hpp"

namespace perch::hil {

struct RealtimeOptions {
  std::string companion_path;  // perch-companion executable
  std::string calib_path;      // empty: the committed default
  std::string pad_path;        // empty: the scenario's layout or the default
  std::string work_dir;        // socket, mount file, companion log
  /// Which precision landing LAND flies (`--fc`): perch's firmware library
  /// or stock ArduCopter's (hil/fc ac_precland.hpp; the FC then also
  /// identifies as a stock ArduPilot and starts with every stream off).
  fc::PrecLandKind fc = fc::PrecLandKind::perch;
  uint32_t run = 0;
  /// Renderer anti-aliasing (samples per pixel per axis, render::RendererOptions).
  int supersample = 1;  // 1 fits the real-time budget on a loaded 2-core machine
  double hold_s = 3.0;
  double tolerance_m = 0.10;
  /// Applied to both directions of the pty relay (scenario's link.* when unset).
  ByteFaultConfig faults;
  bool faults_from_scenario = true;
  /// SIGKILL the companion this long after LAND; < 0 never.
  double kill_companion_after_land_s = -1;
  /// Every telemetry stream of the FC off until the companion asks, as a
  /// stock ArduCopter's companion port (fc::EndpointConfig::stock_companion_port).
  bool fc_streams_off = false;
  /// MAVLink 2 signing of the flight controller, as ArduPilot with a stored
  /// key (fc::EndpointConfig::Signing); nullopt: unsigned.
  std::optional<mav::SigningKey> fc_signing_key;
  /// Its local signing timestamp at boot [10 us since 2015-01-01]: the
  /// program passes the wall clock (mav::signing_timestamp_now()).
  uint64_t fc_signing_timestamp = 0;
  /// Given to perch-companion run as --signing-key / --accept-unsigned
  /// (empty: not given).
  std::string companion_signing_key_path;
  std::string companion_accept_unsigned;
  /// The flight starts at the companion's first HEARTBEAT the FC accepts;
  /// without one in this time the run ends with `failure` set.
  double companion_wait_s = 10.0;
  /// Flight-controller / firmware parameters set before take-off.
  std::map<std::string, double> params;
  /// Live status, ~10 Hz.
  struct Status {
    double time_s;
    const char* phase;
    const char* mode;
    double height_m;  // truth, CG above the pad
    double offset_m;  // truth, horizontal distance to the pad
    bool est_valid;
    double est_error_m;  // |estimate - truth|, horizontal
    const char* target;  // firmware TargetState, or ArduCopter's target state
    uint64_t fused;
    double overrun_ms;  // how late the loop ticks are
  };
  std::function<void(const Status&)> status;
};

struct RealtimeResult {
  bool landed = false;
  bool within_tolerance = false;
  bool precision = false;
  double landing_error_m = 0, landing_error_n_m = 0, landing_error_e_m = 0;
  double yaw_error_deg = 0;
  double time_to_land_s = 0;
  double est_rmse_m = 0;
  std::string final_target_state;
  /// `--fc ardupilot`: AcPrecLand's acquisitions, failed initialisations
  /// ("PrecLand: Init Failed") and losses over the run.
  uint32_t ac_acquisitions = 0, ac_init_failures = 0, ac_losses = 0;
  uint32_t ac_blind_lands = 0;  // LAND entered without an acquired target
  uint32_t fc_param_reads = 0;  // PARAM_REQUEST_READs the FC got (the companion's PLND_* check)
  std::string fc = "perch";     // which precision landing flew ("perch", "ardupilot")
  uint64_t landing_targets_in = 0, fused = 0, rejected = 0;
  uint64_t parser_crc_errors = 0, parser_bytes = 0;
  /// The FC parser's signing counters (0 without --fc-signing-key).
  uint64_t fc_signed_frames = 0, fc_bad_signatures = 0, fc_unsigned_refused = 0, fc_replayed = 0,
           fc_old_timestamps = 0;
  uint64_t frames_sent = 0, frames_dropped = 0, frames_skipped_busy = 0, frames_late = 0;
  double render_ms_mean = 0;
  ByteFaultStats to_companion, to_fc;
  double sim_time_s = 0, wall_time_s = 0;
  double cpu_s = 0;                  // this process (user + system)
  double companion_cpu_s = 0;        // the child, after it exited
  uint64_t ticks = 0, overruns = 0;  // ticks more than 1 ms late
  double max_overrun_ms = 0;
  bool companion_killed = false;
  int companion_exit = -1;  // exit code, or -signal
  std::string companion_log;
  /// Why the flight did not start (no companion HEARTBEAT accepted in
  /// companion_wait_s, and what the FC refused); empty when it flew.
  std::string failure;
};

/// Errors: the pty, socket or companion could not be set up (says which).
/// A companion whose HEARTBEAT never arrives is a result with `failure`.
companion::Expected<RealtimeResult> run_realtime(const Scenario& s, const RealtimeOptions& opt);

/// The summary JSON (one object, the lockstep run's field names plus the
/// real-time ones).
std::string to_json(const Scenario& s, const RealtimeResult& r);

}  // namespace perch::hil
