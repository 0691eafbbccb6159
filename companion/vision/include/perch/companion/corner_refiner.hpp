// SPDX-License-Identifier: BSD-3-Clause
// Sub-pixel corners of small tags by aligning the tag's known bitmap to the
// image (area-based, all edges of the tag at once).
//
// Why. libapriltag refines each edge of a quad from the image gradient within
// decimate + 1 px of it. On a tag whose module spans only 2-3 px (the
// 22.4 cm tag at 10-12 m) that window reaches the inner edge of the black
// border and the data bits behind it, and the blur spreads them further:
// measured on rendered frames, its corners sit 0.06-0.13 px off the truth
// along the diagonals (the sign depends on the tag's surroundings), i.e.
// the tag's size and so its range are off by ~1 % (corner_test.cpp).
//
// Model. The tag is its bitmap B (total_width^2 modules, white ring
// included, rendered at K px per module: the template T) mapped into the
// image by a homography H (template px -> image px), seen through a
// symmetric blur, with unknown gain and offset:
//   I(H x) ~ a T(x) + b.
// H is found by maximising the enhanced correlation coefficient between T
// and the image warped back by H (Evangelidis & Psarakis 2008,
// cv::findTransformECC, MOTION_HOMOGRAPHY), starting from libapriltag's
// corners. A symmetric blur moves no edge, and every inner edge is part of
// the model, so the fit has no pull toward the data bits. The corners are
// H applied to the black border's corners of the template. The blur is a
// Gaussian of sigma image px (defocus and pixel integration): a first guess
// aligns, sigma is then fitted by a golden-section search of the
// correlation at that alignment, and the alignment is repeated with it (a
// mismatched blur biases the fit: 0.1 px for 0.3 px of sigma). Lens distortion
// within a tag of a few tens of pixels is far below the noise and ignored.
//
// Pixel convention: OpenCV (pixel (0, 0)'s centre at (0, 0)); template
// pixel j covers module floor(j / K), so module boundary m is at m K - 0.5.
#pragma once

#include <array>
#include <optional>

#include <opencv2/core.hpp>

namespace perch::companion {

struct CornerRefineConfig {
  // Tags whose black-border side (px) is below this are refined; larger
  // tags' libapriltag corners cost under 0.2 % of range (p95 at 3-6 m in
  // bench_vision_accuracy). 0: never.
  double max_side_px = 40.0;
  int template_px_per_module = 4;
  // Blur of the camera (Gaussian sigma, image px, pixel integration
  // included): the first guess, refined per tag when fit_psf.
  double psf_sigma_px = 0.7;
  bool fit_psf = true;
  // The blur is the camera's and changes slowly: once a fitted one is at
  // hand (TagDetector keeps it), it is re-fitted on every
  // psf_refit_every-th refinement only and reused in between. 1: always.
  int psf_refit_every = 4;
  double psf_min_px = 0.3;
  double psf_max_px = 2.0;
  // ECC iterations per alignment. Started from libapriltag's corners (within
  // ~0.1 px) it converges in a few; the former 30 changed no
  // bench_vision_accuracy figure beyond 1 % of itself and cost up to 3 ms a
  // tag where the noise kept the correlation from settling.
  int max_iterations = 10;
  double min_correlation = 0.85;  // below: keep libapriltag's corners
  double max_shift_px = 1.0;      // a larger move is a failed alignment
};

struct TagTemplate {
  cv::Mat image;  // CV_8UC1, total_width * K square, 0 ink / 255 paper
  int px_per_module = 4;
  int border_start_module = 1;  // first module of the black border
  int width_at_border = 8;      // modules across the black border
};

// bitmap: total_width^2, CV_8UC1, nonzero = paper.
TagTemplate make_tag_template(const cv::Mat& bitmap, int width_at_border, int px_per_module);

struct RefinedCorners {
  std::array<cv::Point2d, 4> corners_px;  // libapriltag's p[0..3] order
  cv::Point2d centre_px;
  double correlation = 0.0;
  double max_shift_px = 0.0;
  double psf_sigma_px = 0.0;  // blur used (fitted when fit_psf)
};

// corners_px: libapriltag's order, p[0] at the bitmap's bottom-left
// (column 0, last row), counter-clockwise in the bitmap. nullopt when the
// tag is too close to the image border, the alignment fails to converge,
// correlates poorly or moves a corner by more than max_shift_px.
std::optional<RefinedCorners> refine_corners(const cv::Mat& gray, const TagTemplate& tmpl,
                                             const std::array<cv::Point2d, 4>& corners_px,
                                             const CornerRefineConfig& config);

}  // namespace perch::companion
