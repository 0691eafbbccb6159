// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/registration.hpp"

#include <algorithm>
#include <cmath>

namespace perch::mission {

namespace {

bool finite(const Eigen::Isometry3d& t) {
  return t.matrix().allFinite();
}

}  // namespace

std::variant<Registration, std::string> register_sensor(
    const std::vector<StructureReference>& references, const Eigen::Isometry3d& camera_from_top_tag,
    const Eigen::Vector3d& sensor_in_top_tag_m) {
  if (references.empty()) return std::string("no structure reference in view");
  if (!finite(camera_from_top_tag) || !sensor_in_top_tag_m.allFinite()) {
    return std::string("top-tag pose or sensor offset not finite");
  }
  const Eigen::Vector3d sensor_camera = camera_from_top_tag * sensor_in_top_tag_m;
  std::vector<Eigen::Vector3d> estimates;
  estimates.reserve(references.size());
  for (const StructureReference& r : references) {
    if (!finite(r.camera_from_ref) || !finite(r.structure_from_ref)) continue;
    const Eigen::Isometry3d structure_from_camera =
        r.structure_from_ref * r.camera_from_ref.inverse(Eigen::Isometry);
    estimates.push_back(structure_from_camera * sensor_camera);
  }
  if (estimates.empty()) return std::string("no finite structure reference");
  Registration out;
  for (const Eigen::Vector3d& e : estimates)
    out.sensor_structure_m += e;
  out.sensor_structure_m /= static_cast<double>(estimates.size());
  for (const Eigen::Vector3d& e : estimates) {
    out.spread_m = std::max(out.spread_m, (e - out.sensor_structure_m).norm());
  }
  out.references_used = static_cast<int>(estimates.size());
  return out;
}

Eigen::Isometry3d pad_from_tag(const Eigen::Vector2d& centre_pad_m, double yaw_rad) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(centre_pad_m.x(), centre_pad_m.y(), 0.0);
  return t;
}

}  // namespace perch::mission
