// SPDX-License-Identifier: BSD-3-Clause
// Descent-rate schedule and yaw alignment.
//
// Cone: the vehicle descends only while its horizontal offset e (m) from the
// landing point is inside a cone around the vertical through it,
//     e <= PLND_CONE_MIN + h tan(PLND_CONE_DEG),   h = height above the pad (m);
// outside it holds altitude. Inside, the descent speed (m/s, positive down)
// falls linearly from PLND_DESC_SPD at h >= PLND_SLOW_ALT to PLND_FINAL_SPD at
// touchdown:
//     v_d = final + (desc - final) min(1, h / slow_alt).
#pragma once

#include "perch/fw/params.hpp"
#include "perch/fw/vec.hpp"

namespace perch::fw {

struct DescentConfig {
  float cone_tan = 0.364f;
  float cone_min_m = 0.15f;
  float desc_mps = 0.6f;
  float slow_alt_m = 2.0f;
  float final_mps = 0.2f;
};
DescentConfig descent_config(const ParamSet& p);

struct DescentCommand {
  float vel_d_mps = 0.0f;
  bool in_cone = false;
};

// The schedule, from the squared horizontal offset (m^2): the cone test is
// e^2 <= r^2 with r = PLND_CONE_MIN + h tan >= 0, so no square root. Writes
// the caller's storage (vel_d_mps 0 outside the cone).
inline void descent_rate_sq(float horizontal_offset_sq_m2, float height_m, const DescentConfig& cfg,
                            float* vel_d_mps, bool* in_cone) {
  const float h = height_m > 0.0f ? height_m : 0.0f;
  const float radius_m = cfg.cone_min_m + h * cfg.cone_tan;
  const bool inside = horizontal_offset_sq_m2 <= radius_m * radius_m;
  *in_cone = inside;
  if (!inside) {
    *vel_d_mps = 0.0f;
    return;
  }
  const float s = h < cfg.slow_alt_m ? h / cfg.slow_alt_m : 1.0f;  // slow_alt 0: always 1
  *vel_d_mps = cfg.final_mps + (cfg.desc_mps - cfg.final_mps) * s;
}
inline DescentCommand descent_rate_sq(float horizontal_offset_sq_m2, float height_m,
                                      const DescentConfig& cfg) {
  DescentCommand c;
  descent_rate_sq(horizontal_offset_sq_m2, height_m, cfg, &c.vel_d_mps, &c.in_cone);
  return c;
}

inline DescentCommand descent_rate(float horizontal_offset_m, float height_m,
                                   const DescentConfig& cfg) {
  return descent_rate_sq(horizontal_offset_m * horizontal_offset_m, height_m, cfg);
}

// Yaw setpoint aligning the vehicle with the pad: pad x-axis yaw plus
// PLND_YAW_OFS, wrapped to (-pi, pi].
inline float aligned_yaw_rad(float pad_yaw_ned_rad, float offset_rad) {
  return wrap_pi(pad_yaw_ned_rad + offset_rad);
}

}  // namespace perch::fw
