// SPDX-License-Identifier: BSD-3-Clause
// Mission description: where to go, how fast, how long each state may last and
// what to do when something fails. Loaded from YAML by load_mission_file()
// (mission_yaml.hpp); every field has the unit in its name.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace perch::mission {

enum class SearchPattern { kLawnMower, kExpandingSquare };
// What to do when a location cannot be landed on (pad not found in time,
// approach or yaw alignment timed out, descent retries exhausted).
enum class LocationFailedAction { kNextLocation, kReturnHome };
// After the last location: stay landed on it, or take off and return home.
enum class FinishAction { kReturnHome, kStayLanded };
// Started while the vehicle is already flying (the companion restarted
// mid-mission): carry on from the first unfinished location, or go home.
enum class RestartAction { kReturnHome, kResume };

// Land on the pad (deploy the sensor), or hover over it so the vision
// pipeline can register what lies there (another UAV's top tag).
enum class LocationAction { kLand, kRegister };

const char* to_string(SearchPattern pattern);
const char* to_string(LocationAction action);
const char* to_string(LocationFailedAction action);
const char* to_string(FinishAction action);
const char* to_string(RestartAction action);

struct Location {
  std::string name;
  std::string pad_file;                     // path as written in the mission file
  std::vector<int> tag_ids;                 // the pad's tags; detections of others are ignored
  std::array<float, 3> approx_pos_ned_m{};  // approximate landing point (z = pad surface)
  // The pad's x axis from north, degrees, site frame. With approx_pos_ned_m
  // it is the pad's pose in the structure frame that a registration refers
  // to (survey both when registering); the landing aligns with the detected
  // yaw, not this one.
  float yaw_deg = 0.0F;
  LocationAction action = LocationAction::kLand;
  // land: time on the pad while the sensor records; register: hover time
  float dwell_s = 60.0F;
  // leave on "measurement done" (dwell_s is then the limit)
  bool wait_for_measurement_done = false;
  // Do not leave for this location before this external event (e.g. another
  // UAV's "uav1 landed L1"); empty = no wait. Limited by limits.wait_event_s.
  std::string wait_for;
};

struct SearchConfig {
  SearchPattern pattern = SearchPattern::kExpandingSquare;
  float half_width_m = 2.0F;    // the pattern covers +-half_width_m around the approximate position
  float lane_spacing_m = 0.8F;  // distance between parallel legs (below the camera footprint)
};

// Time limit of each state [s]. Exceeding one takes the state's failsafe.
struct TimeLimits {
  float preflight_s = 30.0F;
  float arm_s = 15.0F;
  float takeoff_s = 30.0F;
  float transit_s = 120.0F;
  float search_s = 90.0F;
  float approach_s = 30.0F;
  float align_yaw_s = 15.0F;
  float land_s = 60.0F;
  float return_home_s = 180.0F;
  float link_hold_s = 5.0F;
  float wait_event_s = 600.0F;  // waiting for a location's `wait_for` event
  float replan_s = 120.0F;      // REPLAN: waiting for the layout order (adaptive_layout)
};

struct Tolerances {
  float waypoint_m = 0.3F;  // transit / search waypoint reached
  float altitude_m = 0.3F;  // climb complete
  float hover_m = 0.15F;    // horizontal error to finish the approach
  float yaw_rad = 0.0873F;  // 5 deg, yaw alignment complete
  float settle_s = 1.0F;    // error must stay inside tolerance this long
};

struct Failsafe {
  LocationFailedAction location_failed = LocationFailedAction::kNextLocation;
  FinishAction finish = FinishAction::kReturnHome;
  RestartAction on_restart = RestartAction::kReturnHome;
  int land_retries = 2;        // climbs and re-approaches after losing the pad in descent
  float target_lost_s = 1.5F;  // no wanted-pad pose for this long = lost
  float min_visible_height_m =
      0.3F;                          // below this height over the pad, loss is expected (too close)
  float heartbeat_timeout_s = 3.0F;  // link considered lost
  float camera_timeout_s = 1.0F;     // preflight: frames must be this fresh
  float battery_reserve_pct = 30.0F;  // below this: return home
  float ack_timeout_s = 1.5F;         // COMMAND_ACK wait per attempt
  int command_retries = 3;            // attempts per command
  float disarm_wait_s = 3.0F;         // landed but still armed this long: command disarm
};

// When LAND may start: a flight controller whose own precision landing
// acquires the target (stock ArduCopter: LANDING_TARGETs no more than 0.5 s
// apart for 2 s) lands blind, beside the pad, when LAND starts before that.
// With the gate on, ALIGN_YAW (the GUIDED hover over the pad) ends only once
// the pad has been tracked without a gap longer than `max_gap_s` for
// `tracked_s` (≥ 2 s: ArduCopter's 2 s, plus margin for the link and the
// companion's latency hold), and PRECISION_LAND goes back up (REACQUIRE)
// when the FC reports the target lost ("PrecLand: Target Lost", "PrecLand:
// Init Failed") above min_visible_height_m.
enum class GateMode { kAuto, kOn, kOff };
const char* to_string(GateMode mode);
struct AcquisitionGate {
  // auto: on unless the FC is known to acquire by itself from capture-time
  // stamped targets (perch's firmware, PX4): on for ArduPilot and an FC not
  // yet identified.
  GateMode mode = GateMode::kAuto;
  float tracked_s = 2.5F;
  float max_gap_s = 0.5F;
};

struct MissionConfig {
  std::string name;
  std::array<float, 3> home_ned_m{};  // normally the origin
  float search_height_m = 3.0F;       // above home
  float approach_height_m = 1.5F;     // above the pad for the approach hover and yaw alignment
  float transit_speed_mps = 1.5F;
  float search_speed_mps = 0.5F;
  float approach_speed_mps = 0.3F;
  float setpoint_period_s = 0.1F;  // position targets at 10 Hz
  int detections_to_confirm = 3;   // consecutive wanted-pad poses before the approach starts
  SearchConfig search;
  TimeLimits limits;
  Tolerances tolerance;
  Failsafe failsafe;
  AcquisitionGate acquisition;
  // After each landed location's dwell ("measurement done"), ask for the next layout (REPLAN)
  // and follow the order: stay for the next setup, move to another of `locations`, or finish.
  // `locations` are then the candidate pads; the first is flown first.
  bool adaptive_layout = false;
  std::vector<Location> locations;
};

}  // namespace perch::mission
