// SPDX-License-Identifier: BSD-3-Clause
// Measurement model: a LANDING_TARGET observation to a relative position of
// the landing point in NED, with its noise.
//
// LANDING_TARGET in MAV_FRAME_BODY_FRD carries the landing point relative to
// the camera, expressed along the body axes: either x/y/z (position_valid=1),
// or angle_x/angle_y and distance. With the default mount (camera x = body y,
// camera y = -body x, camera z = body z, see DESIGN.md), the angles are the
// image-plane offsets, so the line of sight is
//     los_body = normalise(-tan(angle_y), tan(angle_x), 1)
// and p_cam_body = distance * los_body (the convention ArduPilot uses).
//
// The relative position of the landing point in NED, using the attitude at
// capture time R = R(q_body_to_ned(t_capture)) and the camera lever arm c:
//     z_ned = R (c + p_cam_body)
// Noise standard deviation, per horizontal NED axis (isotropic):
//     sigma = max(PLND_NSE_MIN, PLND_NSE_FRAC * d)  (+) PLND_NSE_RATE * d * |omega|
// with d = |p_cam_body| and (+) a sum in quadrature.
#pragma once

#include <cstdint>

#include "perch/fw/vec.hpp"

namespace perch::fw {

// One LANDING_TARGET as the flight controller received it.
struct Observation {
  uint64_t arrival_us = 0;  // FC clock when it arrived
  bool has_capture = false;
  uint64_t capture_us = 0;  // FC clock of the camera frame (LANDING_TARGET.time_usec)
  bool has_position = true;
  Vec3f pos_body_m;          // x/y/z: landing point from the camera, body FRD axes
  float angle_x_rad = 0.0f;  // used when !has_position
  float angle_y_rad = 0.0f;
  float distance_m = 0.0f;
  bool has_orientation = false;
  Quatf q_pad_to_body;  // LANDING_TARGET.q: pad frame -> body FRD
};

struct MeasurementConfig {
  Vec3f cam_pos_body_m;
  float noise_frac = 0.02f;
  float noise_min_m = 0.02f;
  float noise_rate_s = 0.0f;
};

struct Measurement {
  Vec3f pos_rel_ned_m;  // landing point relative to the vehicle's centre of gravity
  float distance_m = 0.0f;
  float variance_m2 = 0.0f;  // per horizontal axis
};

// The landing point relative to the camera in body axes; false when the
// observation's values are not finite or the geometry is impossible
// (distance <= 0, angles at or beyond 90 degrees).
bool observation_pos_body(const Observation& obs, Vec3f* pos_body_m);

Measurement make_measurement(const Vec3f& pos_cam_body_m, const Quatf& q_body_to_ned,
                             float body_rate_radps, const MeasurementConfig& cfg);

// Yaw (rad, NED) of the pad's x axis, from the pad orientation in body axes
// and the vehicle attitude at capture time.
float pad_yaw_ned_rad(const Quatf& q_pad_to_body, const Quatf& q_body_to_ned);

}  // namespace perch::fw
