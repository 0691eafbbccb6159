// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/camera_geometry.hpp"

#include "perch/geometry/camera_pose.hpp"

namespace perch::companion {

geometry::CameraIntrinsics intrinsics_of(const Calibration& calib) {
  geometry::CameraIntrinsics k;
  k.width_px = calib.width_px;
  k.height_px = calib.height_px;
  k.fx_px = calib.fx_px;
  k.fy_px = calib.fy_px;
  k.cx_px = calib.cx_px;
  k.cy_px = calib.cy_px;
  k.distortion = geometry::distortion_of(calib.distortion);
  return k;
}

Eigen::Isometry3d body_from_camera(const CameraMount& mount) {
  return geometry::body_from_camera(mount.rotation_body_from_camera, mount.lever_arm_body_m);
}

std::vector<geometry::TagOutline> tag_outlines(const PadLayout& pad) {
  std::vector<geometry::TagOutline> out;
  out.reserve(pad.tags.size());
  for (const PadTag& tag : pad.tags) {
    geometry::TagOutline o;
    o.id = tag.id;
    o.black_corners_pad_m = tag_corners_pad_m(tag, tag.side_m);
    o.outer_corners_pad_m = tag_corners_pad_m(tag, pad.outer_side_m(tag));
    out.push_back(o);
  }
  return out;
}

}  // namespace perch::companion
