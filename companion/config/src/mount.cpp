// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/mount.hpp"

#include <array>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <Eigen/LU>

#include "perch/util/yaml_reader.hpp"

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
  util::YamlReader r(source);
  const auto loaded = r.load_text(yaml_text);
  if (!loaded) return make_error(r.message());
  const YAML::Node& root = *loaded;
  r.check_keys(root, "", {"rotation_body_from_camera", "lever_arm_body_m", "landed_height_m"});
  CameraMount m;
  m.source = source;
  std::array<double, 9> rot{};
  if (r.vector(root, "", "rotation_body_from_camera", rot, true, util::within(-1.0001, 1.0001))) {
    for (int i = 0; i < 9; ++i)
      m.rotation_body_from_camera(i / 3, i % 3) = rot[static_cast<std::size_t>(i)];
    const double ortho = (m.rotation_body_from_camera * m.rotation_body_from_camera.transpose() -
                          Eigen::Matrix3d::Identity())
                             .norm();
    if (!(ortho < 1e-6) || !(std::abs(m.rotation_body_from_camera.determinant() - 1.0) < 1e-6)) {
      r.error(root["rotation_body_from_camera"], "rotation_body_from_camera",
              "not a rotation (orthonormal, det +1), row major 3x3");
    }
  }
  // A camera more than 5 m from the CG is not on a multirotor.
  std::array<double, 3> lever{};
  if (r.vector(root, "", "lever_arm_body_m", lever, true, util::within(-5.0, 5.0, "m")))
    m.lever_arm_body_m = {lever[0], lever[1], lever[2]};
  r.real(root, "", "landed_height_m", m.landed_height_m, true, util::above(0.0, 5.0, "m"));
  if (!r.ok()) return make_error(r.message());
  return m;
}

Expected<CameraMount> load_mount(const std::string& path) {
  auto text = util::read_text_file(path, util::kMaxYamlBytes);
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
