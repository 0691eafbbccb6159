// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/flight_modes.hpp"

#include <cmath>

namespace perch::fc {

void ModeTargets::hold(const FcInput& in) {
  const Eigen::Quaterniond& q = in.q_ned_body;
  pos_ned_m = in.pos_ned_m;
  vel_ned_mps.setZero();
  yaw_rad =
      std::atan2(2 * (q.w() * q.z() + q.x() * q.y()), 1 - 2 * (q.y() * q.y() + q.z() * q.z()));
}

ModeDemand hold_targets(const ModeTargets& t) {
  ModeDemand d;
  d.pos_ne_m = t.pos_ned_m.head<2>();
  d.pos_down_m = t.pos_ned_m.z();
  return d;
}

ModeDemand landing_demand(ModeContext& c, const Eigen::Vector2d& hold_ne_m) {
  ModeDemand d;
  if (c.land_setpoint) {
    const LandSetpoint& sp = *c.land_setpoint;
    d.pos_ne_m = sp.pos_ne_m;
    d.vel_ff_ne_mps = sp.vel_ne_mps;
    d.accel_ff_ne_mps2 = sp.accel_ne_mps2;
    if (sp.yaw_rad) c.targets.yaw_rad = wrap_pi(*sp.yaw_rad);
    d.vel_ff_down_mps = sp.descent_mps ? *sp.descent_mps : c.land_descent_mps;
    d.precland_active = true;
  } else {
    d.pos_ne_m = hold_ne_m;
    d.vel_ff_down_mps = c.land_descent_mps;
  }
  return d;
}

ModeDemand StabilizeMode::run(ModeContext&) {
  ModeDemand d;
  d.manual = true;
  return d;
}

ModeDemand LoiterMode::run(ModeContext& c) {
  return hold_targets(c.targets);
}

ModeDemand LandMode::run(ModeContext& c) {
  return landing_demand(c, c.targets.pos_ned_m.head<2>());
}

}  // namespace perch::fc
