// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>

#include "perch/fc/flight_modes.hpp"

namespace perch::fc {

std::string_view to_string(GuidedPhase p) {
  switch (p) {
    case GuidedPhase::idle:
      return "idle";
    case GuidedPhase::takeoff:
      return "takeoff";
    case GuidedPhase::position:
      return "position";
    case GuidedPhase::velocity:
      return "velocity";
  }
  return "?";
}

ModeDemand GuidedMode::run(ModeContext& c) {
  switch (phase_) {
    case GuidedPhase::takeoff: {
      const ModeDemand d = hold_targets(c.targets);
      // ArduCopter's takeoff completes within 10 cm of the target altitude.
      if (std::abs(c.in.pos_ned_m.z() - c.targets.pos_ned_m.z()) < 0.1) {
        phase_ = GuidedPhase::position;
        c.events.emplace_back("Takeoff complete");
      }
      return d;
    }
    case GuidedPhase::velocity: {
      if (c.in.time_us - velocity_time_us_ >
          static_cast<uint64_t>(c.params.guided_timeout_s * 1e6)) {
        // GUID_TIMEOUT: no fresh velocity target, hold where the vehicle is.
        c.targets.hold(c.in);
        phase_ = GuidedPhase::position;
        return hold_targets(c.targets);
      }
      ModeDemand d;
      d.vel_ff_ne_mps = c.targets.vel_ned_mps.head<2>();
      d.vel_ff_down_mps = c.targets.vel_ned_mps.z();
      return d;
    }
    case GuidedPhase::idle:
    case GuidedPhase::position:
      break;
  }
  return hold_targets(c.targets);
}

}  // namespace perch::fc
