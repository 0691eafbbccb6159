// SPDX-License-Identifier: BSD-3-Clause
// LANDING_TARGET from a pad measurement (pure; no vision code: the vision
// pipeline's result becomes a geometry::PadMeasurement in
// perch/companion/pad_measurement.hpp, the HIL's synthetic camera makes one
// from the truth).
//
// Fields, for a landing point M seen at p_cam = (x_c, y_c, z_c) in the
// camera frame and p_body = R_body_cam p_cam (body axes, from the camera):
//   frame          MAV_FRAME_BODY_FRD
//   x, y, z        p_body (m), position_valid = 1
//   distance       |(x, y, z)| computed from the transmitted floats, so a
//                  receiver dividing by it gets exactly the unit vector
//   angle_x/_y     atan2(x_c, z_c), atan2(y_c, z_c): offsets along the image
//                  x and y axes (ArduPilot rebuilds the line of sight as
//                  (-tan angle_y, tan angle_x, 1) for a down camera)
//   size_x/_y      angular extent of the pad's tags along image x and y
//   q              body_from_pad (w, x, y, z)
//   type           LANDING_TARGET_TYPE_VISION_FIDUCIAL
//   time_usec      capture time in the flight controller's clock
#pragma once

#include <cstdint>
#include <optional>

#include "perch/geometry/pad_measurement.hpp"
#include "perch/mavlink/messages.hpp"

namespace perch::companion {

struct LandingTargetConfig {
  uint8_t target_num = 0;
};

// nullopt when the FC capture time is negative.
std::optional<mav::LandingTarget> build_landing_target(const geometry::PadMeasurement& m,
                                                       int64_t capture_time_fc_us,
                                                       const LandingTargetConfig& config = {});

}  // namespace perch::companion
