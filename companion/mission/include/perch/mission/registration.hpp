// SPDX-License-Identifier: BSD-3-Clause
// Position registration: where a landed UAV's sensor sits on the structure,
// from one camera frame of a UAV flying over it.
//
// The camera sees, in the same frame, the landed UAV's top tag T and at least
// one structure reference F (a structure tag, or a whole pad solved by
// multi-tag PnP) whose pose in the structure frame S is known. With
// camera_from_x the pose of frame x in the camera frame C (x_C = T_Cx x_x):
//
//   T_SC = T_SF * T_CF^-1                    (camera in the structure frame)
//   p_S  = T_SC * T_CT * p_T                 (sensor, p_T = offset in the top-tag frame)
//
// Each reference gives one estimate; they are averaged with equal weights and
// their largest distance from the mean is reported as `spread_m` (a
// consistency check: a large spread means a bad tag pose, not noise).
//
// Frames: tag frames follow the pad convention (DESIGN.md): origin at the tag
// centre, x and y in the tag plane, z into the surface; the structure frame is
// whatever the references are given in (site NED, or one pad's frame).
// Metres. The camera frame is OpenCV's (x right, y down, z out of the lens);
// only consistency matters, the camera pose cancels out.
#pragma once

#include <Eigen/Geometry>

#include <string>
#include <variant>
#include <vector>

namespace perch::mission {

struct StructureReference {
  Eigen::Isometry3d camera_from_ref = Eigen::Isometry3d::Identity();  // measured now
  Eigen::Isometry3d structure_from_ref =
      Eigen::Isometry3d::Identity();  // known (survey / pad file)
};

struct Registration {
  Eigen::Vector3d sensor_structure_m = Eigen::Vector3d::Zero();
  int references_used = 0;
  double spread_m = 0.0;
};

// The registration, or why there is none.
std::variant<Registration, std::string> register_sensor(
    const std::vector<StructureReference>& references, const Eigen::Isometry3d& camera_from_top_tag,
    const Eigen::Vector3d& sensor_in_top_tag_m);

// Pose of a tag in its pad's frame from the pad file's centre and yaw (the
// tag frame is the pad frame rotated by yaw about z and moved to the centre).
Eigen::Isometry3d pad_from_tag(const Eigen::Vector2d& centre_pad_m, double yaw_rad);

}  // namespace perch::mission
