// SPDX-License-Identifier: BSD-3-Clause
// A printable pad at true scale: the tags' black modules as quadrilaterals
// in the pad frame, the landing cross at M, a legend and a 10 cm scale bar,
// written as PNG (raster at a given dpi) or PDF (vector, exact at any
// printer resolution). Seen from above: pad x up the page, y to the right.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "perch/companion/expected.hpp"
#include "perch/companion/pad.hpp"

namespace perch::companion {

struct PadDrawing {
  std::vector<std::array<Eigen::Vector2d, 4>> black;  // pad frame (m)
  std::array<Eigen::Vector2d, 2> cross_x;             // landing cross arms
  std::array<Eigen::Vector2d, 2> cross_y;
  double cross_width_m = 0.0008;
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;  // board extent
  std::vector<std::string> legend;
};

Expected<PadDrawing> draw_pad(const PadLayout& pad, double margin_m = 0.02);

// Writes by extension: .png (at dpi) or .pdf (vector; dpi unused).
Status write_pad(const PadDrawing& drawing, const std::string& path, double dpi);

}  // namespace perch::companion
