// SPDX-License-Identifier: BSD-3-Clause
// A pad observation as LANDING_TARGET carries it, whoever measured it (the
// companion's vision pipeline, the HIL's synthetic camera).
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

namespace perch::geometry {

struct PadMeasurement {
  // Capture time of the frame, in the clock of whoever measured it.
  int64_t capture_time_us = 0;
  // The landing point M relative to the camera, in the camera frame and in
  // body axes (the mount's rotation only; the lever arm is the receiver's).
  Eigen::Vector3d landing_point_camera_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d landing_point_body_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_body_from_pad = Eigen::Quaterniond::Identity();
  // Angular extent of the pad's tags along image x and y (pad_view.hpp).
  double size_x_rad = 0.0;
  double size_y_rad = 0.0;
};

}  // namespace perch::geometry
