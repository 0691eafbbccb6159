// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/modes.hpp"

namespace perch::fc {

std::string_view to_string(Mode m) {
  switch (m) {
    case Mode::stabilize:
      return "STABILIZE";
    case Mode::guided:
      return "GUIDED";
    case Mode::loiter:
      return "LOITER";
    case Mode::rtl:
      return "RTL";
    case Mode::land:
      return "LAND";
  }
  return "UNKNOWN";
}

std::optional<Mode> mode_from_custom(uint32_t c) {
  switch (c) {
    case 0:
      return Mode::stabilize;
    case 4:
      return Mode::guided;
    case 5:
      return Mode::loiter;
    case 6:
      return Mode::rtl;
    case 9:
      return Mode::land;
    default:
      return std::nullopt;
  }
}

uint8_t base_mode(Mode m, bool armed) {
  uint8_t b = kModeFlagCustomModeEnabled | kModeFlagStabilizeEnabled | kModeFlagManualInputEnabled;
  if (m == Mode::guided || m == Mode::rtl || m == Mode::land) b |= kModeFlagGuidedEnabled;
  if (armed) b |= kModeFlagSafetyArmed;
  return b;
}

bool allows_arming(Mode m) {
  return m == Mode::stabilize || m == Mode::guided || m == Mode::loiter;
}

}  // namespace perch::fc
