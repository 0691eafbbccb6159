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

}  // namespace perch::fw
