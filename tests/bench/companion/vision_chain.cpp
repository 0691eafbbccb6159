// SPDX-License-Identifier: BSD-3-Clause
// Landing-point accuracy through a camera imaging chain (issue 14): the
// error-vs-distance table per imaging profile (imaging_chain.hpp), and per
// profile the 22.4 cm tag's detection at 12 m, the share of frames with a
// whole tag in view that are solved, and flips.
//
//   build/bin/bench_vision_chain [frames_per_height=20] [seed=2] [profiles=all]
//
// Environment: PERCH_RESPONSE_GAMMA=g declares tone curve g to the
// detector instead of the profile's (1: undeclared); PERCH_MAX_HAMMING=n;
// PERCH_NO_SHARPEN=1 (the quad search's unsharp mask off);
// PERCH_SEARCH_SHARPEN_SIGMA=s (its sigma, px); PERCH_DECODE_SHARPENING=x
// (libapriltag's decode sharpening; 0.25 is libapriltag's default);
// PERCH_ACCURACY_VERBOSE=1 prints failed frames.
//
// profiles: a comma list of clean, webcam, harsh, defocus0.7, motion1.5,
// noise2, jpeg80, tone2.2, or "all". Seed 1 is the tuning set; report
// others (held out). Frames: default pad, calibration and mount, heights
// 0.3..12 m, tilt <= 25 deg, random yaw (testing::make_view), rendered
// linear with no blur or noise, then degraded; the attitude is given with
// 0.5 deg noise; the pipeline is reset before every frame (no tracking).
// Columns: p50/p95 of |error| / distance (%), range = mean signed error
// along the line of sight / distance (%, + = too far), rmse (cm).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>

#include "imaging_chain.hpp"
#include "pad_views.hpp"
#include "perch/companion/pipeline.hpp"

using namespace perch;

namespace {

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / v.size();
}

// Some tag's outer square (white ring included) wholly in the image.
bool whole_tag_in_view(const testing::DefaultPad& s, const testing::PadView& v) {
  for (const auto& t : s.pad.tags) {
    bool in = true;
    for (const auto& c : companion::tag_corners_pad_m(t, s.pad.outer_side_m(t))) {
      const auto px = s.renderer.project(v.world_from_camera, c);
      in = in && px && px->x() >= 0 && px->y() >= 0 && px->x() <= s.calib.width_px - 1 &&
           px->y() <= s.calib.height_px - 1;
    }
    if (in) return true;
  }
  return false;
}

bool flipped(const testing::PadView& v, const companion::FrameResult& r) {
  const Eigen::Vector3d nt = v.rotation_camera_from_pad.col(2);
  const Eigen::Vector3d los = v.landing_point_camera_m.normalized();
  const Eigen::Vector3d mirror = 2.0 * nt.dot(los) * los - nt;
  const Eigen::Vector3d ne = r.estimate.pose.rotation_camera_from_pad.col(2);
  const double to_truth = std::acos(std::clamp(ne.dot(nt), -1.0, 1.0));
  const double to_mirror = std::acos(std::clamp(ne.dot(mirror), -1.0, 1.0));
  return to_mirror < to_truth && to_truth > M_PI / 180;
}

struct Summary {
  std::vector<double> rel, rel_near, range;
  double rmse_14 = 0.0;
  int whole = 0, whole_solved = 0, flips = 0, sent = 0;
  int far_seen = 0, far_frames = 0;
};

