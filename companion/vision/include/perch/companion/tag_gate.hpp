// SPDX-License-Identifier: BSD-3-Clause
// Which bit-corrected detections may enter the pose (issue 14).
//
// Why. Blur flips bits of small tags (the 22.4 cm tag at 12 m spans ~2 px
// per module): accepting codes within 2 bits of a pad id roughly doubles
// how often it is found there. But a corrected code is weaker evidence:
// for tag36h11 (587 codes, minimum distance 11) a random 36-bit pattern
// decodes to one of a 4-tag pad's ids within 2 bits with probability
//   4 ids x 4 rotations x (1 + 36 + 630) / 2^36 ~ 1.6e-7
// per candidate quad, against 1 / 2^36 x 16 ~ 2.3e-10 exact. Over textured
// ground (hundreds of quads a frame) that is a false tag every few
// thousand frames. So a corrected detection is used only when something
// independent of its code confirms it:
//   1. the pad pose solved from the frame's exact detections alone (status
//      ok) projects the tag's corners within max(confirm_px,
//      confirm_side_frac x side) of the detected ones;
//   2. else the tracked pose of the previous frame does, within the looser
//      max(tracked_px, tracked_side_frac x side) (the vehicle moved);
//   3. else, with the vehicle attitude (a level pad's normal): the
//      corrected tags alone give a pose whose RMS (with the normal prior)
//      is at most lone_max_rms_px: the quad is a square lying in the
//      ground plane, which a random quad's corners are not. Two or more
//      corrected tags of one pad must also fit one pose this way, which
//      is the pad's geometry.
//   Otherwise it is dropped and counted.
// Exact detections always pass.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "perch/companion/calibration.hpp"
#include "perch/companion/detector.hpp"
#include "perch/companion/pad.hpp"
#include "perch/companion/pose_solver.hpp"

namespace perch::companion {

struct TagGateConfig {
  double confirm_px = 1.5;
  double confirm_side_frac = 0.06;
  double tracked_px = 4.0;
  double tracked_side_frac = 0.2;
  double lone_max_rms_px = 0.5;
};

enum class GateReason { kExact, kPadGeometry, kTracked, kGroundSquare, kRejected };
const char* to_string(GateReason reason);

struct GatedDetections {
  std::vector<TagDetection> accepted;  // the detections the pose may use
  std::vector<GateReason> reasons;     // per input detection
  int corrected_accepted = 0;
  int corrected_rejected = 0;
};

// previous: the last frame's decided pose (tracking), if any.
GatedDetections gate_corrected_tags(const std::vector<TagDetection>& detections,
                                    const PadLayout& pad, const Calibration& calib,
                                    const PoseHints& hints, const PoseConfig& pose_config,
                                    const TagGateConfig& config);

}  // namespace perch::companion
