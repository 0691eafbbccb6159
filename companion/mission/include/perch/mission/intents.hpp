// SPDX-License-Identifier: BSD-3-Clause
// Commands the mission core asks of the flight controller, as plain structs.
//
// Each intent names the ArduCopter-compatible MAVLink action it stands for, so
// the adapter's mapping is mechanical and the core never depends on the codec:
//
//   SetModeIntent          COMMAND_LONG MAV_CMD_DO_SET_MODE (176),
//                          param1 = MAV_MODE_FLAG_CUSTOM_MODE_ENABLED (1),
//                          param2 = custom_mode (ArduCopter: GUIDED 4, RTL 6, LAND 9)
//   ArmDisarmIntent        COMMAND_LONG MAV_CMD_COMPONENT_ARM_DISARM (400), param1 = 1/0
//   TakeoffIntent          COMMAND_LONG MAV_CMD_NAV_TAKEOFF (22), param7 = altitude [m]
//   PositionTargetIntent   SET_POSITION_TARGET_LOCAL_NED, MAV_FRAME_LOCAL_NED (1),
//                          position + velocity feed-forward + yaw
//   LandingTargetStreamIntent  starts/stops the LANDING_TARGET stream of the
//                          vision pipeline (not a MAVLink message by itself)
//   StatusTextIntent       STATUSTEXT (severity as MAV_SEVERITY)
//
// Frames: local NED with its origin at home, metres, radians.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace perch::mission {

// ArduCopter flight modes by custom_mode number (HEARTBEAT.custom_mode).
enum class CopterMode : std::uint32_t {
  kStabilize = 0,
  kGuided = 4,
  kLoiter = 5,
  kRtl = 6,
  kLand = 9
};

const char* to_string(CopterMode mode);

// MAV_CMD numbers the core waits an acknowledgement for.
inline constexpr std::uint16_t kMavCmdNavTakeoff = 22;
inline constexpr std::uint16_t kMavCmdDoSetMode = 176;
inline constexpr std::uint16_t kMavCmdComponentArmDisarm = 400;

// MAV_RESULT values of COMMAND_ACK.result.
enum class AckResult : std::uint8_t {
  kAccepted = 0,
  kTemporarilyRejected = 1,
  kDenied = 2,
  kUnsupported = 3,
  kFailed = 4,
  kInProgress = 5,
  kCancelled = 6,
};

const char* to_string(AckResult result);

// MAV_SEVERITY subset.
enum class Severity : std::uint8_t {
  kEmergency = 0,
  kCritical = 2,
  kError = 3,
  kWarning = 4,
  kNotice = 5,
  kInfo = 6
};

struct SetModeIntent {
  CopterMode mode;
};

struct ArmDisarmIntent {
  bool arm;
};

struct TakeoffIntent {
  float altitude_m;  // above home
};

struct PositionTargetIntent {
  std::array<float, 3> pos_ned_m;
  std::array<float, 3> vel_ned_mps;  // feed-forward along the path
  float yaw_rad;                     // NED heading, 0 = north
};

struct LandingTargetStreamIntent {
  bool enable;
  int location_index;  // whose pad the pipeline should look for; -1 = none
};

struct StatusTextIntent {
  Severity severity;
  std::string text;  // at most 50 characters reach the wire (STATUSTEXT.text)
};

using Intent = std::variant<SetModeIntent, ArmDisarmIntent, TakeoffIntent, PositionTargetIntent,
                            LandingTargetStreamIntent, StatusTextIntent>;

using Intents = std::vector<Intent>;

// MAV_CMD whose COMMAND_ACK confirms the intent; 0 when none is expected.
std::uint16_t ack_command_of(const Intent& intent);

// One line naming the intent and its arguments, for logs and test messages.
std::string describe(const Intent& intent);

}  // namespace perch::mission
