// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pipeline.hpp"

#include <cmath>
#include <set>

#include <opencv2/calib3d.hpp>

namespace perch::companion {

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kNoPadTags:
      return "no_pad_tags";
    case FrameStatus::kSolverFailed:
      return "solver_failed";
    case FrameStatus::kRmsTooHigh:
      return "rms_too_high";
    case FrameStatus::kAmbiguous:
      return "ambiguous";
    case FrameStatus::kBadFrame:
      return "bad_frame";
  }
  return "?";
}

Expected<Pipeline> Pipeline::create(Calibration calib, PadLayout pad, CameraMount mount,
                                    PipelineConfig config, MicrosClock clock) {
  if (pad.family.name != config.detector.family) {
    config.detector.family = pad.family.name;  // the pad decides the family
  }
  std::set<int> ids;
  for (const auto& t : pad.tags)
    ids.insert(t.id);
  auto detector = TagDetector::create(config.detector, ids);
  if (!detector) return make_error(detector.error());
  return Pipeline(std::move(calib), std::move(pad), std::move(mount), std::move(config),
                  std::move(clock), std::move(detector.value()));
}

Pipeline::Pipeline(Calibration calib, PadLayout pad, CameraMount mount, PipelineConfig config,
                   MicrosClock clock, TagDetector detector)
    : calib_(std::move(calib)),
      pad_(std::move(pad)),
      mount_(std::move(mount)),
      config_(std::move(config)),
      clock_(std::move(clock)),
      detector_(std::move(detector)),
      tracker_(config_.tracker) {}

void Pipeline::reset() {
  tracker_.reset();
  previous_.reset();
}

void Pipeline::track(const PadPose& pose, const cv::Size& frame) {
  // Project every tag's outer square; the region is their hull's box, the
  // decimation follows the largest tag wholly inside the frame.
  std::vector<cv::Point3d> obj;
  for (const auto& t : pad_.tags) {
    for (const auto& c : tag_corners_pad_m(t, pad_.outer_side_m(t)))
      obj.emplace_back(c.x(), c.y(), 0.0);
  }
  const std::vector<cv::Point2d> px = project_pad_points(obj, pose, calib_);
  std::vector<cv::Point2d> inside_outline;
  double largest = 0.0;
  const cv::Rect2d whole(0, 0, frame.width, frame.height);
  for (std::size_t t = 0; t < pad_.tags.size(); ++t) {
    bool all_in = true;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d& p = px[t * 4 + k];
      all_in = all_in && whole.contains(p);
      inside_outline.push_back(p);
    }
    if (all_in) {
      const double side =
          0.5 * (cv::norm(px[t * 4] - px[t * 4 + 1]) + cv::norm(px[t * 4 + 1] - px[t * 4 + 2])) *
          pad_.family.width_at_border / pad_.family.total_width;
      largest = std::max(largest, side);
    }
  }
  tracker_.found(inside_outline, largest, frame);
}

FrameResult Pipeline::process(const cv::Mat& gray, int64_t capture_time_us,
                              const std::optional<Eigen::Quaterniond>& attitude_world_from_body) {
  FrameResult result;
  result.capture_time_us = capture_time_us;
  ++counters_.frames;
  if (gray.type() != CV_8UC1 || gray.cols != calib_.width_px || gray.rows != calib_.height_px) {
    result.status = FrameStatus::kBadFrame;
    ++counters_.bad_frames;
    return result;
  }
  const cv::Size size(gray.cols, gray.rows);

  const int64_t t0 = now();
  // A tracked region first; when it holds no pad tag, search the whole
  // frame in this same frame rather than drop it: decimated first (cheap,
  // finds near pads), then at full resolution within the tracker's search
  // budget (region_tracker.hpp).
  result.plan = tracker_.plan(size);
  for (;;) {
    ++result.detection_passes;
    if (!result.plan.tracking) ++counters_.searches;
    if (result.plan.kind == PassKind::kSearchFull) ++counters_.full_searches;
    if (result.plan.kind == PassKind::kSearchTile) ++counters_.tile_searches;
    result.detections = detector_.detect(gray, result.plan.roi, result.plan.decimate);
    if (!result.detections.empty()) break;
    const auto next = tracker_.fallback(result.plan, size);
    if (!next) break;
    result.plan = *next;
  }
  const int64_t t1 = now();

  PoseHints hints;
  hints.previous = previous_;
  const Eigen::Matrix3d body_from_camera = mount_.rotation_body_from_camera;
  if (attitude_world_from_body) {
    // Level pad: its z is world down; in the camera frame
    // n = R_cam_body R_body_world e_z.
    hints.pad_normal_camera =
        body_from_camera.transpose() *
        (attitude_world_from_body->toRotationMatrix().transpose() * Eigen::Vector3d::UnitZ());
  }
  if (!result.detections.empty()) {
    GatedDetections gated =
        gate_corrected_tags(result.detections, pad_, calib_, hints, config_.pose, config_.gate);
    result.detections = std::move(gated.accepted);
    result.corrected_rejected = gated.corrected_rejected;
    counters_.corrected_accepted += gated.corrected_accepted;
    counters_.corrected_rejected += gated.corrected_rejected;
  }
  result.estimate = solve_pad_pose(result.detections, pad_, calib_, hints, config_.pose);
  const int64_t t2 = now();
  result.times = {t1 - t0, t2 - t1};

  switch (result.estimate.status) {
    case PoseStatus::kOk:
      result.status = FrameStatus::kOk;
      break;
    case PoseStatus::kNoPadTags:
      result.status = FrameStatus::kNoPadTags;
      break;
    case PoseStatus::kSolverFailed:
      result.status = FrameStatus::kSolverFailed;
      break;
    case PoseStatus::kRmsTooHigh:
      result.status = FrameStatus::kRmsTooHigh;
      break;
    case PoseStatus::kAmbiguous:
      result.status = FrameStatus::kAmbiguous;
      break;
  }
  const bool ambiguous = result.status == FrameStatus::kAmbiguous;
  if (!result.ok() && !ambiguous) {
    if (result.status == FrameStatus::kNoPadTags) ++counters_.no_pad_tags;
    if (result.status == FrameStatus::kSolverFailed) ++counters_.solver_failed;
    if (result.status == FrameStatus::kRmsTooHigh) ++counters_.rms_too_high;
    tracker_.missed();
    previous_.reset();
    return result;
  }
  const PadPose& pose = result.estimate.pose;
  result.landing_point_camera_m = pose.landing_point_camera_m;
  result.landing_point_body_m = body_from_camera * pose.landing_point_camera_m;
  const Eigen::Matrix3d body_from_pad = body_from_camera * pose.rotation_camera_from_pad;
  result.pad_in_body = Eigen::Quaterniond(body_from_pad).normalized();
  result.pad_yaw_body_rad = std::atan2(body_from_pad(1, 0), body_from_pad(0, 0));
  track(pose, size);
  if (ambiguous) {
    // The pad is there and the landing point is good on either branch
    // (filled in for the log), but the orientation is a coin toss: not ok,
    // and no seed for the next frame.
    ++counters_.ambiguous;
    previous_.reset();
    return result;
  }
  ++counters_.ok;
  previous_ = pose;
  return result;
}

}  // namespace perch::companion
