// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A sensor-deployment mission in lockstep: the mission world (every vehicle
// and its flight controller at 400 Hz) and, per vehicle, the companion's own
// core (perch::companion::MissionCompanion) in-process, joined only by what
// joins them on the aircraft: MAVLink bytes through the real codec, camera
// frames, and the events the companions relay to each other.
//
// Per 2.5 ms tick t (simulated time; no clock reads, same seed, same bytes):
//   companion -> FC bytes due at t  --> MavlinkEndpoint.receive
//   FC -> companion bytes due at t  --> MissionCompanion.on_fc_bytes
//   frames due at t                 --> MissionCompanion.on_frame (its LANDING_TARGET -> link)
//   every companion period          --> MissionCompanion.tick (bytes -> link), events -> others
//   capture instant and wants_frame --> render the camera's view of the truth at t,
//                                       deliver at t + latency (N(mean, std), >= 5 ms, in order)
//   every vehicle steps (controller, precision-landing library, telemetry, physics)
//   FC output                       --> link, due at t + link latency
//
// Companion clock: FC time + a per-vehicle offset, so the companion maps
// frame times to FC time through its own TIMESYNC, as on the aircraft.
//
// Ends when every companion is finished (and each vehicle at rest), or at
// the simulated-time or wall-clock limit: a hang, which is a failure.
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "perch/companion/expected.hpp"
#include "perch/hil/layout_station.hpp"
#include "perch/hil/mission_world.hpp"
#include "perch/mission/mission_log.hpp"

namespace perch::hil {

struct MissionRunOptions {
  std::string fleet_file;  // the mission (one vehicle) or fleet file
  std::string out_dir;     // per-vehicle JSON-lines logs, console logs, trajectory CSV
  std::uint32_t run = 0;
  std::uint64_t seed = 1;  // run i uses seed * 1000003 + i
  double sim_limit_s = 1500.0;
  double wall_limit_s = 0.0;  // 0: none
  double link_latency_s = 0.002;
  int64_t companion_period_us = 10'000;  // MissionCompanion::tick rate
  int supersample = 1;                   // renderer anti-aliasing
  double csv_rate_hz = 10.0;
  bool frame_log = false;       // VEHICLE.frames.jsonl: every frame's solve (MissionCompanion)
  bool fc_streams_off = false;  // every FC stream rate 0 at start (stock ArduCopter port)
  /// `--fc`: every vehicle's precision landing (WorldVehicleSpec::fc).
  fc::PrecLandKind fc = fc::PrecLandKind::perch;
  /// Companion restart: vehicle `vehicle`'s companion is destroyed `at_s`
  /// after its milestone `after_event` (e.g. "left L1"; empty: after the
  /// start) and a new one, constructed at the first unfinished location of
  /// its log (failsafe.on_restart decides what it does), starts `down_s`
  /// later. Meanwhile the flight controller hears nothing.
  struct Restart {
    std::string vehicle;
    std::string after_event;
    double at_s = 0;
    double down_s = 2.0;
  };
  std::optional<Restart> restart;
  /// Go on from the logs a killed process left in out_dir: each companion
  /// starts at the first location its log does not show finished (the
  /// world starts afresh, every vehicle at its home).
  bool resume = false;
  /// Progress, about once per simulated second.
  struct Progress {
    double sim_s;
    std::vector<std::string> states;  // per vehicle "name:STATE Lk"
  };
  std::function<void(const Progress&)> progress;
  std::ostream* console = nullptr;  // companions' transition lines (null: to files)
  /// The layout station's options, used when a vehicle's mission has adaptive_layout
  /// (layout_station.hpp); its decisions also go to out_dir/layout.jsonl.
  LayoutStationOptions layout;
};

/// Truth kept by the HIL for one location of one vehicle.
struct LocationTruth {
  std::string name;
  std::string action;  // "land" / "register"
  std::string result;  // from the companion's summary
  std::string reason;
  int landing_attempts = 0;
  std::optional<double> landing_error_m;  // CG vs the pad's landing point, horizontal, at rest
  std::optional<double> landing_error_n_m, landing_error_e_m;
  bool on_structure = false;             // came to rest on the structure's top face
  std::optional<double> sensor_along_m;  // true sensor position along the structure axis
  // Registration: registered vs true position of the landed vehicle's sensor.
  std::optional<double> registration_error_m;
  std::optional<double> registered_along_m, true_along_m;
  std::string registered_vehicle;
  std::optional<double> time_to_land_s, time_on_location_s, battery_used_pct;
};

struct VehicleOutcome {
  std::string name;
  bool finished = false;
  std::string final_state;
  std::string abort_reason;
  double duration_s = 0;
  double battery_start_pct = 0, battery_end_pct = 0;
  bool at_rest = false;     // disarmed on its feet at the end
  double max_tilt_deg = 0;  // worst attitude, a crash shows here
  int restarts = 0;
  std::string resume;  // what the last resume read from the log (durable_log.hpp describe)
  // The companion's calibration against the rendering camera's (world
  // camera_error): focal length error, %, and principal point offset, px.
  double focal_error_pct = 0, centre_error_px = 0;
  // Its FC's precision landing ("perch", "ardupilot") and, for ArduCopter's,
  // its counters (ac_precland.hpp): acquisitions, failed initialisations,
  // losses, LANDs entered without an acquired target (blind landings).
  std::string fc = "perch";
  std::uint32_t fc_acquisitions = 0, fc_init_failures = 0, fc_losses = 0, fc_blind_lands = 0;
  std::vector<LocationTruth> locations;
  mission::MissionSummary summary;  // the companion's own
};

struct MissionRunResult {
  std::uint32_t run = 0;
  std::uint64_t seed = 0;
  bool finished = false;  // every companion finished before the limits
  bool hang = false;
  std::string hang_reason;
  double sim_time_s = 0, wall_time_s = 0, cpu_s = 0;
  std::uint64_t frames_rendered = 0;
  std::vector<VehicleOutcome> vehicles;
  // Adaptive missions: the station's decisions (JSON lines) and the identification of every
  // setup at the end (one JSON line); empty otherwise.
  std::vector<std::string> layout_decisions;
  std::string layout_identification;
  std::vector<std::string> layout_text;  // the same for people, a line each
};

/// The vehicle's FC precision landing and its counters, into `o` (both runners).
void record_fc_precland(const WorldVehicle& v, VehicleOutcome& o);

/// Loads the fleet file and the world, and flies one run. Errors: a file
/// could not be read or the companion could not be set up (says which).
companion::Expected<MissionRunResult> run_mission(const WorldConfig& world,
                                                  const MissionRunOptions& options);

}  // namespace perch::hil
