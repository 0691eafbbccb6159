// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>

#include <opencv2/imgproc.hpp>

extern "C" {
#include <apriltag.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h11.h>
}

namespace perch::companion {

struct TagDetector::Impl {
  apriltag_family_t* family = nullptr;
  void (*destroy_family)(apriltag_family_t*) = nullptr;
  apriltag_detector_t* detector = nullptr;
  std::map<int, TagTemplate> templates;  // by id, built on first use
  const TagTemplate& tag_template(int id, int px_per_module) {
    auto it = templates.find(id);
    if (it != templates.end()) return it->second;
    image_u8_t* im = apriltag_to_image(family, id);
    const cv::Mat bitmap(im->height, im->width, CV_8UC1, im->buf, static_cast<size_t>(im->stride));
    TagTemplate t =
        make_tag_template(bitmap, static_cast<int>(family->width_at_border), px_per_module);
    // image_u8_destroy is not exported by Debian's libapriltag; the image
    // and its buffer are two calloc'ed blocks (image_u8_create_stride).
    std::free(im->buf);
    std::free(im);
    return templates.emplace(id, std::move(t)).first->second;
  }
  ~Impl() {
    if (detector) apriltag_detector_destroy(detector);
    if (family) destroy_family(family);
  }
};

Expected<TagDetector> TagDetector::create(const DetectorConfig& config,
                                          std::set<int> accepted_ids) {
  auto impl = std::make_unique<Impl>();
  if (config.family == "tag36h11") {
    impl->family = tag36h11_create();
    impl->destroy_family = tag36h11_destroy;
  } else if (config.family == "tag25h9") {
    impl->family = tag25h9_create();
    impl->destroy_family = tag25h9_destroy;
  } else if (config.family == "tag16h5") {
    impl->family = tag16h5_create();
    impl->destroy_family = tag16h5_destroy;
  } else {
    return make_error("detector: unknown tag family '" + config.family + "'");
  }
  if (config.max_hamming < 0 || config.max_hamming > 2) {
    return make_error("detector: max_hamming must be 0, 1 or 2");
  }
  if (!(config.search_decimate >= 1.0)) return make_error("detector: search_decimate must be >= 1");
  if (config.threads < 1) return make_error("detector: threads must be >= 1");
  if (!(config.response_gamma >= 0.5 && config.response_gamma <= 4.0)) {
    return make_error("detector: response_gamma must be within 0.5..4 (1: linear camera)");
  }
  impl->detector = apriltag_detector_create();
  apriltag_detector_add_family_bits(impl->detector, impl->family, config.max_hamming);
  impl->detector->nthreads = config.threads;
  impl->detector->quad_sigma = static_cast<float>(config.sigma_px);
  impl->detector->decode_sharpening = config.sharpening;
  impl->detector->refine_edges = config.refine_edges;
  return TagDetector(config, std::move(accepted_ids), std::move(impl));
}

TagDetector::TagDetector(DetectorConfig config, std::set<int> accepted, std::unique_ptr<Impl> impl)
    : config_(std::move(config)), accepted_(std::move(accepted)), impl_(std::move(impl)) {}

TagDetector::TagDetector(TagDetector&&) noexcept = default;
TagDetector& TagDetector::operator=(TagDetector&&) noexcept = default;
TagDetector::~TagDetector() = default;

const cv::Mat& TagDetector::linearise(const cv::Mat& gray, const cv::Rect& roi) {
  if (config_.response_gamma == 1.0) return gray;
  if (lut_.empty()) {
    lut_.create(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) {
      lut_.at<uint8_t>(i) =
          cv::saturate_cast<uint8_t>(255.0 * std::pow(i / 255.0, config_.response_gamma));
    }
  }
  if (linear_.size() != gray.size()) linear_.create(gray.size(), CV_8UC1);
  // The region and a margin for the corner refinement's crops.
  const cv::Rect grown = cv::Rect(roi.x - 16, roi.y - 16, roi.width + 32, roi.height + 32) &
                         cv::Rect(0, 0, gray.cols, gray.rows);
  cv::Mat dst = linear_(grown);
  cv::LUT(gray(grown), lut_, dst);
  return linear_;
}

const cv::Mat& TagDetector::sharpen(const cv::Mat& gray, const cv::Rect& roi) {
  const double sigma = config_.search_sharpen_sigma_px;
  const double amount = config_.search_sharpen_amount;
  if (!(sigma > 0.0 && amount > 0.0)) return gray;
  if (sharp_.size() != gray.size()) sharp_.create(gray.size(), CV_8UC1);
  const int m = static_cast<int>(std::ceil(3.0 * sigma)) + 1;
  const cv::Rect grown = cv::Rect(roi.x - m, roi.y - m, roi.width + 2 * m, roi.height + 2 * m) &
                         cv::Rect(0, 0, gray.cols, gray.rows);
  cv::GaussianBlur(gray(grown), blurred_, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  cv::Mat dst = sharp_(grown);
  // Halved and lifted by 64 DN, so that the over- and undershoot of an edge
  // between ink and paper (up to amount x half the contrast) stay within
  // 0..255 for amount <= 1: clipped, they would no longer be symmetric and
  // libapriltag's edge fit would move toward the clipped side.
  cv::addWeighted(gray(grown), 0.5 * (1.0 + amount), blurred_, -0.5 * amount, 64.0, dst);
  return sharp_;
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& frame, const cv::Rect& roi_in,
                                              double decimate) {
  std::vector<TagDetection> out;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, frame.cols, frame.rows);
  if (frame.type() != CV_8UC1 || roi.width < 8 || roi.height < 8) return out;
  const cv::Mat& gray = linearise(frame, roi);
  const cv::Mat& search = sharpen(gray, roi);
  impl_->detector->quad_decimate = static_cast<float>(std::max(1.0, decimate));
  image_u8_t view{roi.width, roi.height, static_cast<int32_t>(search.step[0]),
                  const_cast<uint8_t*>(search.ptr<uint8_t>(roi.y) + roi.x)};
  zarray_t* dets = apriltag_detector_detect(impl_->detector, &view);
  const double ox = roi.x - 0.5;
  const double oy = roi.y - 0.5;
  for (int i = 0; i < zarray_size(dets); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(dets, i, &d);
    if (d->hamming > config_.max_hamming) continue;
    if (!accepted_.empty() && !accepted_.count(d->id)) {
      ++rejected_foreign_;
      continue;
    }
    TagDetection t;
    t.id = d->id;
    t.hamming = d->hamming;
    t.decision_margin = d->decision_margin;
    for (int k = 0; k < 4; ++k)
      t.corners_px[k] = {d->p[k][0] + ox, d->p[k][1] + oy};
    t.centre_px = {d->c[0] + ox, d->c[1] + oy};
    if (cut_by_border(t, roi)) {
      ++rejected_border_;
      continue;
    }
    refine(gray, t);
    out.push_back(t);
  }
  apriltag_detections_destroy(dets);
  return out;
}

bool TagDetector::cut_by_border(const TagDetection& t, const cv::Rect& roi) const {
  // The outer square's corners: the black border's corners mapped out by
  // the tag's homography (bitmap module units, centre at 0).
  const float b = 0.5f * static_cast<float>(impl_->family->width_at_border);
  const float o = 0.5f * static_cast<float>(impl_->family->total_width);
  const cv::Point2f model[4] = {{-b, b}, {b, b}, {b, -b}, {-b, -b}};
  cv::Point2f image[4];
  for (int k = 0; k < 4; ++k)
    image[k] =
        cv::Point2f(static_cast<float>(t.corners_px[k].x), static_cast<float>(t.corners_px[k].y));
  const cv::Matx33d h(cv::getPerspectiveTransform(model, image));
  const double m = config_.border_margin_px;
  for (const cv::Point2d c :
       {cv::Point2d(-o, o), cv::Point2d(o, o), cv::Point2d(o, -o), cv::Point2d(-o, -o)}) {
    const cv::Vec3d q = h * cv::Vec3d(c.x, c.y, 1.0);
    if (!(q[2] > 0.0)) return true;
    const double x = q[0] / q[2], y = q[1] / q[2];
    if (!(x >= roi.x + m && y >= roi.y + m && x <= roi.x + roi.width - 1 - m &&
          y <= roi.y + roi.height - 1 - m)) {
      return true;
    }
  }
  return false;
}

void TagDetector::refine(const cv::Mat& gray, TagDetection& t) {
  const CornerRefineConfig& rc = config_.corner_refine;
  const double side_px =
      0.25 *
      (cv::norm(t.corners_px[0] - t.corners_px[1]) + cv::norm(t.corners_px[1] - t.corners_px[2]) +
       cv::norm(t.corners_px[2] - t.corners_px[3]) + cv::norm(t.corners_px[3] - t.corners_px[0]));
  if (!(side_px < rc.max_side_px)) return;
  // The camera's blur changes slowly: start from the last fitted one and
  // search near it.
  CornerRefineConfig warm = rc;
  if (psf_estimate_px_ > 0.0) {
    warm.psf_sigma_px = psf_estimate_px_;
    warm.psf_min_px = std::max(rc.psf_min_px, psf_estimate_px_ - 0.25);
    warm.psf_max_px = std::min(rc.psf_max_px, psf_estimate_px_ + 0.25);
    if (rc.fit_psf && ++refines_since_fit_ < std::max(1, rc.psf_refit_every)) {
      warm.fit_psf = false;
    }
  }
  if (warm.fit_psf) {
    refines_since_fit_ = 0;
    ++psf_fits_;
  }
  const auto r = refine_corners(gray, impl_->tag_template(t.id, rc.template_px_per_module),
                                t.corners_px, warm);
  if (!r) {
    ++refine_failures_;
    return;
  }
  psf_estimate_px_ = r->psf_sigma_px;
  t.corners_px = r->corners_px;
  t.centre_px = r->centre_px;
  t.corners_refined = true;
}

}  // namespace perch::companion
