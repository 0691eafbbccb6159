// SPDX-License-Identifier: BSD-3-Clause
// Pad pose from the detected tags of one pad: one PnP over all their
// corners and centres.
//
// Model. For pad point P (pad frame, z = 0) the camera sees
//   p = distort(pi(R P + t)),  pi(X) = (X/Z, Y/Z)
// with R = rotation_camera_from_pad and t = landing_point_camera_m (the pad
// origin M in the camera frame). Image points are undistorted once; the
// solve minimises the normalised reprojection error (Levenberg-Marquardt
// with the analytic Jacobian, pose_solver.cpp) from several seeds:
//   * both IPPE solutions for all points (planar homography decomposition),
//   * both IPPE_SQUARE solutions of every detected tag,
//   * the previous frame's pose, when given.
// A plane seen from afar has two poses with almost the same error (mirror
// tilts about the line of sight). Refined, the seeds fall into one or two
// minima ("branches"). The branch is decided, in this order:
//   1. by the attitude hint: among candidates within `ambiguity_rms_px` of
//      the best RMS, the one whose pad normal is closest to the expected
//      normal (a level pad's z is gravity);
//   2. by the reprojection: when the seeds fall into two minima, the other
//      branch's total squared error over all points exceeds the best one's
//      by more than (ambiguity_sigmas * sigma)^2; when they all fall into
//      one, its pad normal's standard deviation sigma_n (from the
//      Gauss-Newton covariance for corner noise sigma) satisfies
//      ambiguity_sigmas * sigma_n <= max(theta, flip_tolerance_rad), theta
//      being the angle between the normal and the line of sight (the mirror
//      pose is 2 theta away). Several tags spread over the pad decide; a
//      lone far tag, whose tilt moves its corners by hundredths of a pixel,
//      does not. sigma is the best fit's residual RMS corrected for its 6
//      parameters, not below branch_sigma_floor_px (the scatter of refined
//      corners of small tags, corner_test.cpp);
//   3. by continuity: the candidate closest to the previous pose (which was
//      itself decided);
//   4. not at all: status kAmbiguous, the lowest-RMS pose is returned for
//      the log but must not be used (see vision/README.md).
//
// Far away the tilt of a small tag is barely observable (a 26 px tag at 7 m
// moves its corners by 0.05 px for 7 deg of tilt), so with an attitude hint
// the chosen pose is refined once more with a soft prior on the pad normal:
//   minimise  sum |r_i|^2 / corner_sigma_px^2 + |n(R) - n_hint|^2 / normal_sigma^2
// (Gauss-Newton, 6 parameters, numeric Jacobian). The prior is soft because
// pads on structures may be sloped and attitude estimates err by a degree.
// The reported RMS is in pixels, with full distortion, and gated by
// max_rms_px.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/companion/calibration.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/pad.hpp"

namespace perch::companion {

struct PoseConfig {
  double max_rms_px = 1.5;
  double ambiguity_rms_px = 0.5;
  double ambiguity_sigmas = 3.0;
  double branch_sigma_floor_px = 0.1;
  double flip_tolerance_rad = 0.0175;  // a normal error below 1 deg is no flip
  bool use_centres = true;
  double corner_sigma_px = 0.3;           // assumed corner noise
  double normal_prior_sigma_rad = 0.035;  // ~2 deg; <= 0 disables the prior
};

enum class PoseStatus { kOk, kNoPadTags, kSolverFailed, kRmsTooHigh, kAmbiguous };
const char* to_string(PoseStatus status);

enum class PoseSeed { kIppeAll, kIppeTag, kPrevious };
const char* to_string(PoseSeed seed);

// What decided the branch of the planar ambiguity (see above).
enum class BranchChoice { kReprojection, kAttitude, kPrevious, kUndecided };
const char* to_string(BranchChoice choice);

struct PadPose {
  Eigen::Matrix3d rotation_camera_from_pad = Eigen::Matrix3d::Identity();
  Eigen::Vector3d landing_point_camera_m = Eigen::Vector3d::Zero();
};

// Pixels of points on the pad (pad frame, m) seen from `pose`, through the
// calibration's full camera model (OpenCV's projectPoints, distortion
// included). Points behind the camera are projected all the same: check
// pose.landing_point_camera_m.z() first where that matters.
std::vector<cv::Point2d> project_pad_points(const std::vector<cv::Point3d>& points_pad_m,
                                            const PadPose& pose, const Calibration& calib);

struct PoseHints {
  std::optional<PadPose> previous;
  // Pad z (into the surface) expected in the camera frame, unit vector.
  std::optional<Eigen::Vector3d> pad_normal_camera;
};

struct PoseEstimate {
  PoseStatus status = PoseStatus::kNoPadTags;
  PadPose pose;
  double rms_px = 0.0;
  // RMS of the best candidate on the other branch of the planar ambiguity
  // (large = unambiguous); negative when all candidates agreed.
  double alternative_rms_px = -1.0;
  PoseSeed seed = PoseSeed::kIppeAll;
  bool normal_prior_used = false;
  BranchChoice choice = BranchChoice::kUndecided;
  // Total squared reprojection error (px^2) of the other branch minus the
  // best one's; negative when every seed fell into one minimum.
  double branch_gap_px2 = -1.0;
  double normal_sigma_rad = 0.0;       // of the best pose's pad normal
  double mirror_half_angle_rad = 0.0;  // theta: normal to line of sight
  std::vector<int> tag_ids;
  int point_count = 0;
};

PoseEstimate solve_pad_pose(const std::vector<TagDetection>& detections, const PadLayout& pad,
                            const Calibration& calib, const PoseHints& hints,
                            const PoseConfig& config);

}  // namespace perch::companion
