// SPDX-License-Identifier: BSD-3-Clause
// Why the 22.4 cm tag is missed at 12 m (issue 14): the frames of
// bench_vision_chain's 12 m check (same draws, so a seed gives the same
// frames), and per frame where the chain of quad search, decode, gate
// loses the tag.
//
//   build/bin/vision_far_diag [frames_per_height=20] [seed=1] [profile=webcam]
//
// Per 12 m frame: whether the pipeline saw tag 0; whether libapriltag's quad
// search (on the frame as the detector searches it: linearised, sharpened)
// finds a quad within 1.5 px of tag 0's true corners; the hamming distance
// libapriltag decodes it with (3 bits allowed here); the pipeline's passes;
// tag size, tilt, motion direction relative to the tag's edges.
// Environment: DIAG_DS (decode sharpening), DIAG_SS / DIAG_SA (the search
// unsharp mask's sigma and amount) for the diagnostic's own libapriltag
// (the pipeline's columns use the defaults). apriltag_quad_thresh is
// exported by libapriltag 3 but declared only in a header Debian does not
// install, hence the declaration below; a diagnostic, not product code.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "imaging_chain.hpp"
#include "pad_views.hpp"
#include "perch/companion/pipeline.hpp"
#include "perch/companion/tag_gate.hpp"

extern "C" {
#include <apriltag.h>
#include <common/zarray.h>
#include <tag36h11.h>
zarray_t* apriltag_quad_thresh(apriltag_detector_t* td, image_u8_t* im);
}

using namespace perch;

namespace {

// The detector's search image: linearised (gamma) and unsharp masked.
cv::Mat search_image(const cv::Mat& f, double gamma, double sigma, double amount) {
  cv::Mat lin = f.clone();
  if (gamma != 1.0) {
    cv::Mat lut(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i)
      lut.at<uint8_t>(i) = cv::saturate_cast<uint8_t>(255.0 * std::pow(i / 255.0, gamma));
    cv::LUT(f, lut, lin);
  }
  if (!(sigma > 0 && amount > 0)) return lin;
  cv::Mat b, out;
  cv::GaussianBlur(lin, b, cv::Size(0, 0), sigma, sigma, cv::BORDER_REPLICATE);
  cv::addWeighted(lin, 0.5 * (1.0 + amount), b, -0.5 * amount, 64.0, out);
  return out;
}

double match_px(const float p[4][2], const std::array<Eigen::Vector2d, 4>& truth) {
  double best = 1e9;
  for (int rot = 0; rot < 4; ++rot) {
    for (int dir = 0; dir < 2; ++dir) {
      double worst = 0;
      for (int k = 0; k < 4; ++k) {
        const int j = dir ? (rot + k) % 4 : (rot - k + 8) % 4;
        worst = std::max(worst, std::hypot(static_cast<double>(p[j][0]) - 0.5 - truth[k].x(),
                                           static_cast<double>(p[j][1]) - 0.5 - truth[k].y()));
      }
      best = std::min(best, worst);
    }
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int per_height = argc > 1 ? std::atoi(argv[1]) : 20;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  const std::string which = argc > 3 ? argv[3] : "webcam";
  testing::Degradation d = testing::webcam_profile();
  if (which == "clean") d = testing::clean_profile();
  if (which == "harsh") d = testing::harsh_profile();
  for (const auto& t : testing::single_terms())
    if (t.name == which) d = t;
  testing::DefaultPad& s = testing::default_pad();
  companion::PipelineConfig cfg;
  cfg.detector.response_gamma = d.gamma;
  auto created = companion::Pipeline::create(s.calib, s.pad, s.mount, cfg);
  if (!created) return 2;
  companion::Pipeline& p = created.value();

  apriltag_family_t* fam = tag36h11_create();
  apriltag_detector_t* td = apriltag_detector_create();
  apriltag_detector_add_family_bits(td, fam, 3);
  td->nthreads = 1;
  td->quad_decimate = 1.0f;
  td->quad_sigma = 0.0f;
  td->decode_sharpening = cfg.detector.sharpening;
  if (const char* e = std::getenv("DIAG_DS")) td->decode_sharpening = std::atof(e);
  double ss = cfg.detector.search_sharpen_sigma_px, sa = cfg.detector.search_sharpen_amount;
  if (const char* e = std::getenv("DIAG_SS")) ss = std::atof(e);
  if (const char* e = std::getenv("DIAG_SA")) sa = std::atof(e);
  int ham2 = 0;
  td->refine_edges = true;

  std::mt19937_64 rng(seed);
  const std::vector<double> heights{0.3, 0.5, 0.75, 1.0, 1.4,  2.0, 3.0,
                                    4.0, 5.0, 6.0,  8.0, 10.0, 12.0};
  for (double h : heights) {
    for (int i = 0; i < per_height; ++i) {
      const auto v = testing::make_view(s.pad, s.calib, s.mount, h, 25.0 * M_PI / 180, rng);
      (void)rng();  // the render's seed
      cv::Mat blank(4, 4, CV_8UC1, cv::Scalar(0));
      (void)testing::degrade(blank, d, rng);
      (void)testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180);
    }
  }
  const int frames = 5 * per_height;
  int seen = 0, quad_found = 0, decoded3 = 0;
  std::printf("%3s %4s %5s %5s %6s %6s %5s %7s %5s %5s %4s %6s %-12s %s\n", "i", "seen", "side",
              "tilt", "cx", "cy", "mot", "mot-edg", "quad", "qerr", "ham", "margin", "status",
              "notes");
  for (int i = 0; i < frames; ++i) {
    const auto v = testing::make_view(s.pad, s.calib, s.mount, 12.0, 25.0 * M_PI / 180, rng);
    const cv::Mat lin = s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera,
                                          testing::linear_sharp_imaging(), rng());
    std::mt19937_64 copy = rng;
    const double angle = std::uniform_real_distribution<double>(0.0, M_PI)(copy);
    const cv::Mat f = testing::degrade(lin, d, rng);
    p.reset();
    const auto att = testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180);
    const auto r = p.process(f, 0, att);
    const bool saw = std::any_of(r.detections.begin(), r.detections.end(),
                                 [](const auto& t) { return t.id == 0; });
    seen += saw;
    // Truth: tag 0's black-border corners.
    const companion::PadTag& tag = *s.pad.find(0);
    std::array<Eigen::Vector2d, 4> truth;
    int k = 0;
    for (const auto& c : companion::tag_corners_pad_m(tag, tag.side_m))
      truth[k++] = *s.renderer.project(v.world_from_camera, c);
    double side = 0;
    for (k = 0; k < 4; ++k)
      side += 0.25 * (truth[k] - truth[(k + 1) % 4]).norm();
    const Eigen::Vector2d ctr = 0.25 * (truth[0] + truth[1] + truth[2] + truth[3]);
    const Eigen::Vector2d e01 = truth[1] - truth[0];
    double edge_angle = std::atan2(e01.y(), e01.x());
    double rel = std::fmod(std::fabs(angle - edge_angle), M_PI / 2);
    rel = std::min(rel, M_PI / 2 - rel) * 180 / M_PI;  // 0: along an edge, 45: diagonal

