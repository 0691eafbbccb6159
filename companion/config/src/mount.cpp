#include "perch/companion/mount.hpp"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/LU>

#include "yaml_util.hpp"

namespace perch::companion {

CameraMount default_mount() {
  CameraMount m;
  m.rotation_body_from_camera << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  m.lever_arm_body_m = {0.06, 0.0, 0.05};
  m.landed_height_m = 0.10;
  m.source = "default";
  return m;
}

Expected<CameraMount> parse_mount(const std::string& yaml_text, const std::string& source) {
  auto loaded = yaml::load_map(yaml_text, source);
  if (!loaded) return make_error(loaded.error());
  YAML::Node root = *loaded;
  CameraMount m;
  m.source = source;
  auto rot = yaml::get_doubles(root, "rotation_body_from_camera", source);
  if (!rot) return make_error(rot.error());
  if (rot->size() != 9) {
    return make_error(yaml::where(source, root["rotation_body_from_camera"]) +
                      ": rotation_body_from_camera must have 9 values (3x3, row major)");
  }
  for (int i = 0; i < 9; ++i)
    m.rotation_body_from_camera(i / 3, i % 3) = (*rot)[i];
  const double ortho = (m.rotation_body_from_camera * m.rotation_body_from_camera.transpose() -
                        Eigen::Matrix3d::Identity())
                           .norm();
  if (!(ortho < 1e-6) || !(std::abs(m.rotation_body_from_camera.determinant() - 1.0) < 1e-6)) {
    return make_error(yaml::where(source, root["rotation_body_from_camera"]) +
                      ": rotation_body_from_camera is not a rotation (orthonormal, det +1)");
  }
  auto lever = yaml::get_doubles(root, "lever_arm_body_m", source);
  if (!lever) return make_error(lever.error());
  if (lever->size() != 3) {
    return make_error(yaml::where(source, root["lever_arm_body_m"]) +
                      ": lever_arm_body_m must be [x, y, z]");
  }
  m.lever_arm_body_m = {(*lever)[0], (*lever)[1], (*lever)[2]};
  auto landed = yaml::get_double(root, "landed_height_m", source);
  if (!landed) return make_error(landed.error());
  if (!(*landed > 0.0)) {
    return make_error(yaml::where(source, root["landed_height_m"]) +
                      ": landed_height_m must be positive");
  }
  m.landed_height_m = *landed;
  return m;
}

Expected<CameraMount> load_mount(const std::string& path) {
  auto text = yaml::read_file(path);
  if (!text) return make_error(text.error());
  return parse_mount(*text, path);
}

std::string format_mount(const CameraMount& m, const std::string& comment) {
  std::ostringstream f;
  f << std::setprecision(std::numeric_limits<double>::max_digits10);
  if (!comment.empty()) f << "# " << comment << "\n";
  const Eigen::Matrix3d& r = m.rotation_body_from_camera;
  f << "rotation_body_from_camera: [";
  for (int i = 0; i < 9; ++i)
    f << (i ? ", " : "") << r(i / 3, i % 3);
  const Eigen::Vector3d& l = m.lever_arm_body_m;
  f << "]\nlever_arm_body_m: [" << l.x() << ", " << l.y() << ", " << l.z() << "]\n"
    << "landed_height_m: " << m.landed_height_m << "\n";
  return f.str();
}

std::string default_mount_path() {
  return std::string(PERCH_COMPANION_DATA_DIR) + "/mount_default.yaml";
}

}  // namespace perch::companion
