// SPDX-License-Identifier: BSD-3-Clause
// libapriltag behind a small value-typed interface.
//
// Corners are returned in OpenCV's pixel convention (pixel (0,0)'s centre at
// (0,0)); libapriltag's own convention puts pixel centres at +0.5, which is
// subtracted here. Corner i is libapriltag's p[i] (see tag_corners_pad_m).
#pragma once

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "perch/companion/corner_refiner.hpp"
#include "perch/companion/expected.hpp"

namespace perch::companion {

struct DetectorConfig {
  std::string family = "tag36h11";
  // Decimation of the quad search when the whole frame is searched (the
  // region tracker chooses it per frame otherwise). Edges are refined at full
  // resolution either way, so decimation costs range, not accuracy.
  double search_decimate = 2.0;
  double sigma_px = 0.0;  // Gaussian blur before the quad search; 0: none
  int threads = 1;
  // Decode sharpening: libapriltag samples one value per module (at its
  // centre, through the quad's homography) and adds sharpening x the
  // grid's Laplacian (4 v - the 4 neighbours) before thresholding. Blur
  // spreads a module into its neighbours; on the 22.4 cm tag at 12 m
  // (~1.7 px modules) through the webcam chain, libapriltag's default 0.25
  // leaves 3 or more bit errors in 22 of 100 frames (seed 1 of
  // bench_vision_chain; every quad is found), 1.0 in 6. The Laplacian
  // cancels a smooth offset of the threshold (shadow, gradient) and on a
  // sharp tag (every module +-c from the threshold) only adds to a
  // module's own sign, so large tags decode as before; it amplifies
  // per-sample noise about 2.6x against 0.25 (sqrt(5^2 + 4) / sqrt(2^2 +
  // 0.25)), which the contrast of large modules absorbs.
  double sharpening = 1.0;
  bool refine_edges = true;
  // Bit errors corrected (0..2). Blur flips bits of small tags (the 22.4 cm
  // tag at 12 m has ~1.9 px modules); a corrected detection carries
  // hamming > 0 and is used by the pipeline only when the pad's geometry or
  // the tracked pose confirms it (tag_gate.hpp), so foreign patterns that
  // decode to a pad id within 2 bits stay out. 0: exact codes only.
  int max_hamming = 2;
  // A tag is dropped unless its outer square (white ring included) lies in
  // the searched region by at least this margin: a tag cut by the image
  // border has no edge to fit on that side, and libapriltag then places
  // the corner from the border pixels (2.7 px off in issue 14).
  double border_margin_px = 1.0;
  // The camera's tone curve, DN = 255 (E / E_white)^(1 / response_gamma)
  // for irradiance E (2.2: a webcam's sRGB-like response; 1: a linear
  // machine-vision camera). Frames are linearised through a 256-entry
  // table before the quad search and the corner refinement: blur mixes
  // irradiance, not DN, and on a gamma-encoded blurred edge the black
  // border looks thinner, which moves every fitted corner inward (+0.2 to
  // +0.8 % of range on the webcam profile of bench_vision_chain).
  double response_gamma = 1.0;
  // Unsharp mask of the quad search's (and bit decoding's) input:
  // I + amount (I - G_sigma * I). Blur thins a far tag's one-module black
  // border until its thresholded ring breaks and no quad is found (the
  // 22.4 cm tag at 12 m, ~1.7-1.9 px modules: 7 of 40 webcam-profile frames
  // found without, 39 with sigma 1.5, amount 1). Sigma 1 (about half a
  // module there) lifts the contrast of single modules more than 1.5 and
  // still finds every quad: with the decode sharpening above, 94 of 100
  // such frames decode within 2 bits against 92 at 1.5 (seed 1). The
  // filter is symmetric, so it moves no edge; the corner refinement sees
  // the unsharpened image. 0: off.
  double search_sharpen_sigma_px = 1.0;
  double search_sharpen_amount = 1.0;
  // Small tags' corners re-fitted against their bitmap (corner_refiner.hpp).
  CornerRefineConfig corner_refine;
};

struct TagDetection {
  int id = 0;
  int hamming = 0;
  double decision_margin = 0.0;
  std::array<cv::Point2d, 4> corners_px;
  cv::Point2d centre_px;
  bool corners_refined = false;  // by refine_corners, else libapriltag's
};

class TagDetector {
 public:
  // accepted_ids: only these ids are returned (the pad's); empty accepts all.
  static Expected<TagDetector> create(const DetectorConfig& config, std::set<int> accepted_ids);

  TagDetector(TagDetector&&) noexcept;
  TagDetector& operator=(TagDetector&&) noexcept;
  ~TagDetector();

  // Detects in roi of an 8-bit gray image, with the quad search decimated
  // by `decimate` (>= 1). The roi (and a margin) is linearised and
  // unsharp-masked into scratch images kept by the detector; without
  // either step it is searched in place.
  std::vector<TagDetection> detect(const cv::Mat& gray, const cv::Rect& roi, double decimate);
  std::vector<TagDetection> detect(const cv::Mat& gray) {
    return detect(gray, cv::Rect(0, 0, gray.cols, gray.rows), 1.0);
  }

  // Count of candidates dropped because their id is not the pad's.
  long rejected_foreign_ids() const { return rejected_foreign_; }
  // Pad tags dropped because their outer square leaves the searched region.
  long rejected_at_border() const { return rejected_border_; }
  // Small tags whose corner refinement failed (libapriltag's corners kept).
  long corner_refine_failures() const { return refine_failures_; }
  // The camera blur (Gaussian sigma, px) last fitted by the refinement.
  double psf_estimate_px() const { return psf_estimate_px_; }
  // Refinements that fitted the blur (the others reused the estimate).
  long psf_fits() const { return psf_fits_; }

  const DetectorConfig& config() const { return config_; }

 private:
  struct Impl;
  TagDetector(DetectorConfig config, std::set<int> accepted, std::unique_ptr<Impl> impl);
  DetectorConfig config_;
  std::set<int> accepted_;
  std::unique_ptr<Impl> impl_;
  void refine(const cv::Mat& gray, TagDetection& t);
  bool cut_by_border(const TagDetection& t, const cv::Rect& roi) const;
  const cv::Mat& linearise(const cv::Mat& gray, const cv::Rect& roi);
  cv::Mat lut_;     // DN -> linear DN, for response_gamma != 1
  cv::Mat linear_;  // the linearised frame (only around the searched region)
  const cv::Mat& sharpen(const cv::Mat& gray, const cv::Rect& roi);
  cv::Mat sharp_, blurred_;  // the quad search's input (unsharp masked)
  long rejected_foreign_ = 0;
  long rejected_border_ = 0;
  long refine_failures_ = 0;
  double psf_estimate_px_ = 0.0;  // last fitted blur; 0: none yet
  int refines_since_fit_ = 0;     // refinements since the blur was last fitted
  long psf_fits_ = 0;
};

}  // namespace perch::companion
