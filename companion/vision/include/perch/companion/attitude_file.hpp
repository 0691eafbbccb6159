// SPDX-License-Identifier: BSD-3-Clause
// Vehicle attitude per frame, for solving recorded frames as in flight
// (perch-companion detect --attitude): the attitude decides the planar
// ambiguity of a far lone tag and gates bit-corrected tags.
//
// CSV file: a header line naming the columns, among them `frame`,
// `roll_deg` and `pitch_deg` (`yaw_deg` optional, 0 when absent: a level
// pad's normal in body axes does not depend on yaw); '#' comments and
// blank lines are skipped. `frame` is the frame's name: the image's file
// name for a folder, the frame index (0, 1, ...) for a video.
// Sidecar file (one per image, `<image without extension>.att`): one line
// `roll_deg,pitch_deg[,yaw_deg]`.
// Angles are ZYX Euler (yaw, pitch, roll), body FRD to world NED, degrees.
// Errors name the file and line.
#pragma once

#include <map>
#include <string>

#include <Eigen/Geometry>

#include "perch/companion/expected.hpp"

namespace perch::companion {

struct FrameAttitude {
  double roll_rad = 0.0;
  double pitch_rad = 0.0;
  double yaw_rad = 0.0;
  Eigen::Quaterniond world_from_body() const;
};

using AttitudeTable = std::map<std::string, FrameAttitude>;  // by frame name

Expected<AttitudeTable> load_attitude_csv(const std::string& path);
Expected<FrameAttitude> load_attitude_sidecar(const std::string& path);

}  // namespace perch::companion
