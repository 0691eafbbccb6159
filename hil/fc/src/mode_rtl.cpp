// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/flight_modes.hpp"

#include <cmath>

namespace perch::fc {

std::string_view to_string(RtlPhase p) {
  switch (p) {
    case RtlPhase::climb:
      return "climb";
    case RtlPhase::ret:
      return "return";
    case RtlPhase::loiter:
      return "loiter";
    case RtlPhase::land:
      return "land";
  }
  return "?";
}

ModeDemand RtlMode::run(ModeContext& c) {
  const Eigen::Vector3d& p = c.in.pos_ned_m;
  const Eigen::Vector2d home_ne = c.home_ned_m.head<2>();
  switch (phase_) {
    case RtlPhase::climb: {
      // The entry set the target altitude (RTL_ALT above home, or higher).
      const ModeDemand d = hold_targets(c.targets);
      if (std::abs(p.z() - c.targets.pos_ned_m.z()) < 0.3) phase_ = RtlPhase::ret;
      return d;
    }
    case RtlPhase::ret: {
      c.targets.pos_ned_m.head<2>() = home_ne;
      const ModeDemand d = hold_targets(c.targets);
      if ((p.head<2>() - home_ne).norm() < 0.5 && c.in.vel_ned_mps.norm() < 0.5) {
        phase_ = RtlPhase::loiter;
        loiter_s_ = 0;
      }
      return d;
    }
    case RtlPhase::loiter: {
      const ModeDemand d = hold_targets(c.targets);
      loiter_s_ += c.dt_s;
      if (loiter_s_ >= c.params.rtl_loit_time_s) phase_ = RtlPhase::land;
      return d;
    }
    case RtlPhase::land:
      break;
  }
  return landing_demand(c, home_ne);
}

}  // namespace perch::fc
