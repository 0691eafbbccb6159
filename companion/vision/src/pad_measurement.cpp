// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pad_measurement.hpp"

#include "perch/companion/camera_geometry.hpp"

namespace perch::companion {

std::optional<geometry::PadMeasurement> pad_measurement(const FrameResult& result,
                                                        const PadLayout& pad) {
  if (!result.ok()) return std::nullopt;
  geometry::PadMeasurement m;
  m.capture_time_us = result.capture_time_us;
  m.landing_point_camera_m = result.landing_point_camera_m;
  m.landing_point_body_m = result.landing_point_body_m;
  m.q_body_from_pad = result.pad_in_body;
  Eigen::Isometry3d camera_from_pad = Eigen::Isometry3d::Identity();
  camera_from_pad.linear() = result.estimate.pose.rotation_camera_from_pad;
  camera_from_pad.translation() = result.estimate.pose.landing_point_camera_m;
  const geometry::AngularExtent e = geometry::angular_extent(camera_from_pad, tag_outlines(pad));
  m.size_x_rad = e.x_rad;
  m.size_y_rad = e.y_rad;
  return m;
}

}  // namespace perch::companion
