// SPDX-License-Identifier: BSD-3-Clause
#include "perch/geometry/camera_pose.hpp"

namespace perch::geometry {

Eigen::Isometry3d body_from_camera(const Eigen::Matrix3d& rotation_body_from_camera,
                                   const Eigen::Vector3d& lever_arm_body_m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation_body_from_camera;
  t.translation() = lever_arm_body_m;
  return t;
}

Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& world_from_body,
                              const Eigen::Matrix3d& rotation_body_from_camera,
                              const Eigen::Vector3d& lever_arm_body_m) {
  return world_from_body * body_from_camera(rotation_body_from_camera, lever_arm_body_m);
}

Eigen::Isometry3d body_pose(const Eigen::Vector3d& position_ned_m, double roll_rad,
                            double pitch_rad, double yaw_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = position_ned_m;
  return t;
}

Eigen::Isometry3d body_pose(const Eigen::Vector3d& position_ned_m,
                            const Eigen::Quaterniond& q_ned_from_body) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q_ned_from_body.toRotationMatrix();
  t.translation() = position_ned_m;
  return t;
}

}  // namespace perch::geometry
