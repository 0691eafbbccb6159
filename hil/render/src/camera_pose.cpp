// SPDX-License-Identifier: BSD-3-Clause
#include <Eigen/Geometry>

#include "perch/render/renderer.hpp"

namespace perch::render {

Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& world_from_body,
                              const companion::CameraMount& mount) {
  return geometry::camera_pose(world_from_body, mount.rotation_body_from_camera,
                               mount.lever_arm_body_m);
}

CameraMotion camera_motion(const Eigen::Quaterniond& q_ned_body, const Eigen::Vector3d& vel_ned_mps,
                           const Eigen::Vector3d& rate_body_radps,
                           const companion::CameraMount& mount) {
  CameraMotion m;
  m.velocity_world_mps =
      vel_ned_mps + q_ned_body.toRotationMatrix() * rate_body_radps.cross(mount.lever_arm_body_m);
  m.angular_velocity_camera_radps = mount.rotation_body_from_camera.transpose() * rate_body_radps;
  return m;
}

}  // namespace perch::render
