// SPDX-License-Identifier: BSD-3-Clause
// Camera mount: how the camera sits on the vehicle.
//
// Frames: body FRD at the centre of gravity; camera OpenCV (x right, y down,
// z out of the lens). `rotation_body_from_camera` maps camera-frame vectors to
// body axes (its columns are the camera axes in body coordinates);
// `lever_arm_body_m` is the camera's optical centre in body coordinates.
// The default looks straight down with the image top toward the nose:
//   camera x = body y, camera y = -body x, camera z = body z.
// `landed_height_m` is the height of the optical centre above the pad when
// the vehicle stands on it (sets where the smallest tag must be seen).
#pragma once

#include <string>

#include <Eigen/Core>

#include "perch/companion/expected.hpp"

namespace perch::companion {

struct CameraMount {
  Eigen::Matrix3d rotation_body_from_camera;
  Eigen::Vector3d lever_arm_body_m = Eigen::Vector3d::Zero();
  double landed_height_m = 0.0;
  std::string source;
};

CameraMount default_mount();
Expected<CameraMount> load_mount(const std::string& path);
Expected<CameraMount> parse_mount(const std::string& yaml_text, const std::string& source);
std::string default_mount_path();
// The mount as YAML that parse_mount reads back to the last bit; `comment`,
// when not empty, becomes a leading "# " line.
std::string format_mount(const CameraMount& m, const std::string& comment = "");

}  // namespace perch::companion
