// SPDX-License-Identifier: BSD-3-Clause
#include <cstdio>
#include <type_traits>

#include "perch/mission/config.hpp"
#include "perch/mission/inputs.hpp"
#include "perch/mission/intents.hpp"

namespace perch::mission {

const char* to_string(CopterMode mode) {
  switch (mode) {
    case CopterMode::kStabilize:
      return "STABILIZE";
    case CopterMode::kGuided:
      return "GUIDED";
    case CopterMode::kLoiter:
      return "LOITER";
    case CopterMode::kRtl:
      return "RTL";
    case CopterMode::kLand:
      return "LAND";
  }
  return "?";
}

const char* to_string(AckResult result) {
  switch (result) {
    case AckResult::kAccepted:
      return "ACCEPTED";
    case AckResult::kTemporarilyRejected:
      return "TEMPORARILY_REJECTED";
    case AckResult::kDenied:
      return "DENIED";
    case AckResult::kUnsupported:
      return "UNSUPPORTED";
    case AckResult::kFailed:
      return "FAILED";
    case AckResult::kInProgress:
      return "IN_PROGRESS";
    case AckResult::kCancelled:
      return "CANCELLED";
  }
  return "?";
}

const char* to_string(SearchPattern pattern) {
  return pattern == SearchPattern::kLawnMower ? "lawn_mower" : "expanding_square";
}

const char* to_string(GateMode mode) {
  return mode == GateMode::kOn ? "on" : mode == GateMode::kOff ? "off" : "auto";
}

const char* to_string(Autopilot autopilot) {
  switch (autopilot) {
    case Autopilot::kArduPilot:
      return "ardupilot";
    case Autopilot::kPx4:
      return "px4";
    case Autopilot::kPerch:
      return "perch";
    case Autopilot::kUnknown:
      break;
  }
  return "unknown";
}

const char* to_string(LocationAction action) {
  return action == LocationAction::kLand ? "land" : "register";
}

const char* to_string(RestartAction action) {
  return action == RestartAction::kResume ? "resume" : "return_home";
}

const char* to_string(LocationFailedAction action) {
  return action == LocationFailedAction::kNextLocation ? "next_location" : "return_home";
}

const char* to_string(FinishAction action) {
  return action == FinishAction::kReturnHome ? "return_home" : "stay_landed";
}

std::uint16_t ack_command_of(const Intent& intent) {
  if (std::holds_alternative<SetModeIntent>(intent)) return kMavCmdDoSetMode;
  if (std::holds_alternative<ArmDisarmIntent>(intent)) return kMavCmdComponentArmDisarm;
  if (std::holds_alternative<TakeoffIntent>(intent)) return kMavCmdNavTakeoff;
  return 0;
}

std::string describe(const Intent& intent) {
  return std::visit(
      [](const auto& i) -> std::string {
        using T = std::decay_t<decltype(i)>;
        char buf[160];
        if constexpr (std::is_same_v<T, SetModeIntent>) {
          std::snprintf(buf, sizeof buf, "SET_MODE %s", to_string(i.mode));
        } else if constexpr (std::is_same_v<T, ArmDisarmIntent>) {
          std::snprintf(buf, sizeof buf, "%s", i.arm ? "ARM" : "DISARM");
        } else if constexpr (std::is_same_v<T, TakeoffIntent>) {
          std::snprintf(buf, sizeof buf, "TAKEOFF %.2f m", static_cast<double>(i.altitude_m));
        } else if constexpr (std::is_same_v<T, PositionTargetIntent>) {
          std::snprintf(buf, sizeof buf, "POSITION_TARGET ned=(%.2f, %.2f, %.2f) m yaw=%.3f rad",
                        static_cast<double>(i.pos_ned_m[0]), static_cast<double>(i.pos_ned_m[1]),
                        static_cast<double>(i.pos_ned_m[2]), static_cast<double>(i.yaw_rad));
        } else if constexpr (std::is_same_v<T, LandingTargetStreamIntent>) {
          std::snprintf(buf, sizeof buf, "LANDING_TARGET stream %s (location %d)",
                        i.enable ? "on" : "off", i.location_index);
        } else {
          return "STATUSTEXT " + i.text;
        }
        return buf;
      },
      intent);
}

}  // namespace perch::mission
