// SPDX-License-Identifier: BSD-3-Clause
// Poses of a vehicle and of the camera on it.
//
// world: local NED; body: FRD at the centre of gravity; camera: OpenCV
// (x right, y down, z out of the lens). A mount is the rotation
// body_from_camera (its columns are the camera axes in body coordinates) and
// the lever arm, the optical centre in body coordinates.
#pragma once

#include <Eigen/Geometry>

namespace perch::geometry {

// body_from_camera of a mount.
Eigen::Isometry3d body_from_camera(const Eigen::Matrix3d& rotation_body_from_camera,
                                   const Eigen::Vector3d& lever_arm_body_m);

// world_from_camera = world_from_body * body_from_camera.
Eigen::Isometry3d camera_pose(const Eigen::Isometry3d& world_from_body,
                              const Eigen::Matrix3d& rotation_body_from_camera,
                              const Eigen::Vector3d& lever_arm_body_m);

// world_from_body from a position and ZYX Euler angles (yaw, pitch, roll).
Eigen::Isometry3d body_pose(const Eigen::Vector3d& position_ned_m, double roll_rad,
                            double pitch_rad, double yaw_rad);

// world_from_body from a position and an attitude quaternion (NED from FRD).
Eigen::Isometry3d body_pose(const Eigen::Vector3d& position_ned_m,
                            const Eigen::Quaterniond& q_ned_from_body);

}  // namespace perch::geometry
