// SPDX-License-Identifier: BSD-3-Clause
#include "perch/geometry/pad_view.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace perch::geometry {

PadView pad_view(const CameraModel& camera, const Eigen::Isometry3d& camera_from_pad,
                 const std::vector<TagOutline>& tags, const VisibilityConfig& config) {
  PadView view;
  view.tags.reserve(tags.size());
  for (const TagOutline& tag : tags) {
    TagView tv;
    tv.id = tag.id;
    tv.whole_in_view = true;
    for (const Eigen::Vector3d& c :
         config.outer_square ? tag.outer_corners_pad_m : tag.black_corners_pad_m) {
      const auto px = camera.project(camera_from_pad * c);
      if (!px || !camera.in_image(*px, config.margin_px)) {
        tv.whole_in_view = false;
        break;
      }
    }
    if (tv.whole_in_view) {
      std::array<Eigen::Vector2d, 4> px;
      for (int i = 0; i < 4; ++i)
        px[i] = camera.project_unchecked(camera_from_pad * tag.black_corners_pad_m[i]);
      tv.min_side_px = 1e300;
      for (int i = 0; i < 4; ++i)
        tv.min_side_px = std::min(tv.min_side_px, (px[(i + 1) % 4] - px[i]).norm());
      tv.decodable = tv.min_side_px >= config.min_side_px;
    }
    view.decodable_tags += tv.decodable ? 1 : 0;
    view.tags.push_back(tv);
  }
  return view;
}

AngularExtent angular_extent(const Eigen::Isometry3d& camera_from_pad,
                             const std::vector<TagOutline>& tags) {
  double ax0 = 1e9, ax1 = -1e9, ay0 = 1e9, ay1 = -1e9;
  for (const TagOutline& tag : tags) {
    for (const Eigen::Vector3d& p : tag.outer_corners_pad_m) {
      const Eigen::Vector3d q = camera_from_pad * p;
      const double ax = std::atan2(q.x(), q.z());
      const double ay = std::atan2(q.y(), q.z());
      ax0 = std::min(ax0, ax);
      ax1 = std::max(ax1, ax);
      ay0 = std::min(ay0, ay);
      ay1 = std::max(ay1, ay);
    }
  }
  if (tags.empty()) return {};
  return {ax1 - ax0, ay1 - ay0};
}

}  // namespace perch::geometry
