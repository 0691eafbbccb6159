// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/tag_gate.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>

namespace perch::companion {

const char* to_string(GateReason reason) {
  switch (reason) {
    case GateReason::kExact:
      return "exact";
    case GateReason::kPadGeometry:
      return "pad_geometry";
    case GateReason::kTracked:
      return "tracked";
    case GateReason::kGroundSquare:
      return "ground_square";
    case GateReason::kRejected:
      return "rejected";
  }
  return "?";
}

namespace {

double side_px(const TagDetection& d) {
  double s = 0.0;
  for (int k = 0; k < 4; ++k)
    s += 0.25 * cv::norm(d.corners_px[k] - d.corners_px[(k + 1) % 4]);
  return s;
}

// Largest distance between the detected corners and those projected with
// the pose (full camera model).
double corner_error_px(const TagDetection& d, const PadTag& tag, const PadPose& pose,
                       const Calibration& calib) {
  std::vector<cv::Point3d> obj;
  for (const auto& c : tag_corners_pad_m(tag, tag.side_m))
    obj.emplace_back(c.x(), c.y(), 0.0);
  if (!(pose.landing_point_camera_m.z() > 0.0)) return 1e300;
  const std::vector<cv::Point2d> px = project_pad_points(obj, pose, calib);
  double worst = 0.0;
  for (int k = 0; k < 4; ++k)
    worst = std::max(worst, cv::norm(px[k] - d.corners_px[k]));
  return worst;
}

}  // namespace

GatedDetections gate_corrected_tags(const std::vector<TagDetection>& detections,
                                    const PadLayout& pad, const Calibration& calib,
                                    const PoseHints& hints, const PoseConfig& pose_config,
                                    const TagGateConfig& config) {
  GatedDetections out;
  out.reasons.assign(detections.size(), GateReason::kRejected);
  std::vector<TagDetection> exact;
  std::vector<std::size_t> corrected;
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (detections[i].hamming == 0) {
      exact.push_back(detections[i]);
      out.reasons[i] = GateReason::kExact;
    } else if (pad.find(detections[i].id)) {
      corrected.push_back(i);
    }
  }
  if (corrected.empty()) {
    out.accepted = exact;
    return out;
  }

  // 1./2.: a reference pose that owes nothing to the corrected codes.
  std::optional<PadPose> reference;
  GateReason by = GateReason::kPadGeometry;
  if (!exact.empty()) {
    const PoseEstimate e = solve_pad_pose(exact, pad, calib, hints, pose_config);
    if (e.status == PoseStatus::kOk) reference = e.pose;
  }
  if (!reference && hints.previous) {
    reference = hints.previous;
    by = GateReason::kTracked;
  }
  std::vector<bool> pass(detections.size(), false);
  if (reference) {
    for (std::size_t i : corrected) {
      const TagDetection& d = detections[i];
      const double s = side_px(d);
      const double gate = by == GateReason::kPadGeometry
                              ? std::max(config.confirm_px, config.confirm_side_frac * s)
                              : std::max(config.tracked_px, config.tracked_side_frac * s);
      if (corner_error_px(d, *pad.find(d.id), *reference, calib) <= gate) {
        pass[i] = true;
        out.reasons[i] = by;
      }
    }
  } else if (exact.empty() && hints.pad_normal_camera) {
    // 3.: no exact tag and no track: the corrected tags must be squares of
    // the pad lying in the plane the attitude gives, all in one pose.
    std::vector<TagDetection> alone;
    for (std::size_t i : corrected)
      alone.push_back(detections[i]);
    const PoseEstimate e = solve_pad_pose(alone, pad, calib, hints, pose_config);
    if (e.status == PoseStatus::kOk && e.rms_px <= config.lone_max_rms_px) {
      for (std::size_t i : corrected) {
        pass[i] = true;
        out.reasons[i] = GateReason::kGroundSquare;
      }
    }
  }
  for (std::size_t i = 0; i < detections.size(); ++i) {
    if (out.reasons[i] == GateReason::kExact || pass[i]) out.accepted.push_back(detections[i]);
  }
  for (std::size_t i : corrected) {
    if (pass[i]) {
      ++out.corrected_accepted;
    } else {
      ++out.corrected_rejected;
    }
  }
  return out;
}

}  // namespace perch::companion