    const cv::Mat srch = search_image(f, d.gamma, ss, sa);
    image_u8_t im{srch.cols, srch.rows, static_cast<int32_t>(srch.step[0]),
                  const_cast<uint8_t*>(srch.ptr<uint8_t>(0))};
    zarray_t* dets = apriltag_detector_detect(td, &im);
    int ham = -1;
    double margin = 0;
    for (int q = 0; q < zarray_size(dets); ++q) {
      apriltag_detection_t* det = nullptr;
      zarray_get(dets, q, &det);
      if (det->id == 0 && (ham < 0 || det->hamming < ham)) {
        ham = det->hamming;
        margin = det->decision_margin;
      }
    }
    apriltag_detections_destroy(dets);
    zarray_t* quads = apriltag_quad_thresh(td, &im);
    double qerr = 1e9;
    for (int q = 0; q < zarray_size(quads); ++q) {
      struct quad* qd = nullptr;
      zarray_get_volatile(quads, q, &qd);
      qerr = std::min(qerr, match_px(qd->p, truth));
    }
    zarray_destroy(quads);  // H and Hinv are computed later by the detector: null here
    const bool qok = qerr < 1.5;
    quad_found += qok;
    decoded3 += ham >= 0;
    ham2 += ham >= 0 && ham <= 2;
    std::string notes;
    char buf[160];
    std::snprintf(buf, sizeof buf, "passes %d last %s dets %zu corr_rej %d", r.detection_passes,
                  companion::to_string(r.plan.kind), r.detections.size(), r.corrected_rejected);
    notes = buf;
    for (const auto& t : r.detections) {
      std::snprintf(buf, sizeof buf, " [id %d h %d]", t.id, t.hamming);
      notes += buf;
    }
    std::printf("%3d %4d %5.1f %5.1f %6.1f %6.1f %5.0f %7.1f %5d %5.2f %4d %6.1f %-12s %s\n", i,
                saw, side, v.tilt_rad * 180 / M_PI, ctr.x(), ctr.y(), angle * 180 / M_PI, rel, qok,
                std::min(qerr, 99.0), ham, margin, companion::to_string(r.status), notes.c_str());
  }
  std::printf("# seen %d / %d; quad within 1.5 px %d; decoded within 3 bits %d, 2 bits %d\n", seen,
              frames, quad_found, decoded3, ham2);
  apriltag_detector_destroy(td);
  tag36h11_destroy(fam);
  return 0;
}
