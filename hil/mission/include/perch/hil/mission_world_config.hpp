// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The world a mission flies in (hil/missions/*-world.yaml): the structure
// (a board at its height, e.g. the beam), the pads lying on it, the flight
// conditions (a scenario file: wind,
// camera rate and latency, sensors, airframe) and optional occlusions for
// failure tests.
//
// Frames: every position is in the site frame (local NED, metres, origin at
// the ground under the first vehicle's home, as the mission file's). The
// structure frame S (registration) has its origin at the structure's
// `origin_ned_m` (the beam's first support, on its top surface centreline),
// x along the structure (`yaw_deg` from north), z down.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "perch/companion/expected.hpp"
#include "perch/companion/pad.hpp"
#include "perch/hil/scenario.hpp"

namespace perch::hil {

struct WorldStructure {
  std::string name = "beam";
  Eigen::Vector3d origin_site_ned_m = Eigen::Vector3d::Zero();  // top surface, start
  double yaw_rad = 0.0;                                         // long axis from north
  double length_m = 1.0;
  double width_m = 0.3;

  double top_down_m() const { return origin_site_ned_m.z(); }
  /// site_from_structure: origin and heading as above, z down.
  Eigen::Isometry3d site_from_structure() const;
};

struct WorldPad {
  std::string name;      // the mission location it marks (e.g. L1)
  std::string pad_file;  // resolved path
  companion::PadLayout layout;
  Eigen::Vector3d pos_site_ned_m = Eigen::Vector3d::Zero();  // landing point M, on the surface
  double yaw_rad = 0.0;                                      // pad x axis from north

  Eigen::Isometry3d site_from_pad() const;
};

/// A pad hidden from a camera less than `below_height_m` above it (e.g. a
/// shadow or glare that blinds the last part of the descent).
struct Occlusion {
  std::string pad;
  double below_height_m = 0.0;
};

/// Overrides of the conditions' navigation-solution errors (sim::NavConfig):
/// the slow position biases of a GPS-grade solution (1 m horizontal, 0.3 m
/// vertical, 1-sigma) or of a better one (RTK, indoor positioning).
struct NavOverride {
  std::optional<double> pos_h_sigma_m, pos_v_sigma_m;
};

/// How far each companion's camera calibration is from the camera that
/// renders its frames (an imperfect calibration): per vehicle and run, the
/// focal lengths scale by 1 + N(0, focal_sigma_pct %) and the principal
/// point moves by N(0, centre_sigma_px) on each axis. 0: the companion has
/// the renderer's own calibration.
struct CameraError {
  double focal_sigma_pct = 0.0;
  double centre_sigma_px = 0.0;
  bool any() const { return focal_sigma_pct > 0.0 || centre_sigma_px > 0.0; }
};

struct WorldConfig {
  std::string name;
  std::string file;
  std::string conditions_file;
  Scenario conditions;  // wind, camera, sensors, vehicle kind
  WorldStructure structure;
  std::vector<WorldPad> pads;
  std::vector<Occlusion> occlusions;
  NavOverride navigation;
  CameraError camera_error;

  const WorldPad* find_pad(const std::string& name) const;
};

/// Every problem at once, one `file:line: key: problem` per line.
companion::Expected<WorldConfig> load_world_file(const std::string& path);
companion::Expected<WorldConfig> parse_world(const std::string& yaml_text, const std::string& file,
                                             const std::string& base_dir);

}  // namespace perch::hil
