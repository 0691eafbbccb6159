// SPDX-License-Identifier: BSD-3-Clause
// The companion's per-frame vision core: frame in, pad observation out.
//
// Pure: no clock reads, no threads, no I/O. The capture time comes with the
// frame; stage timings use an injected clock (none: timings are zero), so
// the HIL lockstep drives exactly this code with simulated time.
//
// Frames: the result gives the landing point M relative to the camera in the
// camera frame and in body axes (rotation of the mount only: the lever arm is
// the consumer's business, as LANDING_TARGET carries camera-relative
// positions), the pad orientation in body axes, and the pad's yaw relative
// to the body: atan2 of the pad x axis in body axes (0 when the nose points
// along pad +x).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "perch/companion/calibration.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"
#include "perch/companion/pose_solver.hpp"
#include "perch/companion/region_tracker.hpp"
#include "perch/companion/tag_gate.hpp"

namespace perch::companion {

struct PipelineConfig {
  DetectorConfig detector;
  TrackerConfig tracker;
  PoseConfig pose;
  TagGateConfig gate;  // bit-corrected detections (tag_gate.hpp)
};

// Monotonic microseconds, for stage timings only.
using MicrosClock = std::function<int64_t()>;

struct StageTimes {
  int64_t detect_us = 0;
  int64_t pose_us = 0;
};

enum class FrameStatus { kOk, kNoPadTags, kSolverFailed, kRmsTooHigh, kAmbiguous, kBadFrame };
const char* to_string(FrameStatus status);

struct FrameResult {
  FrameStatus status = FrameStatus::kNoPadTags;
  bool ok() const { return status == FrameStatus::kOk; }
  int64_t capture_time_us = 0;
  PoseEstimate estimate;  // pose in the camera frame, RMS, tags, seed
  Eigen::Vector3d landing_point_camera_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d landing_point_body_m = Eigen::Vector3d::Zero();   // body axes, from camera
  Eigen::Quaterniond pad_in_body = Eigen::Quaterniond::Identity();  // body_from_pad
  double pad_yaw_body_rad = 0.0;
  std::vector<TagDetection> detections;  // pad detections the pose used (gate passed)
  int corrected_rejected = 0;            // bit-corrected detections the gate dropped
  DetectionPlan plan;                    // region and decimation of the last pass
  int detection_passes = 0;
  StageTimes times;
};

struct PipelineCounters {
  long frames = 0;
  long ok = 0;
  long no_pad_tags = 0;
  long solver_failed = 0;
  long rms_too_high = 0;
  long ambiguous = 0;
  long bad_frames = 0;
  long searches = 0;            // whole-frame or tile passes
  long full_searches = 0;       // of which whole frame at full resolution
  long tile_searches = 0;       // of which one full-resolution tile
  long corrected_accepted = 0;  // bit-corrected detections confirmed (tag_gate.hpp)
  long corrected_rejected = 0;  // and dropped
};

class Pipeline {
 public:
  static Expected<Pipeline> create(Calibration calib, PadLayout pad, CameraMount mount,
                                   PipelineConfig config, MicrosClock clock = nullptr);

  // attitude_world_from_body: vehicle attitude at capture time (NED from
  // FRD) when known; it disambiguates the planar pose (a level pad's z is
  // down).
  FrameResult process(const cv::Mat& gray, int64_t capture_time_us,
                      const std::optional<Eigen::Quaterniond>& attitude_world_from_body);

  void reset();
  const PipelineCounters& counters() const { return counters_; }
  const Calibration& calibration() const { return calib_; }
  const PadLayout& pad() const { return pad_; }
  const CameraMount& mount() const { return mount_; }
  const TagDetector& detector() const { return detector_; }

 private:
  Pipeline(Calibration calib, PadLayout pad, CameraMount mount, PipelineConfig config,
           MicrosClock clock, TagDetector detector);
  int64_t now() const { return clock_ ? clock_() : 0; }
  void track(const PadPose& pose, const cv::Size& frame);

  Calibration calib_;
  PadLayout pad_;
  CameraMount mount_;
  PipelineConfig config_;
  MicrosClock clock_;
  TagDetector detector_;
  RegionTracker tracker_;
  std::optional<PadPose> previous_;
  PipelineCounters counters_;
};

}  // namespace perch::companion
