// SPDX-License-Identifier: BSD-3-Clause
// The imaging chain, term by term: motion blur as long as the camera's
// projected motion during the exposure, rolling shutter as the readout's
// shift, the tone curves as specified, shot noise growing with the signal,
// JPEG quality changing the bytes, the illumination gradient, the profiles
// and the scenario's camera section.
#include <gtest/gtest.h>

#include <cmath>

#include "perch/companion/calibration.hpp"
#include "perch/companion/pad.hpp"
#include "perch/hil/scenario.hpp"
#include "perch/render/renderer.hpp"

namespace perch::render {
namespace {

companion::Calibration calib() {
  auto c = companion::load_calibration(companion::default_calibration_path());
  EXPECT_TRUE(c.ok()) << c.error();
  return *c;
}

// Every term off: linear, noiseless, sharp, even.
Imaging clean() {
  Imaging m;
  m.vignetting = 0.0;
  m.defocus_sigma_px = 0.0;
  m.noise_sigma_dn = 0.0;
  return m;
}

// One big tag (0.5 m) centred under a camera looking straight down from
// h metres, image x = world east (yaw 0, default-mount-like orientation).
struct View {
  Scene scene;
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
};
View tag_view(double h) {
  View v;
  v.scene.tags.push_back({"tag36h11", 0, 0.5, Eigen::Isometry3d::Identity()});
  // Camera x = east, y = south (-north), z = down.
  v.world_from_camera.linear() << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  v.world_from_camera.translation() = Eigen::Vector3d(0, 0, -h);
  return v;
}

// The 0.5 m tag 2 m below: its white ring spans x ~ 195..220 on row 240
// (y ~ 112..137 on column 320), its black border the next 25 px.

// Column where a row's intensity crosses `level` going from x0 rightwards.
double crossing(const cv::Mat& f, int row, int x0, int x1, double level) {
  for (int x = x0; x < x1; ++x) {
    const double a = f.at<uint8_t>(row, x), b = f.at<uint8_t>(row, x + 1);
    if ((a - level) * (b - level) <= 0 && a != b) return x + (level - a) / (b - a);
  }
  return -1;
}

// 10 %-90 % rise of the first dark-to-light or light-to-dark edge right of x0.
double edge_rise_px(const cv::Mat& f, int row, int x0, int x1) {
  const double lo = f.at<uint8_t>(row, x0), hi = f.at<uint8_t>(row, x1);
  const double a = crossing(f, row, x0, x1, lo + 0.1 * (hi - lo));
  const double b = crossing(f, row, x0, x1, lo + 0.9 * (hi - lo));
  return std::abs(b - a);
}

TEST(Imaging, MotionBlurIsTheProjectedMotionDuringTheExposure) {
  const Renderer r(calib(), RendererOptions{2});
  View v = tag_view(2.0);
  Imaging m = clean();
  m.exposure_s = 0.020;
  CameraMotion motion;
  motion.velocity_world_mps = Eigen::Vector3d(0, 0.6, 0);  // east = image +x
  // The smear a point of the pad plane makes: f v T / h.
  const double expect_px = r.calibration().fx_px * 0.6 * 0.020 / 2.0;
  const auto plan = r.motion_plan(v.scene, v.world_from_camera, motion, m);
  EXPECT_NEAR(plan.max_smear_px, expect_px, 0.02 * expect_px);
  EXPECT_GE(plan.samples, static_cast<int>(expect_px / 0.5));

  // In the image: the tag's left outer edge (white ring to black border,
  // a vertical edge) rises over 0.8 L for a box smear of length L.
  const cv::Mat still = r.render(v.scene, v.world_from_camera, clean(), 1);
  const cv::Mat moving = r.render(v.scene, v.world_from_camera, motion, m, 1);
  const int row = 240;
  const int x_edge = static_cast<int>(crossing(still, row, 205, 240, 120));
  ASSERT_GT(x_edge, 0);
  const double still_rise = edge_rise_px(still, row, x_edge - 12, x_edge + 12);
  const double rise = edge_rise_px(moving, row, x_edge - 12, x_edge + 12);
  EXPECT_LT(still_rise, 2.0);  // a pixel-sampled sharp edge
  EXPECT_NEAR(rise, 0.8 * expect_px, 0.8);
  // Rows are not smeared by a motion along x: the top edge stays sharp.
  const cv::Mat t_still = still.t(), t_moving = moving.t();
  const int y_edge = static_cast<int>(crossing(t_still, 320, 122, 160, 120));
  ASSERT_GT(y_edge, 0);
  EXPECT_LT(edge_rise_px(t_moving, 320, y_edge - 8, y_edge + 8), 2.0);
  // Twice the exposure, twice the smear.
  m.exposure_s = 0.040;
  EXPECT_NEAR(r.motion_plan(v.scene, v.world_from_camera, motion, m).max_smear_px, 2 * expect_px,
              0.04 * expect_px);
}

TEST(Imaging, RotationSmearsByFocalTimesAngle) {
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(3.0);
  Imaging m = clean();
  m.exposure_s = 0.010;
  CameraMotion motion;
  motion.angular_velocity_camera_radps = Eigen::Vector3d(0, 0.5, 0);
  const double centre_px = r.calibration().fx_px * 0.5 * 0.010;
  const double smear = r.motion_plan(v.scene, v.world_from_camera, motion, m).max_smear_px;
  // f omega T at the centre, up to (1 + x^2) of it at the image's edge.
  EXPECT_GT(smear, centre_px);
  EXPECT_LT(smear, 1.3 * centre_px);
  // A still frame with motion_blur_px gets that smear at the centre.
  Imaging still = clean();
  still.motion_blur_px = 4.0;
  const double s4 = r.motion_plan(v.scene, v.world_from_camera, std::nullopt, still).max_smear_px;
  EXPECT_GT(s4, 4.0);
  EXPECT_LT(s4, 4.0 * 1.3);
  EXPECT_EQ(r.motion_plan(v.scene, v.world_from_camera, std::nullopt, clean()).samples, 0);
}

TEST(Imaging, RollingShutterShiftsRowsByTheReadoutMotion) {
  const Renderer r(calib(), RendererOptions{2});
  View v = tag_view(2.0);
  Imaging m = clean();
  m.readout_s = 0.030;
  CameraMotion motion;
  motion.velocity_world_mps = Eigen::Vector3d(0, 1.0, 0);  // image +x
  const cv::Mat global = r.render(v.scene, v.world_from_camera, motion, clean(), 1);
  const cv::Mat rolling = r.render(v.scene, v.world_from_camera, motion, m, 1);
  // Rows read later see the camera further east: the pad further left.
  const double f = r.calibration().fx_px;
  for (int row : {150, 330}) {
    const double t = 0.030 * (row / 479.0 - 0.5);
    const double expect = -f * 1.0 * t / 2.0;
    const double shift =
        crossing(rolling, row, 200, 245, 120) - crossing(global, row, 200, 245, 120);
    EXPECT_NEAR(shift, expect, 0.3) << "row " << row;
  }
}

TEST(Imaging, ToneCurvesMapAsSpecified) {
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(2.0);
  const cv::Mat lin = r.render(v.scene, v.world_from_camera, clean(), 1);
  // The white ring (paper) and the black border, in the linear frame.
  const int row = 240;
  const int x_edge = static_cast<int>(crossing(lin, row, 205, 240, 120));
  const cv::Point paper(x_edge - 4, row), ink(x_edge + 6, row);
  const double l_paper = 0.88 * 255, l_ink = 0.06 * 255;
  EXPECT_NEAR(lin.at<uint8_t>(paper), l_paper, 1.0);
  EXPECT_NEAR(lin.at<uint8_t>(ink), l_ink, 1.0);
  Imaging g = clean();
  g.tone = ToneCurve::kGamma;
  g.gamma = 2.2;
  const cv::Mat gam = r.render(v.scene, v.world_from_camera, g, 1);
  auto gamma_of = [](double l) { return 255 * std::pow(l / 255, 1 / 2.2); };
  EXPECT_NEAR(gam.at<uint8_t>(paper), gamma_of(l_paper), 1.0);
  EXPECT_NEAR(gam.at<uint8_t>(ink), gamma_of(l_ink), 1.0);  // ~71: the shadows lifted
  Imaging srgb = clean();
  srgb.tone = ToneCurve::kSrgb;
  const cv::Mat s = r.render(v.scene, v.world_from_camera, srgb, 1);
  auto srgb_of = [](double l) {
    const double x = l / 255;
    return 255 * (x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055);
  };
  EXPECT_NEAR(s.at<uint8_t>(paper), srgb_of(l_paper), 1.0);
  EXPECT_NEAR(s.at<uint8_t>(ink), srgb_of(l_ink), 1.0);
}

TEST(Imaging, ShotNoiseGrowsWithTheSignal) {
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(1.2);  // the tag fills most of the view
  Imaging m = clean();
  m.shot_noise = 1.0;  // variance = signal (DN)
  const cv::Mat ref = r.render(v.scene, v.world_from_camera, clean(), 1);
  const cv::Mat a = r.render(v.scene, v.world_from_camera, m, 11);
  const cv::Mat b = r.render(v.scene, v.world_from_camera, m, 12);
  double s_paper = 0, s_ink = 0;
  int n_paper = 0, n_ink = 0;
  for (int y = 0; y < ref.rows; ++y) {
    for (int x = 0; x < ref.cols; ++x) {
      const double d = (static_cast<double>(a.at<uint8_t>(y, x)) - b.at<uint8_t>(y, x));
      if (ref.at<uint8_t>(y, x) == 224) {
        s_paper += d * d;
        ++n_paper;
      } else if (ref.at<uint8_t>(y, x) == 15) {
        s_ink += d * d;
        ++n_ink;
      }
    }
  }
  ASSERT_GT(n_paper, 1000);
  ASSERT_GT(n_ink, 1000);
  // a - b has twice the variance.
  EXPECT_NEAR(std::sqrt(s_paper / n_paper / 2), std::sqrt(224.0), 0.1 * std::sqrt(224.0));
  EXPECT_NEAR(std::sqrt(s_ink / n_ink / 2), std::sqrt(15.3), 0.15 * std::sqrt(15.3));
}

TEST(Imaging, JpegQualityChangesTheOutput) {
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(2.0);
  Imaging m;  // with noise: JPEG has something to lose
  const cv::Mat raw = r.render(v.scene, v.world_from_camera, m, 3);
  m.jpeg_quality = 95;
  const cv::Mat q95 = r.render(v.scene, v.world_from_camera, m, 3);
  m.jpeg_quality = 40;
  const cv::Mat q40 = r.render(v.scene, v.world_from_camera, m, 3);
  const double e95 = cv::norm(raw, q95, cv::NORM_L2);
  const double e40 = cv::norm(raw, q40, cv::NORM_L2);
  EXPECT_GT(e95, 0.0);
  EXPECT_GT(e40, 1.5 * e95);
  EXPECT_EQ(cv::norm(q40, r.render(v.scene, v.world_from_camera, m, 3), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(q40, jpeg_round_trip(raw, 40), cv::NORM_INF), 0.0);
}

TEST(Imaging, IlluminationGradientAcrossTheGround) {
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(3.0);
  v.scene.tags.clear();
  v.scene.lighting.gradient_per_m = 0.2;
  v.scene.lighting.direction_rad = M_PI / 2;  // brighter to the east = image right
  const cv::Mat f = r.render(v.scene, v.world_from_camera, clean(), 1);
  v.scene.lighting.gradient_per_m = 0.0;
  const cv::Mat even = r.render(v.scene, v.world_from_camera, clean(), 1);
  // The image's right edge is x = +(320 / f) 3 m east: 1 + 0.2 x there.
  const double x_m = 3.0 * 300 / r.calibration().fx_px;
  const double ratio_r = cv::mean(f.colRange(600, 640))[0] / cv::mean(even.colRange(600, 640))[0];
  const double ratio_l = cv::mean(f.colRange(0, 40))[0] / cv::mean(even.colRange(0, 40))[0];
  EXPECT_NEAR(ratio_r, 1 + 0.2 * x_m, 0.02);
  EXPECT_NEAR(ratio_l, 1 - 0.2 * x_m, 0.02);
  // A shadow edge across the pad darkens one side only.
  v.scene.lighting.shadow_edge = ShadowEdge{{0.0, 0.0}, M_PI / 2, 0.5, 0.01};
  const cv::Mat sh = r.render(v.scene, v.world_from_camera, clean(), 1);
  EXPECT_NEAR(cv::mean(sh.colRange(400, 640))[0] / cv::mean(even.colRange(400, 640))[0], 0.5, 0.02);
  EXPECT_NEAR(cv::mean(sh.colRange(0, 240))[0] / cv::mean(even.colRange(0, 240))[0], 1.0, 0.01);
}

TEST(Imaging, ProfilesAndEveryTermOff) {
  for (const std::string& name : camera_profile_names())
    EXPECT_TRUE(camera_profile(name).has_value()) << name;
  EXPECT_FALSE(camera_profile("nikon").has_value());
  const Imaging legacy = *camera_profile("legacy");
  const Imaging def;
  EXPECT_EQ(legacy.exposure_s, def.exposure_s);
  EXPECT_EQ(legacy.jpeg_quality, 0);
  EXPECT_EQ(legacy.tone, ToneCurve::kLinear);
  const Imaging harsh = *camera_profile("harsh");
  EXPECT_EQ(harsh.defocus_sigma_px, 1.2);
  EXPECT_EQ(harsh.motion_blur_px, 4.0);
  EXPECT_EQ(harsh.noise_sigma_dn, 4.0);
  EXPECT_EQ(harsh.jpeg_quality, 60);
  // The c270 profile with every term switched off is the clean frame.
  Imaging off = *camera_profile("c270");
  off.exposure = 1.0;
  off.vignetting = off.defocus_sigma_px = off.exposure_s = off.readout_s = 0.0;
  off.motion_blur_px = off.noise_sigma_dn = off.shot_noise = 0.0;
  off.tone = ToneCurve::kLinear;
  off.jpeg_quality = 0;
  const Renderer r(calib(), RendererOptions{1});
  View v = tag_view(2.0);
  CameraMotion motion;
  motion.velocity_world_mps = Eigen::Vector3d(0.5, 0.5, 0.1);
  EXPECT_EQ(cv::norm(r.render(v.scene, v.world_from_camera, motion, off, 1),
                     r.render(v.scene, v.world_from_camera, clean(), 1), cv::NORM_INF),
            0.0);
}

TEST(Imaging, ScenarioCameraSection) {
  const auto ok = hil::load_scenario_string(R"(name: t
vehicle: x8
camera:
  profile: c270
  imaging: {jpeg_quality: 0, exposure_ms: 4, tone: srgb}
  illumination: {gradient_per_m: 0.1, direction_deg: 90}
)",
                                            "<string>");
  ASSERT_TRUE(ok.ok()) << (ok.errors.empty() ? "" : ok.errors[0].to_string());
  const Imaging& m = ok.scenario->camera.imaging;
  EXPECT_EQ(m.jpeg_quality, 0);
  EXPECT_DOUBLE_EQ(m.exposure_s, 0.004);
  EXPECT_EQ(m.tone, ToneCurve::kSrgb);
  EXPECT_EQ(m.defocus_sigma_px, camera_profile("c270")->defocus_sigma_px);  // the profile's
  EXPECT_DOUBLE_EQ(ok.scenario->camera.illumination_gradient_per_m, 0.1);
  // Default: the webcam profile, with or without a camera section.
  for (const char* text :
       {"name: t\nvehicle: x8\n", "name: t\nvehicle: x8\ncamera: {rate_hz: 20}\n"}) {
    const auto def = hil::load_scenario_string(text, "<string>");
    ASSERT_TRUE(def.ok());
    EXPECT_EQ(def.scenario->camera.profile, "c270");
    EXPECT_EQ(def.scenario->camera.imaging.jpeg_quality, 80);
    EXPECT_EQ(def.scenario->camera.imaging.tone, ToneCurve::kGamma);
  }
  // legacy keeps the linear frame of earlier versions.
  const auto old =
      hil::load_scenario_string("name: t\nvehicle: x8\ncamera: {profile: legacy}\n", "<string>");
  ASSERT_TRUE(old.ok());
  EXPECT_EQ(old.scenario->camera.imaging.jpeg_quality, 0);
  EXPECT_EQ(old.scenario->camera.imaging.tone, ToneCurve::kLinear);
  const auto bad =
      hil::load_scenario_string("name: t\nvehicle: x8\ncamera: {profile: nikon}\n", "<string>");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.errors[0].to_string().find("camera.profile"), std::string::npos)
      << bad.errors[0].to_string();
  const auto bad_tone = hil::load_scenario_string(
      "name: t\nvehicle: x8\ncamera: {imaging: {tone: log}}\n", "<string>");
  ASSERT_FALSE(bad_tone.ok());
}

}  // namespace
}  // namespace perch::render
