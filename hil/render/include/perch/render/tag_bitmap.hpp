// SPDX-License-Identifier: BSD-3-Clause
// An AprilTag bitmap as an OpenCV image (geometry::tag_bitmap, which
// documents how it is made from libapriltag's family tables).
#pragma once

#include <string>

#include <opencv2/core.hpp>

#include "perch/companion/expected.hpp"

namespace perch::render {

// total_width x total_width, CV_8UC1, 0 = black, 255 = white. Row 0 is the
// bitmap's top, column 0 its left (as printed).
companion::Expected<cv::Mat> tag_bitmap(const std::string& family, int id);

}  // namespace perch::render