void run_profile(testing::DefaultPad& s, const testing::Degradation& d, int per_height,
                 uint64_t seed) {
  // The camera's response is declared, as its calibration is (the
  // profile's tone curve); PERCH_RESPONSE_GAMMA overrides it (1: what an
  // undeclared tone curve costs).
  companion::PipelineConfig cfg;
  cfg.detector.response_gamma = d.gamma;
  if (const char* g = std::getenv("PERCH_RESPONSE_GAMMA"))
    cfg.detector.response_gamma = std::atof(g);
  if (const char* h = std::getenv("PERCH_MAX_HAMMING")) cfg.detector.max_hamming = std::atoi(h);
  if (std::getenv("PERCH_NO_SHARPEN")) cfg.detector.search_sharpen_amount = 0.0;
  if (const char* v = std::getenv("PERCH_SEARCH_SHARPEN_SIGMA"))
    cfg.detector.search_sharpen_sigma_px = std::atof(v);
  if (const char* v = std::getenv("PERCH_DECODE_SHARPENING"))
    cfg.detector.sharpening = std::atof(v);
  auto created = companion::Pipeline::create(s.calib, s.pad, s.mount, cfg);
  if (!created) {
    std::fprintf(stderr, "bench_vision_chain: %s\n", created.error().c_str());
    std::exit(2);
  }
  companion::Pipeline& p = created.value();
  std::mt19937_64 rng(seed);
  const std::vector<double> heights{0.3, 0.5, 0.75, 1.0, 1.4,  2.0, 3.0,
                                    4.0, 5.0, 6.0,  8.0, 10.0, 12.0};
  std::printf(
      "\n## profile %s (defocus %.1f px, motion %.1f px, noise %.0f DN, jpeg %d, "
      "gamma %.1f), %d frames per height, seed %llu\n",
      d.name.c_str(), d.defocus_sigma_px, d.motion_px, d.noise_dn, d.jpeg_quality, d.gamma,
      per_height, static_cast<unsigned long long>(seed));
  std::printf("%8s %8s %6s %6s %8s %8s %9s %9s %6s\n", "height_m", "dist_m", "pose%", "tags",
              "p50_%d", "p95_%d", "range_%d", "rmse_cm", "flips");
  Summary sum;
  for (double h : heights) {
    std::vector<double> rel, range;
    double dist_sum = 0.0, tags = 0.0, sum2 = 0.0;
    int ok = 0, flips = 0;
    for (int i = 0; i < per_height; ++i) {
      const auto v = testing::make_view(s.pad, s.calib, s.mount, h, 25.0 * M_PI / 180, rng);
      const cv::Mat lin = s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera,
                                            testing::linear_sharp_imaging(), rng());
      const cv::Mat f = testing::degrade(lin, d, rng);
      p.reset();
      const auto r = p.process(
          f, 0, testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180));
      const double dist = v.landing_point_camera_m.norm();
      dist_sum += dist;
      const bool whole = whole_tag_in_view(s, v);
      sum.whole += whole;
      if (std::getenv("PERCH_ACCURACY_VERBOSE") && !r.ok()) {
        std::printf("h %.2f: %s, %zu detections, rms %.3f px%s\n", h,
                    companion::to_string(r.status), r.detections.size(), r.estimate.rms_px,
                    whole ? " (whole tag in view)" : "");
      }
      if (!r.ok()) continue;
      sum.whole_solved += whole;
      ++ok;
      ++sum.sent;
      tags += static_cast<double>(r.estimate.tag_ids.size());
      const Eigen::Vector3d e = r.landing_point_camera_m - v.landing_point_camera_m;
      rel.push_back(e.norm() / dist);
      range.push_back(e.dot(v.landing_point_camera_m.normalized()) / dist);
      sum2 += e.squaredNorm();
      flips += flipped(v, r);
    }
    sum.flips += flips;
    const double rmse = ok ? std::sqrt(sum2 / ok) : 0.0;
    if (h == 1.4) sum.rmse_14 = rmse;
    sum.rel.insert(sum.rel.end(), rel.begin(), rel.end());
    if (h < 4.0) sum.rel_near.insert(sum.rel_near.end(), rel.begin(), rel.end());
    sum.range.insert(sum.range.end(), range.begin(), range.end());
    std::printf("%8.2f %8.3f %6.1f %6.2f %8.3f %8.3f %9.3f %9.3f %6d\n", h, dist_sum / per_height,
                100.0 * ok / per_height, ok ? tags / ok : 0.0, 100 * pct(rel, 0.5),
                100 * pct(rel, 0.95), 100 * mean(range), 100 * rmse, flips);
  }
  // The 22.4 cm tag at 12 m (its own frames, attitude given).
  sum.far_frames = 5 * per_height;
  for (int i = 0; i < sum.far_frames; ++i) {
    const auto v = testing::make_view(s.pad, s.calib, s.mount, 12.0, 25.0 * M_PI / 180, rng);
    const cv::Mat lin = s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera,
                                          testing::linear_sharp_imaging(), rng());
    const cv::Mat f = testing::degrade(lin, d, rng);
    p.reset();
    const auto r =
        p.process(f, 0, testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180));
    const bool seen = std::any_of(r.detections.begin(), r.detections.end(),
                                  [](const auto& t) { return t.id == 0; });
    sum.far_seen += seen;
    if (std::getenv("PERCH_ACCURACY_VERBOSE") && !seen) {
      std::printf("12 m miss: %s, %zu detections, %d corrected rejected, passes %d\n",
                  companion::to_string(r.status), r.detections.size(), r.corrected_rejected,
                  r.detection_passes);
    }
  }
  std::printf(
      "# %s: p95 %.3f %% of distance (all), %.3f %% (< 4 m); range bias %+.3f %%; "
      "RMSE at 1.4 m %.3f cm; 22.4 cm tag at 12 m %d / %d; solved %d / %d frames with a "
      "whole tag in view (%.1f %%); %d flips in %d poses\n",
      d.name.c_str(), 100 * pct(sum.rel, 0.95), 100 * pct(sum.rel_near, 0.95),
      100 * mean(sum.range), 100 * sum.rmse_14, sum.far_seen, sum.far_frames, sum.whole_solved,
      sum.whole, sum.whole ? 100.0 * sum.whole_solved / sum.whole : 0.0, sum.flips, sum.sent);
  const auto& c = p.counters();
  std::printf(
      "# %s counters (cumulative): corrected tags accepted %ld, rejected %ld; tags cut by "
      "the border %ld; corner refinement failures %ld\n",
      d.name.c_str(), c.corrected_accepted, c.corrected_rejected, p.detector().rejected_at_border(),
      p.detector().corner_refine_failures());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int per_height = argc > 1 ? std::atoi(argv[1]) : 20;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 2;
  const std::string which = argc > 3 ? argv[3] : "all";
  std::vector<testing::Degradation> profiles{testing::clean_profile(), testing::webcam_profile(),
                                             testing::harsh_profile()};
  for (const auto& d : testing::single_terms())
    profiles.push_back(d);
  testing::DefaultPad& s = testing::default_pad();
  int ran = 0;
  for (const auto& d : profiles) {
    if (which != "all" && ("," + which + ",").find("," + d.name + ",") == std::string::npos) {
      continue;
    }
    run_profile(s, d, per_height, seed);
    ++ran;
  }
  if (!ran) {
    std::fprintf(stderr, "bench_vision_chain: no profile named in '%s'\n", which.c_str());
    return 2;
  }
  return 0;
}
