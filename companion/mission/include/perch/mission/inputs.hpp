// SPDX-License-Identifier: BSD-3-Clause
// What the mission core is told on each step. The caller (the companion
// service, the HIL harness, a test) assembles it from MAVLink telemetry, the
// vision pipeline and the operator; the core never reads a clock or a device.
//
// Time base: every *_us field is in the caller's monotonic clock, the same one
// that supplies `now_us` to Mission::step. 0 means "never".
// Frames: local NED with its origin at home, metres, radians.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "perch/mission/intents.hpp"

namespace perch::mission {

// The flight controller's kind, as the companion identified it (HEARTBEAT's
// autopilot, AUTOPILOT_VERSION; companion/link streams.hpp).
enum class Autopilot { kUnknown, kArduPilot, kPx4, kPerch };
const char* to_string(Autopilot autopilot);

// Link and sensor freshness, for the preflight checks and the link failsafe.
struct LinkStatus {
  std::uint64_t last_heartbeat_us = 0;  // last HEARTBEAT from the flight controller
  std::uint64_t last_frame_us = 0;      // last camera frame delivered by the pipeline
  bool time_synced = false;             // TIMESYNC offset estimate converged
  Autopilot autopilot = Autopilot::kUnknown;
};

// Vehicle state reported by the flight controller.
struct VehicleStatus {
  bool armed = false;             // HEARTBEAT.base_mode & MAV_MODE_FLAG_SAFETY_ARMED
  std::uint32_t custom_mode = 0;  // HEARTBEAT.custom_mode (ArduCopter mode number)
  bool ready = false;             // flight controller reports ready to arm (EKF, pre-arm)
  bool on_ground = true;          // EXTENDED_SYS_STATE landed state ON_GROUND
  std::optional<std::array<float, 3>> pos_ned_m;  // LOCAL_POSITION_NED, empty until valid
  float yaw_rad = 0.0F;                           // ATTITUDE.yaw
  std::optional<float> battery_remaining_pct;     // SYS_STATUS, empty when unknown
};

// One pose of a pad from the vision pipeline, already expressed in NED
// (vehicle position + attitude-rotated camera measurement at capture time).
struct PadObservation {
  std::uint64_t capture_time_us = 0;
  std::vector<int> tag_ids;              // tags that contributed to the solve
  std::array<float, 3> pad_pos_ned_m{};  // landing point M
  float pad_yaw_rad = 0.0F;              // heading of the pad's x axis in NED
};

struct CommandAck {
  std::uint16_t command = 0;  // MAV_CMD
  AckResult result = AckResult::kAccepted;
};

// The layout step's answer (adaptive_layout): what this vehicle does for the next setup, as
// decided from the identification so far (companion/modal adaptive.hpp, by whoever holds the
// records: the base station, the HIL). `reason` and `plan_json` (the whole decision, one JSON
// object) go to the log before the mission acts on it.
struct LayoutOrder {
  enum class Action { kStay, kMove, kFinish };
  Action action = Action::kStay;
  std::string location;  // kMove: the location (of this vehicle's mission) to fly to
  int setup = 0;         // the setup this order is for
  std::string reason;
  std::string plan_json;
};

const char* to_string(LayoutOrder::Action action);

// Everything new since the previous step.
struct StepInput {
  LinkStatus link;
  VehicleStatus vehicle;
  std::vector<PadObservation> pads;  // every pad solved since the last step
  std::vector<CommandAck> acks;      // every COMMAND_ACK received since the last step
  bool start_requested = false;      // operator: begin (from Idle)
  bool abort_requested = false;      // operator: return home now
  bool measurement_done = false;
  std::vector<std::string> events;  // external events (other vehicles), see Location::wait_for
                                    // sensor: recording of the current location finished
  std::optional<LayoutOrder> layout_order;  // in REPLAN: the next setup's order
  // The FC's own precision landing said since the last step that it lost
  // the target or could not acquire it (its STATUSTEXT, e.g. "PrecLand:
  // Target Lost"; MavlinkAdapter).
  std::optional<std::string> fc_precland_lost;
};

}  // namespace perch::mission
