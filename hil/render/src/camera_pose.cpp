// SPDX-License-Identifier: BSD-3-Clause
#include <Eigen/Geometry>

#include "perch/render/renderer.hpp"

namespace perch::render {

Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& world_from_body,
                              const companion::CameraMount& mount) {
  return geometry::camera_pose(world_from_body, mount.rotation_body_from_camera,
                               mount.lever_arm_body_m);
}

}  // namespace perch::render
