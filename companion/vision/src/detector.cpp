#include "perch/companion/detector.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>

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

std::vector<TagDetection> TagDetector::detect(const cv::Mat& gray, const cv::Rect& roi_in,
                                              double decimate) {
  std::vector<TagDetection> out;
  const cv::Rect roi = roi_in & cv::Rect(0, 0, gray.cols, gray.rows);
  if (gray.type() != CV_8UC1 || roi.width < 8 || roi.height < 8) return out;
  impl_->detector->quad_decimate = static_cast<float>(std::max(1.0, decimate));
  image_u8_t view{roi.width, roi.height, static_cast<int32_t>(gray.step[0]),
                  const_cast<uint8_t*>(gray.ptr<uint8_t>(roi.y) + roi.x)};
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
    refine(gray, t);
    out.push_back(t);
  }
  apriltag_detections_destroy(dets);
  return out;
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
