// SPDX-License-Identifier: BSD-3-Clause
// The companion's configuration files as perch::geometry values: the
// calibration as intrinsics, the mount as body_from_camera, the pad as tag
// outlines (black and outer squares, pad frame).
#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/geometry/camera_model.hpp"
#include "perch/geometry/pad_view.hpp"

namespace perch::companion {

geometry::CameraIntrinsics intrinsics_of(const Calibration& calib);
Eigen::Isometry3d body_from_camera(const CameraMount& mount);
std::vector<geometry::TagOutline> tag_outlines(const PadLayout& pad);

}  // namespace perch::companion
