// SPDX-License-Identifier: BSD-3-Clause
// AprilTag bitmaps generated from libapriltag's own family tables.
//
// A family lists, per id, a code of nbits bits and, per bit i, its module
// (bit_x[i], bit_y[i]) relative to the black border's top-left module; bit
// i is code bit (nbits - 1 - i) and a set bit is white. The bitmap is
// total_width modules across: a white outer ring, the black border, the data
// modules inside (for reversed-border families the colours of the rings swap,
// as the family's geometry describes).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace perch::geometry {

struct TagBitmap {
  int width = 0;                 // modules across (the family's total_width)
  std::vector<uint8_t> modules;  // row major, 0 = black, 255 = white; row 0 is the top
  uint8_t at(int row, int col) const {
    return modules[static_cast<std::size_t>(row) * width + col];
  }
};

// nullopt when the family is unknown (tag36h11, tag25h9, tag16h5 are) or the
// id is outside its codes.
std::optional<TagBitmap> tag_bitmap(const std::string& family, int id);

}  // namespace perch::geometry
