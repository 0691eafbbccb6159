// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/pad_coverage.hpp"

#include "perch/companion/camera_geometry.hpp"
#include "perch/geometry/camera_pose.hpp"
#include "perch/geometry/pad_view.hpp"

namespace perch::companion {

std::vector<CoverageRow> pad_coverage(const PadLayout& pad, const Calibration& calib,
                                      const CameraMount& mount,
                                      const std::vector<double>& heights_m, double min_tag_px) {
  const geometry::CameraModel camera(intrinsics_of(calib));
  const std::vector<geometry::TagOutline> outlines = tag_outlines(pad);
  // Whole in view: the outer square's corners on pixel centres of the image
  // (0 .. w - 1), i.e. half a pixel inside its edge.
  geometry::VisibilityConfig visibility;
  visibility.margin_px = 0.5;
  visibility.outer_square = true;
  std::vector<CoverageRow> rows;
  for (double h : heights_m) {
    CoverageRow row;
    row.camera_height_m = h;
    // Body above M with the camera h above the pad (z down).
    const Eigen::Isometry3d body =
        geometry::body_pose({0.0, 0.0, -h - mount.lever_arm_body_m.z()}, 0.0, 0.0, 0.0);
    const Eigen::Isometry3d cam = body * body_from_camera(mount);
    const Eigen::Isometry3d camera_from_pad = cam.inverse();
    const geometry::PadView view =
        geometry::pad_view(camera, camera_from_pad, outlines, visibility);
    for (std::size_t i = 0; i < pad.tags.size(); ++i) {
      const PadTag& tag = pad.tags[i];
      TagCoverage tc;
      tc.id = tag.id;
      tc.whole_in_view = view.tags[i].whole_in_view;
      // Eq. 1 with the distance to the tag's centre: n = f s / d.
      const Eigen::Vector3d centre(tag.centre_pad_m.x(), tag.centre_pad_m.y(), 0.0);
      const double d = (camera_from_pad * centre).norm();
      tc.span_px = 0.5 * (calib.fx_px + calib.fy_px) * tag.side_m / d;
      row.covered = row.covered || (tc.whole_in_view && tc.span_px >= min_tag_px);
      row.tags.push_back(tc);
    }
    rows.push_back(row);
  }
  return rows;
}

std::vector<double> coverage_heights(const CameraMount& mount, double max_m, double ratio) {
  std::vector<double> out;
  for (double h = mount.landed_height_m; h < max_m; h *= ratio)
    out.push_back(h);
  out.push_back(max_m);
  return out;
}

}  // namespace perch::companion
