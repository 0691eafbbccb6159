// SPDX-License-Identifier: BSD-3-Clause
// Corner accuracy of small tags on rendered frames of known pose: the
// outward bias of libapriltag's corners and the bitmap alignment that
// removes it (perch/companion/corner_refiner.hpp).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "pad_views.hpp"
#include "perch/companion/detector.hpp"

namespace perch::companion {
namespace {

struct Bias {
  double outward_px = 0.0;  // mean signed offset along the outward diagonal
  double rms_px = 0.0;
  int corners = 0;
};

// A lone 22.4 cm tag at `distance_m` (15-30 px across), random yaw, tilt up
// to 20 deg, default calibration; mean signed corner offset (truth to
// detection, projected on the direction from the tag centre to the corner).
Bias far_tag_bias(const DetectorConfig& config, double distance_m, int frames, double blur_px,
                  uint64_t seed) {
  const Calibration calib = *load_calibration(default_calibration_path());
  const render::Renderer renderer(calib);
  auto det = TagDetector::create(config, {0});
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  Bias b;
  double sum = 0.0, sum2 = 0.0;
  for (int f = 0; f < frames; ++f) {
    render::Scene scene;
    render::TagPlacement tag;
    tag.id = 0;
    tag.side_m = 0.224;
    scene.tags.push_back(tag);
    scene.ground.seed = static_cast<uint64_t>(f);
    // Camera looking down at the tag from distance_m, tilted, off-centre.
    const double roll = 0.35 * uni(rng), pitch = 0.35 * uni(rng), yaw = M_PI * uni(rng);
    const Eigen::Isometry3d body = render::body_pose({0, 0, -distance_m}, roll, pitch, yaw);
    CameraMount down = default_mount();
    down.lever_arm_body_m.setZero();
    Eigen::Isometry3d cam = render::camera_pose(body, down);
    // Shift the camera so that the tag lands at a random image position.
    // One draw per statement, y first: the order in which a call's arguments
    // are evaluated is unspecified (GCC takes them right to left on x86-64,
    // left to right on aarch64, which drew other frames), and this is
    // x86-64's order.
    const double shift_y = 0.2 * uni(rng);
    const double shift_x = 0.25 * uni(rng);
    const Eigen::Vector3d offset =
        cam.linear() * Eigen::Vector3d(shift_x, shift_y, 0.0) * distance_m;
    cam.translation() += offset;
    render::Imaging imaging;
    imaging.defocus_sigma_px = blur_px;
    const cv::Mat frame = renderer.render(scene, cam, imaging, static_cast<uint64_t>(f));
    const auto found = det->detect(frame);
    if (found.size() != 1) continue;
    PadTag t;
    t.side_m = tag.side_m;
    const auto truth_m = tag_corners_pad_m(t, t.side_m);
    const auto centre = renderer.project(cam, Eigen::Vector3d::Zero());
    for (int k = 0; k < 4; ++k) {
      const auto truth = renderer.project(cam, truth_m[k]);
      const Eigen::Vector2d d(found[0].corners_px[k].x - truth->x(),
                              found[0].corners_px[k].y - truth->y());
      const double out = d.dot((*truth - *centre).normalized());
      sum += out;
      sum2 += d.squaredNorm();
      ++b.corners;
    }
  }
  b.outward_px = sum / b.corners;
  b.rms_px = std::sqrt(sum2 / b.corners);
  return b;
}

// At 12 m the 22.4 cm tag spans ~20 px (2.5 px per module). libapriltag's
// corners sit ~0.07 px (sharp) to ~0.13 px (0.6 px defocus) off the truth,
// which is ~1 % of range; the bitmap alignment with a fitted blur brings
// the mean offset below 0.03 px for both and lowers the scatter. The
// baseline is libapriltag on the frame as it is (no refinement and none
// of the detector's unsharp mask, which by itself moves these corners by
// a few hundredths of a pixel).
TEST(CornerRefiner, RemovesTheBiasOfSmallTagCorners) {
  DetectorConfig plain;
  plain.corner_refine.max_side_px = 0.0;
  plain.search_sharpen_amount = 0.0;
  const DetectorConfig refined;
  for (double blur : {0.0, 0.6}) {
    const Bias a = far_tag_bias(plain, 12.0, 10, blur, 7);
    const Bias r = far_tag_bias(refined, 12.0, 10, blur, 7);
    std::printf(
        "defocus %.1f px, 12 m: libapriltag %+.3f px (rms %.3f), refined %+.3f px (rms %.3f)\n",
        blur, a.outward_px, a.rms_px, r.outward_px, r.rms_px);
    EXPECT_GT(std::abs(a.outward_px), 0.05) << "the baseline bias this test is about";
    EXPECT_LT(std::abs(r.outward_px), 0.03) << "defocus " << blur;
    EXPECT_LT(r.rms_px, a.rms_px) << "defocus " << blur;
    // 7 of the 10 frames: in one the tag's white ring is cut by the image
    // border, and such tags are dropped (DetectorConfig::border_margin_px).
    EXPECT_GE(r.corners, 28);
  }
}

// The camera blur is fitted on the first refinement, then re-fitted on
// every psf_refit_every-th one only (reused in between); 1 fits every time.
TEST(CornerRefiner, BlurIsRefittedEveryNthRefinement) {
  const Calibration calib = *load_calibration(default_calibration_path());
  const render::Renderer renderer(calib);
  render::Scene scene;
  render::TagPlacement tag;
  tag.side_m = 0.224;
  scene.tags.push_back(tag);
  CameraMount down = default_mount();
  down.lever_arm_body_m.setZero();
  const Eigen::Isometry3d cam =
      render::camera_pose(render::body_pose({0, 0, -12.0}, 0.05, -0.04, 0.3), down);
  auto estimates = [&](int refit_every, long& fits) {
    DetectorConfig config;
    config.corner_refine.psf_refit_every = refit_every;
    auto det = TagDetector::create(config, {0});
    std::vector<double> out;
    for (uint64_t f = 0; f < 6; ++f) {
      const auto found = det->detect(renderer.render(scene, cam, render::Imaging{}, f));
      EXPECT_EQ(found.size(), 1u);
      EXPECT_TRUE(!found.empty() && found[0].corners_refined);
      out.push_back(det->psf_estimate_px());
    }
    fits = det->psf_fits();
    return out;
  };
  long fits4 = 0, fits1 = 0;
  const std::vector<double> every4 = estimates(4, fits4);
  EXPECT_EQ(fits4, 2);  // the 1st and the 5th
  EXPECT_GT(every4[0], 0.0);
  EXPECT_EQ(every4[1], every4[0]);
  EXPECT_EQ(every4[2], every4[0]);
  EXPECT_EQ(every4[3], every4[0]);
  EXPECT_NEAR(every4[4], every4[0], 0.25);  // refitted, near the last one
  EXPECT_EQ(every4[5], every4[4]);
  estimates(1, fits1);
  EXPECT_EQ(fits1, 6);
}

TEST(CornerRefiner, LeavesTagsAtTheImageBorderAlone) {
  const cv::Mat bitmap = (cv::Mat_<uint8_t>(4, 4) << 255, 255, 255, 255, 255, 0, 0, 255, 255, 0, 0,
                          255, 255, 255, 255, 255);
  const TagTemplate t = make_tag_template(bitmap, 2, 8);
  EXPECT_EQ(t.image.cols, 32);
  EXPECT_EQ(t.border_start_module, 1);
  const cv::Mat gray(100, 100, CV_8UC1, cv::Scalar(200));
  // Corners 1 px from the left edge: the crop would leave the image.
  const std::array<cv::Point2d, 4> corners{cv::Point2d(1, 30), cv::Point2d(21, 30),
                                           cv::Point2d(21, 10), cv::Point2d(1, 10)};
  EXPECT_FALSE(refine_corners(gray, t, corners, CornerRefineConfig{}).has_value());
  // Inside, but on a featureless image: no correlation, corners kept.
  const std::array<cv::Point2d, 4> inside{cv::Point2d(40, 60), cv::Point2d(60, 60),
                                          cv::Point2d(60, 40), cv::Point2d(40, 40)};
  EXPECT_FALSE(refine_corners(gray, t, inside, CornerRefineConfig{}).has_value());
}

}  // namespace
}  // namespace perch::companion
