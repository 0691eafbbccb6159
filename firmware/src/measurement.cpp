// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fw/measurement.hpp"

#include <cmath>

namespace perch::fw {

bool observation_pos_body(const Observation& obs, Vec3f* pos_body_m) {
  if (obs.has_position) {
    if (!is_finite(obs.pos_body_m) || norm(obs.pos_body_m) <= 0.0f) return false;
    *pos_body_m = obs.pos_body_m;
    return true;
  }
  if (!is_finite(obs.angle_x_rad) || !is_finite(obs.angle_y_rad) || !is_finite(obs.distance_m)) {
    return false;
  }
  constexpr float kMaxAngle = 1.5f;  // rad; tan() explodes towards pi/2
  if (obs.distance_m <= 0.0f || std::fabs(obs.angle_x_rad) > kMaxAngle ||
      std::fabs(obs.angle_y_rad) > kMaxAngle) {
    return false;
  }
  const Vec3f los{-std::tan(obs.angle_y_rad), std::tan(obs.angle_x_rad), 1.0f};
  *pos_body_m = (obs.distance_m / norm(los)) * los;
  return true;
}

Measurement make_measurement(const Vec3f& pos_cam_body_m, const Quatf& q_body_to_ned,
                             float body_rate_radps, const MeasurementConfig& cfg) {
  Measurement m;
  m.distance_m = norm(pos_cam_body_m);
  m.pos_rel_ned_m = rotate(q_body_to_ned, cfg.cam_pos_body_m + pos_cam_body_m);
  float sigma = cfg.noise_frac * m.distance_m;
  if (sigma < cfg.noise_min_m) sigma = cfg.noise_min_m;
  const float jitter = cfg.noise_rate_s * m.distance_m * body_rate_radps;
  m.variance_m2 = sigma * sigma + jitter * jitter;
  return m;
}

float pad_yaw_ned_rad(const Quatf& q_pad_to_body, const Quatf& q_body_to_ned) {
  const Vec3f x_ned = rotate(multiply(q_body_to_ned, q_pad_to_body), Vec3f{1.0f, 0.0f, 0.0f});
  return std::atan2(x_ned.y, x_ned.x);
}

}  // namespace perch::fw
