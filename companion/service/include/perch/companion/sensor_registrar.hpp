// SPDX-License-Identifier: BSD-3-Clause
// Registration of a landed vehicle's sensor over one hover: per frame, the
// structure pads in view are detected and solved (multi-tag PnP, the same
// solver as the landing pipeline) and combined with the top tag's pose by
// mission::register_sensor; the frames of one register location are then
// averaged into one mission::RegistrationRecord.
//
//   p_S = T_SF T_CF^-1 T_CT p_T     per structure pad F in view
//   p_F = T_CF^-1 T_CT p_T          in the frame of the pad nearest p_S
//   along_m = (p_S - o) . d         along the structure axis
//
// Frames: S is the site frame (NED, metres), F a pad frame (x, y in the
// pad plane, z into it), T the top tag's frame (same convention), C the
// OpenCV camera frame. Pure apart from libapriltag: no clock, no I/O.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perch/companion/calibration.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/expected.hpp"
#include "perch/companion/mission_companion_config.hpp"
#include "perch/companion/pose_solver.hpp"
#include "perch/mission/mission_log.hpp"

namespace perch::companion {

using SensorRegistration = mission::RegistrationRecord;

// One frame's result.
struct FrameRegistration {
  mission::Registration site;  // p_S, pads used, spread between pads
  int nearest_pad = -1;        // index into the structure
  Eigen::Vector3d sensor_pad_m = Eigen::Vector3d::Zero();
};

class SensorRegistrar {
 public:
  static Expected<SensorRegistrar> create(std::vector<StructurePad> structure,
                                          std::optional<StructureAxis> axis,
                                          Eigen::Vector3d sensor_in_top_tag_m,
                                          const DetectorConfig& detector, PoseConfig pose);

  // Starts a hover over `target` at register location `location`.
  void begin(const std::string& location, const std::string& target);
  bool active() const { return active_; }

  // One frame of the hover, with the top tag already solved in it.
  // `pad_normal_camera`: the level-pad hint (pad z in the camera frame).
  std::variant<FrameRegistration, std::string> add_frame(
      const cv::Mat& gray, const Calibration& calib, const Eigen::Isometry3d& camera_from_top_tag,
      const std::optional<Eigen::Vector3d>& pad_normal_camera);

  // Ends the hover: the mean of its frames, or nothing when none registered.
  std::optional<SensorRegistration> end();

  long frames_tried() const { return frames_tried_; }
  long frames_registered() const { return frames_registered_; }

 private:
  SensorRegistrar(std::vector<StructurePad> structure, std::optional<StructureAxis> axis,
                  Eigen::Vector3d sensor_in_top_tag_m, TagDetector detector, PoseConfig pose);

  std::vector<StructurePad> structure_;
  std::optional<StructureAxis> axis_;
  Eigen::Vector3d sensor_in_top_tag_m_;
  TagDetector detector_;
  PoseConfig pose_;

  bool active_ = false;
  std::string location_;
  std::string target_;
  std::vector<FrameRegistration> frames_;
  long frames_tried_ = 0;
  long frames_registered_ = 0;
};

}  // namespace perch::companion
