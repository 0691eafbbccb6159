// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/pid.hpp"

namespace perch::fw {

PidConfig pid_config(const ParamSet& p) {
  PidConfig c;
  c.kp = p.get(ParamId::kPidP);
  c.ki = p.get(ParamId::kPidI);
  c.kd = p.get(ParamId::kPidD);
  c.i_max_mps = p.get(ParamId::kPidIMax);
  c.i_zone_m = p.get(ParamId::kPidIZone);
  c.d_cutoff_hz = p.get(ParamId::kPidDHz);
  c.out_max_mps = p.get(ParamId::kVelMax);
  c.accel_max_mps2 = p.get(ParamId::kAccMax);
  return c;
}

Vec2f scale_to_norm(Vec2f v, float n2, float limit) {
  return (limit / std::sqrt(n2)) * v;
}

}  // namespace perch::fw
