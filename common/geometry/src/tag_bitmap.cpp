// SPDX-License-Identifier: BSD-3-Clause
#include "perch/geometry/tag_bitmap.hpp"

#include <memory>

extern "C" {
#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h11.h>
}

namespace perch::geometry {
namespace {

using FamilyPtr = std::unique_ptr<apriltag_family_t, void (*)(apriltag_family_t*)>;

FamilyPtr create_family(const std::string& name) {
  if (name == "tag36h11") return {tag36h11_create(), tag36h11_destroy};
  if (name == "tag25h9") return {tag25h9_create(), tag25h9_destroy};
  if (name == "tag16h5") return {tag16h5_create(), tag16h5_destroy};
  return {nullptr, [](apriltag_family_t*) {}};
}

}  // namespace

std::optional<TagBitmap> tag_bitmap(const std::string& family, int id) {
  FamilyPtr fam = create_family(family);
  if (!fam || id < 0 || static_cast<uint32_t>(id) >= fam->ncodes) return std::nullopt;
  const int total = fam->total_width;
  const int border = fam->width_at_border;
  TagBitmap b;
  b.width = total;
  b.modules.assign(static_cast<std::size_t>(total) * total, 0);
  auto set = [&](int row, int col) {
    b.modules[static_cast<std::size_t>(row) * total + col] = 255;
  };
  // The white ring: just outside the black border for ordinary families, the
  // border itself for reversed ones.
  const int white = border + (fam->reversed_border ? 0 : 2);
  const int white_start = (total - white) / 2;
  for (int i = 0; i < white; ++i) {
    set(white_start, white_start + i);
    set(white_start + white - 1, white_start + i);
    set(white_start + i, white_start);
    set(white_start + i, white_start + white - 1);
  }
  const int border_start = (total - border) / 2;
  const uint64_t code = fam->codes[id];
  for (uint32_t i = 0; i < fam->nbits; ++i) {
    if ((code >> (fam->nbits - 1 - i)) & 1u)
      set(static_cast<int>(fam->bit_y[i]) + border_start,
          static_cast<int>(fam->bit_x[i]) + border_start);
  }
  return b;
}

}  // namespace perch::geometry
