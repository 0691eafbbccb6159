// SPDX-License-Identifier: BSD-3-Clause
// An 8-bit grayscale PNG writer (zlib only): perch-pad's PNG output, with
// the print resolution in a pHYs chunk so that a printer or viewer knows
// the true scale. Written here rather than through OpenCV's imgcodecs,
// which with Debian's OpenCV brings about 120 shared libraries to every
// program that links it.
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "perch/companion/expected.hpp"

namespace perch::companion {

// Writes a CV_8UC1 image as a PNG (colour type 0, bit depth 8, no
// interlace), with pHYs = dots_per_inch when it is > 0. The error names the
// path and what failed.
Status write_png_gray(const cv::Mat& gray, const std::string& path, double dots_per_inch);

}  // namespace perch::companion
