// SPDX-License-Identifier: BSD-3-Clause
#include "perch/render/tag_bitmap.hpp"

#include "perch/companion/pad.hpp"
#include "perch/geometry/tag_bitmap.hpp"

namespace perch::render {

companion::Expected<cv::Mat> tag_bitmap(const std::string& family, int id) {
  const auto bitmap = geometry::tag_bitmap(family, id);
  if (!bitmap) {
    if (companion::tag_family_info(family).name.empty())
      return companion::make_error("unknown tag family '" + family + "'");
    return companion::make_error(family + ": id " + std::to_string(id) + " out of range");
  }
  cv::Mat out(bitmap->width, bitmap->width, CV_8UC1);
  std::copy(bitmap->modules.begin(), bitmap->modules.end(), out.data);
  return out;
}

}  // namespace perch::render
