// SPDX-License-Identifier: BSD-3-Clause
// Which tags of a pad the camera sees whole, and how large, at each height
// (the paper's Eq. 1 and Fig. 6a): a level vehicle, yaw 0, its CG above the
// landing point; the camera at the mount's lever arm, `h` above the pad.
// A tag of side s at distance d spans n = f s / d pixels; it counts as seen when its
// outer square (white border included) projects wholly inside the image and
// n >= min_tag_px.
#pragma once

#include <vector>

#include "perch/companion/calibration.hpp"
#include "perch/companion/mount.hpp"
#include "perch/companion/pad.hpp"

namespace perch::companion {

struct TagCoverage {
  int id = 0;
  bool whole_in_view = false;
  double span_px = 0.0;  // black square side in pixels, f s / d
};

struct CoverageRow {
  double camera_height_m = 0.0;
  std::vector<TagCoverage> tags;  // in pad order
  bool covered = false;           // some tag whole and >= min_tag_px
};

std::vector<CoverageRow> pad_coverage(const PadLayout& pad, const Calibration& calib,
                                      const CameraMount& mount,
                                      const std::vector<double>& heights_m, double min_tag_px);

// Heights from the mount's landed height to max_m, growing by `ratio`,
// with max_m itself last.
std::vector<double> coverage_heights(const CameraMount& mount, double max_m, double ratio = 1.15);

}  // namespace perch::companion
