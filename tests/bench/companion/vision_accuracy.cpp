// SPDX-License-Identifier: BSD-3-Clause
// Pose accuracy campaign on rendered frames of known pose (the issue's
// "Must show"), printed as an error-vs-distance table.
//
//   build/bin/bench_vision_accuracy [frames_per_height=20] [seed=1]
//
// Default pad, calibration and mount; camera heights 0.1..12 m; tilt up to
// 25 deg; random yaw; the optical axis aimed near the tag sized for the
// height (testing::make_view). Every frame gets a fresh pipeline (no
// tracking history); the vehicle attitude is given with 0.5 deg noise, as
// the flight controller would. Also: detection of the 22.4 cm tag at 12 m
// and flips over near-fronto-parallel views with and without the attitude.
// Environment: PERCH_NO_REFINE=1 turns the small tags' corner refinement off
// (A/B); PERCH_ACCURACY_VERBOSE=1 prints every failed frame and flip.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "pad_views.hpp"
#include "perch/companion/pipeline.hpp"

using namespace perch;

namespace {

struct Setup {
  companion::Calibration calib =
      *companion::load_calibration(companion::default_calibration_path());
  companion::PadLayout pad = *companion::load_pad(companion::default_pad_path());
  companion::CameraMount mount = companion::default_mount();
  render::Renderer renderer{calib};
};

double pct(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  const int per_height = argc > 1 ? std::atoi(argv[1]) : 20;
  const uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 1;
  Setup s;
  std::mt19937_64 rng(seed);
  const std::vector<double> heights{0.1, 0.2, 0.3, 0.5, 0.75, 1.0,  1.4, 2.0,
                                    3.0, 4.0, 5.0, 6.0, 8.0,  10.0, 12.0};
  std::printf("# %d frames per height, tilt <= 25 deg, random yaw, attitude hint (0.5 deg noise)\n",
              per_height);
  std::printf("%8s %8s %6s %7s %9s %9s %8s %9s %9s\n", "height_m", "dist_m", "pose%", "tags",
              "mean_cm", "p95_cm", "p95_%d", "rmse_cm", "range_%d");
  std::vector<double> all_rel;
  double rmse_14 = 0.0;
  for (double h : heights) {
    std::vector<double> err, rel;
    double dist_sum = 0.0, tags = 0.0, sum2 = 0.0, range_rel = 0.0;
    int ok = 0;
    for (int i = 0; i < per_height; ++i) {
      const auto v = testing::make_view(s.pad, s.calib, s.mount, h, 25.0 * M_PI / 180, rng);
      const cv::Mat f = s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera,
                                          render::Imaging{}, rng());
      companion::PipelineConfig cfg;
      if (std::getenv("PERCH_NO_REFINE")) cfg.detector.corner_refine.max_side_px = 0.0;
      auto p = companion::Pipeline::create(s.calib, s.pad, s.mount, cfg);
      const auto r = p->process(
          f, 0, testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180));
      const double dist = v.landing_point_camera_m.norm();
      dist_sum += dist;
      if (!r.ok() && std::getenv("PERCH_ACCURACY_VERBOSE")) {
        std::printf("h %.2f: %s, %zu detections, rms %.3f px\n", h, companion::to_string(r.status),
                    r.detections.size(), r.estimate.rms_px);
      }
      if (!r.ok()) continue;
      ++ok;
      tags += static_cast<double>(r.estimate.tag_ids.size());
      const double e = (r.landing_point_camera_m - v.landing_point_camera_m).norm();
      err.push_back(e);
      // Signed error along the line of sight (+: too far), relative.
      range_rel += (r.landing_point_camera_m - v.landing_point_camera_m)
                       .dot(v.landing_point_camera_m.normalized()) /
                   dist;
      rel.push_back(e / dist);
      all_rel.push_back(e / dist);
      sum2 += e * e;
    }
    const double rmse = ok ? std::sqrt(sum2 / ok) : 0.0;
    if (h == 1.4) rmse_14 = rmse;
    double mean = 0.0;
    for (double e : err)
      mean += e;
    mean = ok ? mean / ok : 0.0;
    std::printf("%8.2f %8.3f %6.1f %7.2f %9.3f %9.3f %8.3f %9.3f %9.3f\n", h, dist_sum / per_height,
                100.0 * ok / per_height, ok ? tags / ok : 0.0, 100 * mean, 100 * pct(err, 0.95),
                100 * pct(rel, 0.95), 100 * rmse, ok ? 100 * range_rel / ok : 0.0);
  }
  std::printf("# all heights: p95 error = %.3f %% of distance; RMSE at 1.4 m = %.3f cm\n",
              100 * pct(all_rel, 0.95), 100 * rmse_14);

  // The largest tag at 12 m.
  int seen = 0;
  const int far_frames = 100;
  for (int i = 0; i < far_frames; ++i) {
    const auto v = testing::make_view(s.pad, s.calib, s.mount, 12.0, 25.0 * M_PI / 180, rng);
    const cv::Mat f =
        s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera, render::Imaging{}, rng());
    auto p = companion::Pipeline::create(s.calib, s.pad, s.mount, {});
    const auto r = p->process(f, 0, std::nullopt);
    seen += std::any_of(r.detections.begin(), r.detections.end(),
                        [](const auto& d) { return d.id == 0; });
  }
  std::printf("# 22.4 cm tag detected at 12 m (tilt <= 25 deg): %d / %d frames\n", seen,
              far_frames);

  // Flips over near-fronto-parallel views (tilt <= 3 deg), 1..12 m, each
  // frame with a fresh pipeline. A flip: the pad normal is nearer the
  // mirror of the truth about the line of sight than the truth, and more
  // than 1 deg off. Ambiguous frames (branch undecided: no attitude, a
  // lone far tag) are not sent; how many of them would have flipped is
  // printed too.
  for (int hint = 0; hint < 2; ++hint) {
    int flips = 0, ok = 0, ambiguous = 0, ambiguous_flipped = 0, n = 0;
    double worst = 0.0, max_decided_h = 0.0, min_ambiguous_h = 1e9;
    for (int i = 0; i < 100; ++i, ++n) {
      const double h = 1.0 + 11.0 * i / 99.0;
      const auto v = testing::make_view(s.pad, s.calib, s.mount, h, 3.0 * M_PI / 180, rng);
      const cv::Mat f = s.renderer.render(testing::pad_scene(s.pad), v.world_from_camera,
                                          render::Imaging{}, rng());
      auto p = companion::Pipeline::create(s.calib, s.pad, s.mount, {});
      std::optional<Eigen::Quaterniond> att;
      if (hint) att = testing::noisy_attitude(v.world_from_body.linear(), rng, 0.5 * M_PI / 180);
      const auto r = p->process(f, 0, att);
      const bool amb = r.status == companion::FrameStatus::kAmbiguous;
      if (!r.ok() && !amb) continue;
      const Eigen::Vector3d nt = v.rotation_camera_from_pad.col(2);
      const Eigen::Vector3d los = v.landing_point_camera_m.normalized();
      const Eigen::Vector3d mirror = 2.0 * nt.dot(los) * los - nt;
      const Eigen::Vector3d ne = r.estimate.pose.rotation_camera_from_pad.col(2);
      const double to_truth = std::acos(std::clamp(ne.dot(nt), -1.0, 1.0));
      const double to_mirror = std::acos(std::clamp(ne.dot(mirror), -1.0, 1.0));
      const bool flipped = to_mirror < to_truth && to_truth > M_PI / 180;
      if (amb) {
        ++ambiguous;
        ambiguous_flipped += flipped;
        min_ambiguous_h = std::min(min_ambiguous_h, h);
        continue;
      }
      ++ok;
      flips += flipped;
      if (std::getenv("PERCH_ACCURACY_VERBOSE") && flipped) {
        std::printf("flip h %.2f choice %s gap %.3f px2 tags %zu rms %.3f alt %.3f err %.2f deg\n",
                    h, companion::to_string(r.estimate.choice), r.estimate.branch_gap_px2,
                    r.estimate.tag_ids.size(), r.estimate.rms_px, r.estimate.alternative_rms_px,
                    to_truth * 180 / M_PI);
      }
      worst = std::max(worst, to_truth * 180 / M_PI);
      max_decided_h = std::max(max_decided_h, h);
    }
    std::printf(
        "# near-fronto-parallel 1-12 m, %s: %d flips in %d sent poses (%d frames), worst pad "
        "normal error %.2f deg; %d ambiguous, not sent (%d of them on the wrong branch)",
        hint ? "with attitude" : "no attitude", flips, ok, n, worst, ambiguous, ambiguous_flipped);
    if (ambiguous) {
      std::printf("; highest decided %.2f m, lowest ambiguous %.2f m", max_decided_h,
                  min_ambiguous_h);
    }
    std::printf("\n");
  }
  return 0;
}
