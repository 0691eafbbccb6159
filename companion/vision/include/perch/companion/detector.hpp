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
  double sharpening = 0.25;  // decode sharpening (libapriltag default)
  bool refine_edges = true;
  // Bit errors corrected. 0 (default): a tag is accepted only when its code
  // is exact, which makes false ids on textured ground all but impossible.
  int max_hamming = 0;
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

  // Detects in roi of an 8-bit gray image (no copy: the roi is a view),
  // with the quad search decimated by `decimate` (>= 1).
  std::vector<TagDetection> detect(const cv::Mat& gray, const cv::Rect& roi, double decimate);
  std::vector<TagDetection> detect(const cv::Mat& gray) {
    return detect(gray, cv::Rect(0, 0, gray.cols, gray.rows), 1.0);
  }

  // Count of candidates dropped because their id is not the pad's.
  long rejected_foreign_ids() const { return rejected_foreign_; }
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
  long rejected_foreign_ = 0;
  long refine_failures_ = 0;
  double psf_estimate_px_ = 0.0;  // last fitted blur; 0: none yet
  int refines_since_fit_ = 0;     // refinements since the blur was last fitted
  long psf_fits_ = 0;
};

}  // namespace perch::companion
