// SPDX-License-Identifier: BSD-3-Clause
// What a camera sees of a pad: which tags are whole in the image and large
// enough to decode, and the pad's angular extent. The synthetic camera of the
// HIL, the pad coverage table of perch-pad and the LANDING_TARGET size all
// use this one model.
//
// A tag is decodable when its black square (what the quad search fits)
// projects wholly inside the image with `margin_px` to spare, and the
// shortest projected edge of its black square is at least `min_side_px`
// (tag36h11 has 8 modules across its black border, so 12 px is 1.5 px per
// module). Both figures are the detector's,
// not the lens's; the HIL's agreement test between this model and the
// rendered camera with real libapriltag (tests/unit/render) is what backs the
// defaults.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "perch/geometry/camera_model.hpp"

namespace perch::geometry {

struct TagOutline {
  int id = 0;
  // Pad frame (z = 0), libapriltag's corner order (perch/companion/pad.hpp).
  std::array<Eigen::Vector3d, 4> black_corners_pad_m;
  std::array<Eigen::Vector3d, 4> outer_corners_pad_m;  // white border included
};

struct VisibilityConfig {
  double margin_px = 1.0;
  double min_side_px = 12.0;
  // Which square must be inside the image: the black one (what the quad
  // search fits; the default) or the outer one (white border included).
  bool outer_square = false;
};

struct TagView {
  int id = 0;
  bool whole_in_view = false;  // the config's square inside the image, with the margin
  double min_side_px = 0.0;    // shortest projected black edge (0 when not in view)
  bool decodable = false;      // whole_in_view and min_side_px >= the config's
};

struct PadView {
  std::vector<TagView> tags;  // in the outlines' order
  int decodable_tags = 0;
  bool seen() const { return decodable_tags > 0; }
};

PadView pad_view(const CameraModel& camera, const Eigen::Isometry3d& camera_from_pad,
                 const std::vector<TagOutline>& tags, const VisibilityConfig& config = {});

// Angular extent, along image x and y, of every tag's outer square:
// max - min of atan2(x_c, z_c) and of atan2(y_c, z_c) (LANDING_TARGET's
// size_x/size_y).
struct AngularExtent {
  double x_rad = 0.0;
  double y_rad = 0.0;
};
AngularExtent angular_extent(const Eigen::Isometry3d& camera_from_pad,
                             const std::vector<TagOutline>& tags);

}  // namespace perch::geometry
