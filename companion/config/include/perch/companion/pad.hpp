// SPDX-License-Identifier: BSD-3-Clause
// Landing pad layout: a set of coplanar AprilTags of one family.
//
// Pad frame (DESIGN.md): origin at the landing point M, x and y in the pad
// plane along the tag edges, z into the surface. Seen from above with x up,
// y points right, like north/east on a map.
//
// Each tag is given by its id, its side length (the black border's outer
// edge, as AprilTag measures it), the position of its centre and its yaw
// about the pad z axis. A tag with yaw 0 is printed upright when the pad is
// viewed from above with x up: the top row of its bitmap faces +x and its
// left column faces -y. With bitmap coordinates (u right, v down, metres from
// the tag centre), a point of the tag lies at
//   p_pad = c + Rz(yaw) * (-v, u)
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/companion/expected.hpp"

namespace perch::companion {

// What the pad needs to know of a tag family, without libapriltag.
struct TagFamilyInfo {
  std::string name;
  int code_count;       // valid ids are 0 .. code_count-1
  int width_at_border;  // modules across the black border
  int total_width;      // modules across including the white border
};

// Known families (tag36h11, tag25h9, tag16h5); empty name when unknown.
TagFamilyInfo tag_family_info(const std::string& name);

struct PadTag {
  int id = 0;
  double side_m = 0.0;
  Eigen::Vector2d centre_pad_m = Eigen::Vector2d::Zero();
  double yaw_rad = 0.0;
};

struct PadLayout {
  std::string name;
  TagFamilyInfo family;
  std::vector<PadTag> tags;
  std::string source;

  const PadTag* find(int id) const;
  // Side of the square the tag needs (black border plus its white border).
  double outer_side_m(const PadTag& tag) const;
};

// Corners of a tag (or of its outer square when `side_m` is its outer side)
// in the pad frame (z = 0), in libapriltag's detection order: corner i is
// where apriltag_detection_t::p[i] is found (counter-clockwise in the image
// seen from above: bitmap bottom-left, bottom-right, top-right, top-left).
std::array<Eigen::Vector3d, 4> tag_corners_pad_m(const PadTag& tag, double side_m);
// The point of a tag with bitmap coordinates (u right, v down) in metres.
Eigen::Vector3d tag_point_pad_m(const PadTag& tag, double u_m, double v_m);

// Validation: family known, at least one tag, ids in range and unique, sides
// positive and finite, no two tags' outer squares overlapping.
Expected<PadLayout> validate_pad(PadLayout pad);

Expected<PadLayout> load_pad(const std::string& path);
Expected<PadLayout> parse_pad(const std::string& yaml_text, const std::string& source);

// The committed default pad of the paper (22.4, 11.2, 5.6, 2.8 cm tag36h11).
std::string default_pad_path();

}  // namespace perch::companion
