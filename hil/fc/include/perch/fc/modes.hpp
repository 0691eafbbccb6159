// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Flight modes with ArduCopter's custom_mode numbers and the HEARTBEAT
// base_mode flags ArduCopter reports.
#include <cstdint>
#include <optional>
#include <string_view>

namespace perch::fc {

enum class Mode : uint32_t {
  stabilize = 0,
  guided = 4,
  loiter = 5,
  rtl = 6,
  land = 9,
};

std::string_view to_string(Mode m);
/// The mode for an ArduCopter custom_mode number, if this controller has it.
std::optional<Mode> mode_from_custom(uint32_t custom_mode);

// MAV_MODE_FLAG bits (MAVLink common.xml).
inline constexpr uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr uint8_t kModeFlagTestEnabled = 2;
inline constexpr uint8_t kModeFlagAutoEnabled = 4;
inline constexpr uint8_t kModeFlagGuidedEnabled = 8;
inline constexpr uint8_t kModeFlagStabilizeEnabled = 16;
inline constexpr uint8_t kModeFlagHilEnabled = 32;
inline constexpr uint8_t kModeFlagManualInputEnabled = 64;
inline constexpr uint8_t kModeFlagSafetyArmed = 128;

/// ArduCopter's base_mode: custom mode, stabilize and manual input always;
/// guided for the modes that navigate on their own; armed when armed.
uint8_t base_mode(Mode m, bool armed);

/// Modes from which arming is allowed (ArduCopter refuses RTL and LAND).
bool allows_arming(Mode m);

}  // namespace perch::fc
